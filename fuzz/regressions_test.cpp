// test_fuzz_regressions: every fuzz target (fuzz/targets/*.cpp) on every file of its regression
// folder fuzz/regressions/NAME/ (inputs that once crashed, hung or tripped a sanitizer) and of its
// seed corpus. Passing means: no crash, no unexpected exception (and, in the sanitizer build, no
// finding). Folders are passed as arguments NAME=DIR... by fuzz/CMakeLists.txt.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "fuzz/fuzz_target.hpp"

namespace {

std::vector<std::pair<std::string, std::filesystem::path>> g_folders;  // target name, folder

std::string read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(FuzzRegressions, EveryTargetHasInputs) {
  ASSERT_FALSE(ff::fuzz::targets().empty());
  for (const auto& [name, f] : ff::fuzz::targets()) {
    std::size_t files = 0;
    for (const auto& [target, folder] : g_folders)
      if (target == name && std::filesystem::is_directory(folder))
        for (const auto& e : std::filesystem::directory_iterator(folder)) files += e.is_regular_file();
    EXPECT_GT(files, 0u) << "fuzz target " << name << " has no corpus or regression inputs";
  }
}

TEST(FuzzRegressions, StoredInputsRunCleanly) {
  std::size_t inputs = 0;
  for (const auto& [target, folder] : g_folders) {
    const auto found = ff::fuzz::targets().find(target);
    ASSERT_NE(found, ff::fuzz::targets().end()) << "no fuzz target " << target;
    if (!std::filesystem::is_directory(folder)) continue;
    for (const auto& e : std::filesystem::directory_iterator(folder)) {
      if (!e.is_regular_file()) continue;
      SCOPED_TRACE(e.path().string());
      EXPECT_NO_THROW(found->second(read_bytes(e.path())));
      ++inputs;
    }
  }
  std::printf("%zu stored inputs\n", inputs);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto eq = arg.find('=');
    if (eq != std::string::npos) g_folders.emplace_back(arg.substr(0, eq), arg.substr(eq + 1));
  }
  return RUN_ALL_TESTS();
}
