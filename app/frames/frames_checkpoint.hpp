#pragma once
// What the frame-writing commands (`render` and `replay` into a PNG folder) share about their
// checkpoints (docs/RELIABILITY.md, "Other commands"): DIR/checkpoint.ffck records how many frames
// are on disk and the image hash of each. A resume runs the command again from frame 0, draws the
// frames before the checkpoint without writing them and checks each one's image hash against the
// checkpoint, then writes the rest; this needs no saved renderer, overlay or encoder state.
//
// FrameCheckpointer decides, after each frame is on disk, when to write the next checkpoint:
// every `every_s` seconds of wall time and at once on SIGINT or SIGTERM (InterruptGuard), after
// which it throws FramesInterrupted.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/frames/frame_sink.hpp"
#include "sim/state_stream.hpp"

namespace ff {

// DIR/checkpoint.ffck.
std::filesystem::path frames_checkpoint_path(const std::filesystem::path& out_dir);
// Once every output is complete. Throws IoError when the checkpoint cannot be removed.
void remove_frames_checkpoint(const std::filesystem::path& out_dir);

struct FramesOnDisk {
  long long frames_done = 0;                // frames 0..frames_done - 1 are on disk
  std::vector<std::uint64_t> image_hashes;  // one per frame on disk (app/io/state_hash.hpp, image_hash)
};

// A frames checkpoint of `command` (checkpoint.hpp) whose payload is the command's name, its
// options (what write_options appends), the frames on disk and an end tag. Written atomically to
// frames_checkpoint_path(out_dir). Throws IoError.
void write_frames_checkpoint(const std::filesystem::path& out_dir, const std::string& command, std::uint64_t input_hash,
                             const std::string& input_path, const FramesOnDisk& frames,
                             const std::function<void(StateWriter&)>& write_options);
// Reads one back: read_options reads what write_options appended. The input hash is returned for
// require_same_inputs once the inputs are known. Throws CheckpointError (missing, damaged, of
// another command or version, or inconsistent).
FramesOnDisk read_frames_checkpoint(const std::filesystem::path& out_dir, const std::string& command,
                                    std::uint64_t& input_hash, const std::function<void(StateReader&)>& read_options);

// SIGINT or SIGTERM: a checkpoint of `frames_done` frames is on disk.
class FramesInterrupted : public std::runtime_error {
 public:
  FramesInterrupted(int signal, long long frames_done)
      : std::runtime_error("interrupted"), signal(signal), frames_done(frames_done) {}
  int signal;
  long long frames_done;
};

// What an interrupted frame-writing command kept, for its message (app/cli/long_command.hpp):
// " after N frames; checkpoint written".
std::string frames_interrupted_state(const FramesInterrupted& e);
// Whether out_dir (not empty) holds a frames checkpoint.
bool frames_checkpoint_kept(const std::filesystem::path& out_dir);

// A resumed run drew another image than the one on disk: what() names the frame.
class FramesDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FrameCheckpointer {
 public:
  using Write = std::function<void(const FramesOnDisk&)>;
  // every_s >= 0 seconds of wall time between checkpoints; 0: only when a signal asks for one,
  // as for `run` (docs/RELIABILITY.md); frames 0..resume_from - 1 are covered by the checkpoint
  // already on disk; write stores a checkpoint (throws IoError). Call inside an InterruptGuard.
  FrameCheckpointer(double every_s, long long resume_from, Write write);
  // After frame `frames - 1` and all before it are on disk (or, before resume_from, checked);
  // hashes holds at least `frames` image hashes. Throws FramesInterrupted after a signal.
  void frame_written(long long frames, const std::vector<std::uint64_t>& hashes);

 private:
  double every_s_;
  long long resume_from_;
  Write write_;
  std::chrono::steady_clock::time_point last_;
};

// A sink in front of the real output that hashes every frame; frames before resume_from are only
// checked against resume_hashes (FramesDiverged on a difference) and not passed on; after each
// frame, on_written(frames so far, hashes) runs (on the thread that writes the frames).
class ResumingFrameSink final : public FrameSink {
 public:
  using Written = std::function<void(long long frames, const std::vector<std::uint64_t>& hashes)>;
  ResumingFrameSink(std::unique_ptr<FrameSink> inner, long long resume_from, std::vector<std::uint64_t> resume_hashes,
                    Written on_written);
  void write(const std::uint8_t* rgba) override;
  void finish() override { inner_->finish(); }
  long long frames_written() const override { return frames_; }
  int width_px() const override { return inner_->width_px(); }
  int height_px() const override { return inner_->height_px(); }

 private:
  std::unique_ptr<FrameSink> inner_;
  long long resume_from_;
  std::vector<std::uint64_t> resume_hashes_, hashes_;
  Written on_written_;
  long long frames_ = 0;
};

}  // namespace ff
