// The README's command lines list every option that the command's --help lists, so that a
// reader of the README sees all of them (the help text is the authority: it is the parser).
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>
#include <vector>

#include "support/process_runner.hpp"

namespace ff::test {
namespace {

// The long options of `formflight COMMAND --help`, without --help itself.
std::set<std::string> help_options(const std::string& command) {
  const ProcessResult r = run_formflight(command + " --help");
  EXPECT_EQ(r.exit_code, 0) << command;
  std::set<std::string> out;
  const std::regex option(R"(^\s+(?:-\w,\s*)?(--[a-z][a-z-]*))");
  std::size_t start = 0;
  while (start < r.out.size()) {
    const std::size_t end = std::min(r.out.find('\n', start), r.out.size());
    std::smatch m;
    const std::string line = r.out.substr(start, end - start);
    if (std::regex_search(line, m, option) && m[1] != "--help") out.insert(m[1]);
    start = end + 1;
  }
  return out;
}

// The README's text about `formflight COMMAND`: from its first mention up to the next bullet or
// paragraph.
std::string readme_part(const std::string& readme, const std::string& command) {
  const std::size_t at = readme.find("`formflight " + command + " ");
  if (at == std::string::npos) return {};
  const std::size_t end = std::min(readme.find("\n- ", at), readme.find("\n\n", at));
  return readme.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

TEST(ReadmeOptions, EveryHelpOptionIsInTheReadmesCommandLine) {
  const std::string readme = read_text(std::filesystem::path(FORMFLIGHT_ASSET_DIR) / ".." / "README.md");
  for (const std::string command :
       {"run", "render", "replay", "live", "theory", "paper", "bench render", "bench propagate"}) {
    const std::string part = readme_part(readme, command);
    ASSERT_FALSE(part.empty()) << "no README line for formflight " << command;
    const std::set<std::string> options = help_options(command);
    EXPECT_GE(options.size(), 2u) << command;  // the help was read
    for (const std::string& option : options) {
      EXPECT_TRUE(std::regex_search(part, std::regex("\\[" + option + "[ \\]]|" + option + "[ \\]`]")))
          << "formflight " << command << ": " << option << " is in --help but not in the README";
    }
  }
}

// Designed to fail: an option that no command has is not found.
TEST(ReadmeOptions, TheCheckFindsAMissingOption) {
  const std::string readme = read_text(std::filesystem::path(FORMFLIGHT_ASSET_DIR) / ".." / "README.md");
  const std::string part = readme_part(readme, "run");
  EXPECT_FALSE(std::regex_search(part, std::regex("\\[--no-such-option[ \\]]|--no-such-option[ \\]`]")));
  EXPECT_TRUE(std::regex_search(part, std::regex("\\[--force[ \\]]|--force[ \\]`]")));
}

}  // namespace
}  // namespace ff::test
