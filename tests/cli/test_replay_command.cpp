// `formflight replay` as a user runs it: bad lines are exit 2 with FILE:LINE:COL and leave no
// output; --hash prints the hash lines; outputs are never overwritten without --force; MP4
// output puts the snapshots beside the video; --record writes a replay file.
#include <gtest/gtest.h>

#include <regex>

#include "support/process_runner.hpp"
#include "support/replay_support.hpp"

namespace ff::test {
namespace {

class ReplayCommand : public ::testing::Test {
 protected:
  ProcessResult replay(const std::string& text, const std::string& args) {
    write_text(dir_ / "r.replay", text);
    return run_formflight("replay '" + (dir_ / "r.replay").string() + "' --quiet --gl osmesa " + args);
  }
  TempDir dir_;
};

TEST_F(ReplayCommand, BadLinesAreErrorsBeforeAnythingRuns) {
  const std::string out = (dir_ / "out").string();
  const std::string rec = (dir_ / "rec.replay").string();
  const struct {
    std::string body, position, part;
  } cases[] = {
      {"@frame 2\nset thrust.epsilom 1e-6\n", ":8:5: ", "valid names: thrust.epsilon, thrust.power, thruster.K"},
      {"@frame 2\nset thruster.3 off\n", ":8:1: ", "the formation has 2 satellites"},
      {"@frame 20\npause\n", ":7:1: ", "frame 20 is past the end"},
      {"@frame 2\nclick \"Thrusters/Satellite 9\"\n",
       ":8:1: ", "unknown widget \"Thrusters/Satellite 9\"; the overlay's widgets:"},
      {"@frame 2\nsnapshot \"../x\"\n", ":8:10: ", "plain file name"},
  };
  for (const auto& c : cases) {
    const ProcessResult r = replay(tandem_header(10) + c.body, "--out '" + out + "' --record '" + rec + "' --hash");
    EXPECT_EQ(r.exit_code, 2) << c.body;
    EXPECT_EQ(r.err.rfind((dir_ / "r.replay").string() + c.position, 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.part), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(std::filesystem::exists(out)) << "output created for a bad line";
    EXPECT_FALSE(std::filesystem::exists(rec));
  }
  // A bad scenario is reported at its own line (the file also lacks [run]: both are listed).
  write_text(dir_ / "bad.toml", "title = \"bad\"\n[model]\ngravity = \"j3\"\n");
  const ProcessResult r = replay("scenario \"bad.toml\"\nframes 3\n", "--out '" + out + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find((dir_ / "bad.toml").string() + ":3:11: model.gravity"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find((dir_ / "bad.toml").string() + ":1:1: missing [run] table"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(ReplayCommand, HashLinesAndNoOverwriteWithoutForce) {
  const std::string text = tandem_header(4) + "@frame 1\nsnapshot \"one\"\n";
  const std::string out = (dir_ / "out").string();
  const ProcessResult r = replay(text, "--out '" + out + "' --hash");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::regex lines("(frame [0-3] sim [0-9a-f]{16} image [0-9a-f]{16}\n){4}final sim [0-9a-f]{16}\n");
  EXPECT_TRUE(std::regex_match(r.out, lines)) << r.out;
  EXPECT_NE(r.out.find("final sim " + r.out.substr(r.out.find("frame 3 sim ") + 12, 16)), std::string::npos)
      << "the final hash is the last frame's";
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "frame_000003.png"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "one.png"));

  const auto before = std::filesystem::last_write_time(dir_ / "out" / "one.png");
  const ProcessResult again = replay(text, "--out '" + out + "'");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("output exists (use --force to overwrite)"), std::string::npos) << again.err;
  EXPECT_EQ(std::filesystem::last_write_time(dir_ / "out" / "one.png"), before);
  const ProcessResult forced = replay(text, "--out '" + out + "' --force --hash");
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_EQ(forced.out, r.out);  // the same run, the same hashes
}

TEST_F(ReplayCommand, VideoWithSnapshotsBesideItAndARecording) {
  const std::string text = tandem_header(6) + "@frame 2\nsnapshot \"two\"\nset thruster.2 off\n";
  const ProcessResult r =
      replay(text, "--out '" + (dir_ / "video" / "run.mp4").string() + "' --record '" + (dir_ / "run.replay").string() +
                       "' --frames-dir '" + (dir_ / "frames").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(std::filesystem::file_size(dir_ / "video" / "run.mp4"), 0u);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "frames" / "frame_000005.png"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "frames" / "frame_000006.png"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "video" / "two.png"));
  const std::string recording = read_text(dir_ / "run.replay");
  EXPECT_NE(recording.find("@frame 2\nsnapshot \"two\"\nset thruster.2 off\napplied thruster.2 off\n"),
            std::string::npos)
      << recording;
  // The recording names the scenario relative to itself, so it plays from where it is.
  const ProcessResult replayed = run_formflight("replay '" + (dir_ / "run.replay").string() +
                                                "' --quiet --gl osmesa --out '" + (dir_ / "again").string() + "'");
  EXPECT_EQ(replayed.exit_code, 0) << replayed.err;
}

}  // namespace
}  // namespace ff::test
