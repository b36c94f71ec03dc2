// `formflight paper --quick` interrupted and resumed: a run killed with SIGKILL right after an
// experiment's "done" line, resumed and stopped with SIGTERM after two more experiments, resumed
// and killed with SIGKILL while the figures are drawn, then resumed to the end, writes report.md,
// report.html and every figure byte for byte as an uninterrupted run (timings.json measures the
// machine and is not compared). A damaged experiment checkpoint and a changed gravity field file
// are refused with exit code 2. About 2 x 15 s of `paper --quick` on 2 cores.
#include <gtest/gtest.h>

#include <signal.h>
#include <stdlib.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "support/reliability_support.hpp"

namespace ff {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// How often `needle` occurs in the log file.
int occurrences(const fs::path& log, const std::string& needle) {
  const std::string text = test::read_text(log);
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

// The "resuming: N of M experiments kept" line of a log, or "fresh start".
std::string resume_line(const fs::path& log) {
  const std::string text = test::read_text(log);
  const std::size_t at = text.find("resuming: ");
  return at == std::string::npos ? "fresh start" : text.substr(at, text.find('\n', at) - at);
}

// The report's files (report.md, report.html, figures/*) of `a` equal those of `b` byte for byte;
// `why` names the first difference.
bool same_report(const fs::path& a, const fs::path& b, std::string& why) {
  std::vector<fs::path> files = {"report.md", "report.html"};
  for (const std::string& name : test::file_names(b / "figures")) files.push_back(fs::path("figures") / name);
  if (test::file_names(a / "figures") != test::file_names(b / "figures")) {
    why = "different figure files";
    return false;
  }
  for (const fs::path& f : files)
    if (test::read_text(a / f) != test::read_text(b / f) || !fs::exists(a / f)) {
      why = f.string() + " differs";
      return false;
    }
  return true;
}

// Copies the asset folder with the gravity field file changed by one trailing comment line.
fs::path changed_assets(const fs::path& dir) {
  const fs::path assets = dir / "assets";
  fs::copy(FORMFLIGHT_ASSET_DIR, assets, fs::copy_options::recursive);
  const fs::path field = assets / "gravity" / "egm96_to36.gfc";
  test::write_text(field, test::read_text(field) + "# changed\n");
  return assets;
}

class PaperResume : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    reference_ = new test::ProcessResult(
        test::run_formflight("paper --quick --quiet --out " + test::quoted(dir_->path() / "ref")));
  }
  static void TearDownTestSuite() {
    delete reference_;
    delete dir_;
  }
  static test::TempDir* dir_;
  static test::ProcessResult* reference_;
};
test::TempDir* PaperResume::dir_ = nullptr;
test::ProcessResult* PaperResume::reference_ = nullptr;

