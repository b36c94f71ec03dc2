// A full disk ends `run` and `render` with exit code 1 and a one-line message, and leaves the
// previous outputs intact and no temporary files behind. Two ways to fill the disk:
//  * RLIMIT_FSIZE (always available): writes beyond the limit fail with EFBIG;
//  * a 64 KiB tmpfs (needs mount permission, e.g. root in a container; skipped otherwise): writes
//    fail with ENOSPC, exactly as on a full disk.
// A run that had written checkpoints keeps the last one and says so; after "freeing space" (no
// limit) --resume completes it byte for byte like an uninterrupted run.
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <string>
#include <vector>

#include "support/reliability_support.hpp"

namespace ff::test {
namespace {

std::string tandem(double duration_tu) {
  return "title = \"disk full\"\n[model]\ngravity = \"j2\"\n[thrust]\nepsilon = 1e-6\nthrusters = \"all\"\n"
         "[formation]\nsatellites = 2\na_km = 7000.0\ne = 0.01\ni_deg = 30.0\n[run]\nduration_tu = " +
         std::to_string(duration_tu) + "\nsample_tu = 0.5\n";
}

int lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// The folder holds exactly `names`, and the two previous outputs are unchanged.
void expect_previous_outputs_intact(const std::filesystem::path& out, const std::string& csv,
                                    const std::string& summary) {
  EXPECT_EQ(file_names(out), (std::set<std::string>{"summary.json", "timeseries.csv"}));
  EXPECT_EQ(read_text(out / "timeseries.csv"), csv);
  EXPECT_EQ(read_text(out / "summary.json"), summary);
}

TEST(DiskFull, RunFailsCleanlyWhenFilesCannotGrow) {
  TempDir dir;
  write_text(dir / "s.toml", tandem(20.0));
  ASSERT_EQ(run_formflight("run '" + (dir / "s.toml").string() + "' --out '" + (dir / "out").string() + "' --quiet")
                .exit_code,
            0);
  const std::string csv = read_text(dir / "out" / "timeseries.csv"), summary = read_text(dir / "out" / "summary.json");
  // A longer run would make a 1 MB CSV; the limit allows 64 KiB per file.
  write_text(dir / "s.toml", tandem(2000.0));
  const auto log = dir / "log";
  const int rc = wait_for(spawn_formflight({"run", (dir / "s.toml").string(), "--out", (dir / "out").string(),
                                            "--quiet", "--force", "--checkpoint-every", "0"},
                                           log, 64 * 1024));
  EXPECT_EQ(rc, 1);
  const std::string message = read_text(log);
  EXPECT_EQ(lines(message), 1) << message;
  EXPECT_NE(message.find("File too large"), std::string::npos) << message;
  EXPECT_NE(message.find("timeseries.csv"), std::string::npos) << message;
  expect_previous_outputs_intact(dir / "out", csv, summary);
}

TEST(DiskFull, RunOnAFullTmpfsFailsCleanly) {
  TempDir dir;
  const auto mount_point = dir / "tiny";
  std::filesystem::create_directories(mount_point);
  if (::mount("tmpfs", mount_point.c_str(), "tmpfs", 0, "size=64k") != 0) GTEST_SKIP() << "cannot mount a tmpfs here";
  struct Unmount {
    std::filesystem::path p;
    ~Unmount() { ::umount(p.c_str()); }
  } unmount{mount_point};
  write_text(dir / "short.toml", tandem(20.0));
  write_text(dir / "long.toml", tandem(2000.0));
  const auto out = mount_point / "out";
  ASSERT_EQ(
      run_formflight("run '" + (dir / "short.toml").string() + "' --out '" + out.string() + "' --quiet").exit_code, 0);
  const std::string csv = read_text(out / "timeseries.csv"), summary = read_text(out / "summary.json");
  const auto r =
      run_formflight("run '" + (dir / "long.toml").string() + "' --out '" + out.string() + "' --quiet --force");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  expect_previous_outputs_intact(out, csv, summary);
}

TEST(DiskFull, CheckpointedRunKeepsItsCheckpointAndResumesIdentically) {
  TempDir dir;
  write_text(dir / "s.toml", tandem(3000.0));
  ASSERT_EQ(
      run_formflight("run '" + (dir / "s.toml").string() + "' --out '" + (dir / "reference").string() + "' --quiet")
          .exit_code,
      0);
  const auto out = dir / "out";
  const auto log = dir / "log";
  // A checkpoint every 2 ms; the CSV (1.2 MB) hits the 512 KiB limit half way.
  const int rc = wait_for(spawn_formflight(
      {"run", (dir / "s.toml").string(), "--out", out.string(), "--quiet", "--checkpoint-every", "0.002"}, log,
      512 * 1024));
  EXPECT_EQ(rc, 1);
  const std::string message = read_text(log);
  EXPECT_EQ(lines(message), 1) << message;
  EXPECT_NE(message.find("formflight run --resume " + out.string()), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(out / "timeseries.csv"));
  ASSERT_TRUE(std::filesystem::exists(out / "checkpoint.ffck"));
  const auto resumed = run_formflight("run --resume '" + out.string() + "' --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(file_names(out), (std::set<std::string>{"summary.json", "timeseries.csv"}));
  EXPECT_TRUE(read_text(out / "timeseries.csv") == read_text(dir / "reference" / "timeseries.csv"));
  EXPECT_EQ(summary_without_wall_time(out / "summary.json"),
            summary_without_wall_time(dir / "reference" / "summary.json"));
}

TEST(DiskFull, RenderFailsCleanlyAndLeavesNoPartialVideo) {
  TempDir dir;
  write_text(dir / "s.toml", tandem(200.0));
  const auto video = dir / "movie.mp4";
  const std::string common = " --size 320x240 --frames 4 --quiet --no-overlay";
  ASSERT_EQ(
      run_formflight("render '" + (dir / "s.toml").string() + "' --out '" + video.string() + "'" + common).exit_code,
      0);
  const std::string previous = read_text(video);
  ASSERT_GT(previous.size(), 1000u);
  // 60 frames do not fit in 2 KiB.
  const auto log = dir / "log";
  const int rc = wait_for(spawn_formflight({"render", (dir / "s.toml").string(), "--out", video.string(), "--size",
                                            "320x240", "--frames", "60", "--quiet", "--no-overlay", "--force"},
                                           log, 2 * 1024));
  EXPECT_EQ(rc, 1) << read_text(log);
  EXPECT_EQ(lines(read_text(log)), 1) << read_text(log);
  EXPECT_EQ(read_text(video), previous);
  EXPECT_EQ(file_names(dir.path()), (std::set<std::string>{"log", "movie.mp4", "s.toml"}));
  // The same for a PNG sequence: the frames written so far may stay (each one complete, under its
  // final name only once written), but no temporary file does.
  const auto frames = dir / "frames";
  const int rc_png = wait_for(spawn_formflight({"render", (dir / "s.toml").string(), "--out", frames.string(), "--size",
                                                "320x240", "--frames", "60", "--quiet", "--no-overlay"},
                                               dir / "log_png", 40 * 1024));
  EXPECT_EQ(rc_png, 1) << read_text(dir / "log_png");
  for (const auto& name : file_names(frames)) EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
}

}  // namespace
}  // namespace ff::test
