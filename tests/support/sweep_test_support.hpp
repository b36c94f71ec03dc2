#pragma once
// Test support for campaigns: small sweep files over the shipped tandem scenario, and the
// campaign outputs that must be byte-identical whatever the engine (results.csv and maps/).
#include <filesystem>
#include <map>
#include <string>

#include "support/temp_files.hpp"

namespace ff::test {

inline std::string tandem_path() { return std::string(FORMFLIGHT_ASSET_DIR) + "/scenarios/tandem.toml"; }

// A dozen short runs: 3 epsilons x 2 delta_a x 2 Monte Carlo noise draws, 400 tu each.
inline std::string dozen_runs_sweep(long long chunk_size = 3) {
  return "base = \"" + tandem_path() + "\"\nseed = 7\nsamples = 2\nchunk_size = " + std::to_string(chunk_size) +
         "\n"
         "[[axis]]\nkey = \"thrust.epsilon\"\nlogspace = [5e-7, 2e-6, 3]\n"
         "[[axis]]\nkey = \"formation.delta_a_km\"\nvalues = [0.5, 1.0]\n"
         "[[axis]]\nkey = \"thrust.direction_noise\"\nuniform = [0.0, 0.1]\n"
         "[[axis]]\nkey = \"run.duration_tu\"\nvalues = [400.0]\n";
}

// Every file of DIR/maps and DIR/results.csv, by name, with its bytes.
inline std::map<std::string, std::string> campaign_outputs(const std::filesystem::path& dir) {
  std::map<std::string, std::string> out;
  out["results.csv"] = read_text(dir / "results.csv");
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir / "maps", ec))
    out["maps/" + e.path().filename().string()] = read_text(e.path());
  return out;
}

}  // namespace ff::test