TEST_F(PaperResume, KilledAndResumedRunWritesTheSameReport) {
  ASSERT_EQ(reference_->exit_code, 0) << reference_->err;
  const fs::path out = dir_->path() / "killed";
  const std::string out_arg = out.string();

  // Session 1: SIGKILL a few milliseconds after the first experiment's "done" line.
  const fs::path log1 = dir_->path() / "log1";
  bool hit = false;
  pid_t pid = test::spawn_formflight({"paper", "--quick", "--jobs", "2", "--out", out_arg}, log1);
  int code = test::signal_when(
      pid, [&] { return occurrences(log1, "paper: done ") >= 1; }, 5ms, SIGKILL, hit);
  ASSERT_TRUE(hit) << "the run ended before the first kill (exit " << code << ")";
  EXPECT_EQ(code, 128 + SIGKILL);
  ASSERT_FALSE(fs::exists(out / "report.md"));

  // A copy of this state, one experiment checkpoint damaged by one bit: refused.
  {
    const fs::path damaged = dir_->path() / "damaged";
    fs::copy(out, damaged, fs::copy_options::recursive);
    fs::path victim;
    for (const std::string& name : test::file_names(damaged / "checkpoint"))
      if (name != "paper.ffck") victim = damaged / "checkpoint" / name;
    ASSERT_FALSE(victim.empty()) << "no experiment checkpoint after a \"done\" line";
    std::string bytes = test::read_text(victim);
    bytes[bytes.size() / 2] ^= 0x10;
    test::write_text(victim, bytes);
    const test::ProcessResult r = test::run_formflight("paper --resume " + test::quoted(damaged));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(victim.filename().string()), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(damaged / "report.md"));
  }
  // The same state resumed with a changed gravity field file: refused before anything runs.
  {
    const fs::path changed = dir_->path() / "changed";
    fs::copy(out, changed, fs::copy_options::recursive);
    const fs::path assets = changed_assets(dir_->path());
    ::setenv("FORMFLIGHT_ASSETS", assets.c_str(), 1);
    const test::ProcessResult r = test::run_formflight("paper --resume " + test::quoted(changed));
    ::unsetenv("FORMFLIGHT_ASSETS");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("changed"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(changed / "report.md"));
  }

  // A fresh start into the folder is refused and points at --resume.
  {
    const test::ProcessResult r = test::run_formflight("paper --quick --out " + test::quoted(out));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("formflight paper --resume"), std::string::npos) << r.err;
  }

  // Session 2: resumed, SIGTERM once two more experiments are done: exit 143 and the hint.
  const fs::path log2 = dir_->path() / "log2";
  pid = test::spawn_formflight({"paper", "--resume", out_arg, "--jobs", "2"}, log2);
  code = test::signal_when(
      pid, [&] { return occurrences(log2, "paper: done ") >= 2; }, 5ms, SIGTERM, hit);
  ASSERT_TRUE(hit) << "the resumed run ended before the SIGTERM (exit " << code << ")";
  EXPECT_EQ(code, 128 + SIGTERM) << test::read_text(log2);
  EXPECT_NE(test::read_text(log2).find("continue with: formflight paper --resume " + out_arg), std::string::npos)
      << test::read_text(log2);
  EXPECT_EQ(occurrences(log2, "resuming: "), 1) << test::read_text(log2);
  EXPECT_EQ(occurrences(log2, "resuming: 0 of"), 0) << "session 1's experiment was not kept";

  // Session 3: SIGKILL while the figures are drawn (after the fifth figure line).
  const fs::path log3 = dir_->path() / "log3";
  pid = test::spawn_formflight({"paper", "--resume", out_arg, "--jobs", "2"}, log3);
  code = test::signal_when(
      pid, [&] { return occurrences(log3, "paper: figure ") >= 5; }, 2ms, SIGKILL, hit);
  ASSERT_TRUE(hit) << "the resumed run ended before the kill during the figures (exit " << code << ")";
  EXPECT_EQ(occurrences(log3, "resuming: 0 of"), 0) << test::read_text(log3);

  // Session 4: the rest; every experiment comes from its checkpoint.
  const fs::path log4 = dir_->path() / "log4";
  code = test::wait_for(test::spawn_formflight({"paper", "--resume", out_arg}, log4));
  ASSERT_EQ(code, 0) << test::read_text(log4);
  EXPECT_EQ(occurrences(log4, "paper: start "), 0) << test::read_text(log4);
  EXPECT_FALSE(fs::exists(out / "checkpoint")) << "checkpoints are removed once the report is written";
  std::string why;
  EXPECT_TRUE(same_report(out, dir_->path() / "ref", why)) << why;
  for (const fs::path& log : {log1, log2, log3, log4})
    std::printf("%s: %d experiments started, %d done, %d figures drawn; %s\n", log.filename().c_str(),
                occurrences(log, "paper: start "), occurrences(log, "paper: done "), occurrences(log, "paper: figure "),
                resume_line(log).c_str());
}

// Designed to fail: the comparison must notice one changed byte in one figure.
TEST_F(PaperResume, ComparisonRejectsAChangedFigure) {
  ASSERT_EQ(reference_->exit_code, 0) << reference_->err;
  const fs::path copy = dir_->path() / "copy";
  fs::copy(dir_->path() / "ref", copy, fs::copy_options::recursive);
  std::string why;
  ASSERT_TRUE(same_report(copy, dir_->path() / "ref", why)) << why;
  const fs::path figure = copy / "figures" / *test::file_names(copy / "figures").begin();
  std::string bytes = test::read_text(figure);
  bytes[bytes.size() / 2] ^= 0x01;
  test::write_text(figure, bytes);
  EXPECT_FALSE(same_report(copy, dir_->path() / "ref", why));
}

}  // namespace
}  // namespace ff
