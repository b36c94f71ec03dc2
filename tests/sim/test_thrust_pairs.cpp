// The pair pass of ThrustForce's mean-direction coupling (each pair's unit vector computed once and
// used from both ends) against a plain per-satellite loop written here: every satellite sums the
// unit vectors away from the others in ascending order of their index, then takes
// epsilon unit(sum) (with the pointing bias when there is noise). The claim is bitwise equality
// (unit(r_j - r_k) = -unit(r_k - r_j) exactly in IEEE arithmetic, and the summation order is the
// same), so the tolerance is zero.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "sim/thrust/thrust.hpp"

namespace {

using ff::Vec3;

ff::ThrustConfig mean_direction_config(double noise, std::vector<bool> has_thruster) {
  ff::ThrustConfig config;
  config.terms = {{1.0, 1e-6}};
  config.coupling = ff::ThrustCoupling::mean_direction;
  config.direction_noise = noise;
  config.has_thruster = std::move(has_thruster);
  return config;
}

// The straightforward loop (thrust.hpp's definition), the reference.
std::vector<Vec3> reference(const ff::ThrustForce& force, const std::vector<Vec3>& r) {
  std::vector<Vec3> a(r.size(), Vec3::Zero());
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (!force.has_thruster(k)) continue;
    Vec3 sum = Vec3::Zero();
    std::size_t others = 0;
    for (std::size_t j = 0; j < r.size(); ++j) {
      if (j == k) continue;
      const Vec3 away = r[k] - r[j];
      const double distance = away.norm();
      if (distance <= 1e-12) continue;  // thrust.hpp: coincident pairs contribute nothing
      sum += away / distance;
      ++others;
    }
    if (others == 0 || sum.norm() < 1e-10 * static_cast<double>(others)) continue;
    if (force.direction_noise() != 0.0) sum = sum.cwiseProduct(force.direction_factors(k));
    a[k] += (force.terms().front().coefficient / sum.norm()) * sum;
  }
  return a;
}

// Formation-like positions: a ring of satellites ~10 km apart near 1.1 R_E, one pair coincident.
std::vector<Vec3> positions(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  const auto uniform = [&] { return static_cast<double>(engine() >> 11) * 0x1.0p-53 - 0.5; };
  std::vector<Vec3> r;
  for (std::size_t k = 0; k < n; ++k) r.emplace_back(1.1 + 3e-3 * uniform(), 3e-3 * uniform(), 3e-3 * uniform());
  if (n >= 4) r[3] = r[1];
  return r;
}

// The check shared with the perturbed-input test: the number of satellites whose acceleration
// differs in any bit.
std::size_t differing(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  std::size_t bad = 0;
  for (std::size_t k = 0; k < a.size(); ++k) bad += std::memcmp(a[k].data(), b[k].data(), 3 * sizeof(double)) != 0;
  return bad;
}

TEST(ThrustPairs, MeanDirectionPairPassHasTheBitsOfThePerSatelliteLoop) {
  for (std::size_t n : {2u, 3u, 6u, 24u, 96u, 256u, 257u}) {
    for (double noise : {0.0, 0.1}) {
      std::vector<bool> some(n, true);
      for (std::size_t k = 0; k < n; k += 3) some[k] = false;
      for (const auto& thrusters : {std::vector<bool>{}, some}) {
        const ff::ThrustForce force(mean_direction_config(noise, thrusters), n);
        const auto r = positions(n, n);
        std::vector<Vec3> a(n, Vec3::Zero());
        force.add_acceleration(0.0, r, a);
        EXPECT_EQ(differing(a, reference(force, r)), 0u) << n << " satellites, noise " << noise;
      }
    }
  }
}

// Designed to fail: one satellite moved by one ulp changes the thrust of every satellite with a
// thruster (each sees it among the others), and the check must report them.
TEST(ThrustPairs, PerturbedPositionIsRejected) {
  const std::size_t n = 24;
  const ff::ThrustForce force(mean_direction_config(0.0, {}), n);
  const auto r = positions(n, 9);
  auto moved = r;
  moved[7].y() = std::nextafter(moved[7].y(), 1.0);
  std::vector<Vec3> a(n, Vec3::Zero());
  force.add_acceleration(0.0, moved, a);
  EXPECT_GT(differing(a, reference(force, r)), 0u);
}

}  // namespace
