// The determinism hashes: FNV-1a 64 against its published test vectors, and the state hash's
// sensitivity to a single bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string_view>

#include "app/io/state_hash.hpp"

namespace {

std::uint64_t hash_text(std::string_view s) {
  return ff::fnv1a64(ff::kFnvOffsetBasis, {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()});
}

ff::Snapshot two_satellites() {
  ff::Snapshot s;
  s.t_tu = 12.5;
  s.r = {ff::Vec3(1.1, 0.0, 0.0), ff::Vec3(0.0, 1.1, 0.0)};
  s.v = {ff::Vec3(0.0, 0.95, 0.0), ff::Vec3(-0.95, 0.0, 0.0)};
  return s;
}

// Published FNV-1a 64 test vectors (Fowler, Noll, Vo: the FNV reference test suite).
TEST(StateHash, Fnv1a64MatchesItsPublishedVectors) {
  EXPECT_EQ(hash_text(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(hash_text("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(hash_text("foobar"), 0x85944171f73967e8ull);
  EXPECT_EQ(ff::hash_hex(0xaf63dc4c8601ec8cull), "af63dc4c8601ec8c");
}

TEST(StateHash, OneBitOfOneCoordinateChangesTheStateHash) {
  const ff::Snapshot a = two_satellites();
  ff::Snapshot b = a;
  EXPECT_EQ(ff::state_hash(a), ff::state_hash(b));
  b.v[1][2] = std::nextafter(b.v[1][2], 1.0);
  EXPECT_NE(ff::state_hash(a), ff::state_hash(b));
  b = a;
  b.t_tu = std::nextafter(b.t_tu, 100.0);
  EXPECT_NE(ff::state_hash(a), ff::state_hash(b));
}

TEST(StateHash, RenderingOnlyFieldsDoNotEnterTheStateHash) {
  const ff::Snapshot a = two_satellites();
  ff::Snapshot b = a;
  b.time_scale = 1e6;
  b.earth_angle_rad = 1.0;
  EXPECT_EQ(ff::state_hash(a), ff::state_hash(b));
}

}  // namespace
