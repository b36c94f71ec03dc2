#pragma once
// Shared by test_scenario and test_scenario_errors: a scratch asset folder with copies of the
// EGM96 field file under several names, parsing helpers, and
// the position-checking assertion used by every error test.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "app/scenario/scenario.hpp"

namespace ff::test {

// A temporary tree, removed at exit:
//   ROOT/assets/gravity/{egm96_to36,other}.gfc   (asset_dir)
//   ROOT/scenarios/local.gfc, ROOT/scenarios/fields/sub.gfc   (base_dir)
struct ScratchTree {
  std::filesystem::path root, asset_dir, base_dir;
  ScratchTree() {
    std::string pattern = (std::filesystem::temp_directory_path() / "formflight_scenario_XXXXXX").string();
    root = mkdtemp(pattern.data());
    asset_dir = root / "assets";
    base_dir = root / "scenarios";
    std::filesystem::create_directories(asset_dir / "gravity");
    std::filesystem::create_directories(base_dir / "fields");
    for (const auto& file : {asset_dir / "gravity" / "egm96_to36.gfc", asset_dir / "gravity" / "other.gfc",
                             base_dir / "local.gfc", base_dir / "fields" / "sub.gfc"}) {
      std::filesystem::copy_file(std::filesystem::path(FORMFLIGHT_ASSET_DIR) / "gravity" / "egm96_to36.gfc", file);
    }
  }
  ~ScratchTree() {
    std::error_code ignored;
    std::filesystem::remove_all(root, ignored);
  }
  ScratchTree(const ScratchTree&) = delete;
  ScratchTree& operator=(const ScratchTree&) = delete;
};

inline const ScratchTree& scratch() {
  static const ScratchTree tree;
  return tree;
}

inline constexpr const char* kSourceName = "test.toml";

// Lines joined with '\n', so that line k of a test text is element k-1.
inline std::string lines(std::initializer_list<std::string_view> parts) {
  std::string text;
  for (std::string_view p : parts) text.append(p).push_back('\n');
  return text;
}

inline Scenario parse(std::string_view text) {
  return parse_scenario(text, kSourceName, scratch().base_dir, scratch().asset_dir);
}

// Checks that parsing `text` throws a ScenarioError at exactly line:column whose message
// contains `fragment`, and that what() is "test.toml:LINE:COL: message".
inline testing::AssertionResult fails_at(std::string_view text, int line, int column, std::string_view fragment) {
  try {
    parse(text);
  } catch (const ScenarioError& e) {
    const std::string prefix =
        std::string(kSourceName) + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
    if (e.line() != line || e.column() != column) {
      return testing::AssertionFailure() << "error at " << e.line() << ":" << e.column() << ", expected " << line << ":"
                                         << column << " (" << e.what() << ")";
    }
    // what() lists every error found, the first on its first line.
    const std::string first_line = std::string(e.what()).substr(0, std::string(e.what()).find('\n'));
    if (first_line != prefix + e.message()) return testing::AssertionFailure() << "what() is \"" << e.what() << "\"";
    if (e.file() != kSourceName) return testing::AssertionFailure() << "file() is \"" << e.file() << "\"";
    if (e.message().find(fragment) == std::string::npos) {
      return testing::AssertionFailure() << "message \"" << e.message() << "\" lacks \"" << fragment << "\"";
    }
    return testing::AssertionSuccess() << e.what();
  }
  return testing::AssertionFailure() << "no ScenarioError was thrown";
}

// The same check with the expected position marked by a '@' in `marked` (removed before
// parsing): the error must be reported exactly where the '@' stood.
inline testing::AssertionResult fails_at_marker(std::string_view marked, std::string_view fragment) {
  const std::size_t at = marked.find('@');
  if (at == std::string_view::npos || marked.find('@', at + 1) != std::string_view::npos) {
    return testing::AssertionFailure() << "the test text needs exactly one '@'";
  }
  int line = 1, column = 1;
  for (std::size_t k = 0; k < at; ++k) {
    if (marked[k] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  std::string text(marked);
  text.erase(at, 1);
  return fails_at(text, line, column, fragment);
}

}  // namespace ff::test
