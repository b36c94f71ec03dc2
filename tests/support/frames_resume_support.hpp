#pragma once
// Helpers of the tests that kill and resume a command writing PNG frames (`render`, `replay`):
// frame file names and a file-by-file comparison of two output folders.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include "support/reliability_support.hpp"

namespace ff::test {

// A suite with one temporary folder and one reference run (the uninterrupted output), which the
// derived suite's SetUpTestSuite makes.
class ResumeSuite : public ::testing::Test {
 protected:
  static void TearDownTestSuite() {
    delete reference_;
    reference_ = nullptr;
    delete dir_;
    dir_ = nullptr;
  }
  static std::filesystem::path path(const std::string& name) { return dir_->path() / name; }
  static inline TempDir* dir_ = nullptr;
  static inline ProcessResult* reference_ = nullptr;
};

inline std::filesystem::path frame_file(const std::filesystem::path& dir, long long q) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06lld.png", q);
  return dir / name;
}

// The final files of a folder: all but the temporary files (`NAME.tmp-PID`) that a SIGKILL can
// leave behind mid-write (docs/RELIABILITY.md: they may be deleted).
inline std::set<std::string> final_names(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const std::string& name : file_names(dir))
    if (name.find(".tmp-") == std::string::npos) names.insert(name);
  return names;
}

// The folders hold the same final file names with the same bytes; `why` names the first difference.
inline bool same_folder(const std::filesystem::path& a, const std::filesystem::path& b, std::string& why) {
  if (final_names(a) != final_names(b)) {
    why = "different file names";
    return false;
  }
  for (const std::string& name : final_names(a))
    if (read_text(a / name) != read_text(b / name)) {
      why = name + " differs";
      return false;
    }
  return true;
}

// For the designed-to-fail tests: copies `reference` to `copy` (which must not exist), checks that
// same_folder accepts the copy, flips one bit in the middle of frame q and returns whether
// same_folder still accepts it (it must not).
inline bool same_folder_accepts_a_changed_frame(const std::filesystem::path& reference,
                                                const std::filesystem::path& copy, long long q, std::string& why) {
  std::filesystem::copy(reference, copy);
  if (!same_folder(copy, reference, why)) {
    why = "the unchanged copy is rejected: " + why;
    return true;
  }
  std::string bytes = read_text(frame_file(copy, q));
  bytes[bytes.size() / 2] ^= 0x01;
  write_text(frame_file(copy, q), bytes);
  return same_folder(copy, reference, why);
}

// Copies the interrupted folder `out` to `damaged` (which must not exist), flips one bit in the
// middle of its checkpoint and runs `formflight COMMAND --quiet --resume DAMAGED`: it must exit
// with 2, name checkpoint.ffck and leave the folder's file names as they were.
inline void expect_damaged_checkpoint_refused(const std::string& command, const std::filesystem::path& out,
                                              const std::filesystem::path& damaged) {
  std::filesystem::copy(out, damaged);
  std::string bytes = read_text(damaged / "checkpoint.ffck");
  bytes[bytes.size() / 2] ^= 0x04;
  write_text(damaged / "checkpoint.ffck", bytes);
  const auto before = file_names(damaged);
  const ProcessResult r = run_formflight(command + " --quiet --resume " + quoted(damaged));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("checkpoint.ffck"), std::string::npos) << r.err;
  EXPECT_EQ(file_names(damaged), before);
}

}  // namespace ff::test
