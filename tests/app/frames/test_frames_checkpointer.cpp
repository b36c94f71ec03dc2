// When render and replay write their frames checkpoint: `--checkpoint-every 0` means what it
// means for `run` (no periodic checkpoints, only the one a signal asks for); a positive
// interval checkpoints once that much wall time has passed.
#include <gtest/gtest.h>

#include <csignal>
#include <vector>

#include "app/frames/frames_checkpoint.hpp"
#include "app/io/interrupt_guard.hpp"

namespace ff::test {
namespace {

int checkpoints_after_frames(double every_s, int frames) {
  InterruptGuard guard;
  int written = 0;
  FrameCheckpointer checkpointer(every_s, 0, [&](const FramesOnDisk&) { ++written; });
  const std::vector<std::uint64_t> hashes(static_cast<std::size_t>(frames), 7);
  for (int k = 1; k <= frames; ++k) checkpointer.frame_written(k, hashes);
  return written;
}

TEST(FramesCheckpointer, ZeroMeansOnlyOnASignal) {
  EXPECT_EQ(checkpoints_after_frames(0.0, 5), 0);
  // Designed to fail the other way: a tiny interval checkpoints after every frame.
  EXPECT_EQ(checkpoints_after_frames(1e-12, 5), 5);
  EXPECT_EQ(checkpoints_after_frames(3600.0, 5), 0);
}

TEST(FramesCheckpointer, ZeroStillCheckpointsWhenASignalAsks) {
  InterruptGuard guard;
  int written = 0;
  FrameCheckpointer checkpointer(0.0, 0,
                                 [&](const FramesOnDisk& on_disk) { written = static_cast<int>(on_disk.frames_done); });
  const std::vector<std::uint64_t> hashes(3, 7);
  checkpointer.frame_written(1, hashes);
  std::raise(SIGTERM);
  EXPECT_THROW(checkpointer.frame_written(2, hashes), FramesInterrupted);
  EXPECT_EQ(written, 2);
}

}  // namespace
}  // namespace ff::test
