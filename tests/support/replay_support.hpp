#pragma once
// Shared pieces of the replay tests: replay text with a scenario beside it, in-process runs,
// and the comparison of hash lines with committed ones.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <sstream>
#include <string>

#include "app/replay/replay_parser.hpp"
#include "app/replay/replay_runner.hpp"
#include "app/replay/replay_timeline.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "support/temp_files.hpp"

namespace ff::test {

inline std::filesystem::path replay_asset(const std::string& name) {
  return std::filesystem::path(FORMFLIGHT_ASSET_DIR) / "replays" / name;
}
inline std::filesystem::path scenario_asset(const std::string& name) {
  return std::filesystem::path(FORMFLIGHT_ASSET_DIR) / "scenarios" / name;
}

// A replay header for the shipped tandem scenario (absolute path), `frames` frames of 20 tu.
inline std::string tandem_header(long long frames, const std::string& size = "320x180", bool overlay = true) {
  return "scenario \"" + scenario_asset("tandem.toml").string() + "\"\nsize " + size + "\nfps 30\noverlay " +
         (overlay ? "on" : "off") + "\ntime-per-frame 20tu\nframes " + std::to_string(frames) + "\n";
}

inline ReplayTimeline timeline_of(const std::string& text, const std::string& name = "test.replay") {
  return resolve_replay(parse_replay_text(text, name, "."), asset_directory());
}

// Runs a replay in-process (OSMesa) into a fresh folder under `dir`.
inline ReplayResult run_in_process(const ReplayTimeline& timeline, const std::filesystem::path& out) {
  ReplayRunOptions options;
  options.out = out;
  options.quiet = true;
  options.force = true;
  options.gl = "osmesa";
  return run_replay(timeline, options);
}

// The first line where the `frame N sim H` fields of two hash listings differ ("" when the sim
// hashes agree line for line and the listings have the same frames). Image hashes are compared
// only when compare_images: they are exact for one Mesa build only (docs/REPLAY.md).
inline std::string hash_mismatch(const std::string& expected, const std::string& actual, bool compare_images) {
  std::istringstream a(expected), b(actual);
  std::string la, lb;
  int line = 0;
  for (;;) {
    const bool ga = static_cast<bool>(std::getline(a, la)), gb = static_cast<bool>(std::getline(b, lb));
    ++line;
    if (!ga && !gb) return "";
    if (ga != gb) return "line " + std::to_string(line) + ": one listing ends first";
    if (!compare_images) {
      const auto cut = [](const std::string& s) { return s.substr(0, s.find(" image ")); };
      la = cut(la);
      lb = cut(lb);
    }
    if (la != lb) return "line " + std::to_string(line) + ": expected '" + la + "', got '" + lb + "'";
  }
}

}  // namespace ff::test
