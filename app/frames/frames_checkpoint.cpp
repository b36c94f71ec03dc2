// Checkpoints of the frame-writing commands (see frames_checkpoint.hpp).
#include "app/frames/frames_checkpoint.hpp"

#include <string>

#include "app/io/checkpoint.hpp"
#include "app/io/interrupt_guard.hpp"
#include "app/io/state_hash.hpp"

namespace ff {

std::filesystem::path frames_checkpoint_path(const std::filesystem::path& out_dir) {
  return out_dir / "checkpoint.ffck";
}

void remove_frames_checkpoint(const std::filesystem::path& out_dir) {
  std::error_code ec;
  std::filesystem::remove(frames_checkpoint_path(out_dir), ec);
  if (ec) throw IoError("cannot remove " + frames_checkpoint_path(out_dir).string() + ": " + ec.message());
}

std::string frames_interrupted_state(const FramesInterrupted& e) {
  return " after " + std::to_string(e.frames_done) + " frames; checkpoint written";
}

bool frames_checkpoint_kept(const std::filesystem::path& out_dir) {
  std::error_code ec;
  return !out_dir.empty() && std::filesystem::exists(frames_checkpoint_path(out_dir), ec);
}

void write_frames_checkpoint(const std::filesystem::path& out_dir, const std::string& command, std::uint64_t input_hash,
                             const std::string& input_path, const FramesOnDisk& frames,
                             const std::function<void(StateWriter&)>& write_options) {
  StateWriter w;
  w.tag(command);
  write_options(w);
  w.i64(frames.frames_done);
  w.u64(frames.image_hashes.size());
  for (std::uint64_t h : frames.image_hashes) w.u64(h);
  w.tag("end");
  write_checkpoint(frames_checkpoint_path(out_dir), {command, input_hash, input_path, w.bytes()});
}

FramesOnDisk read_frames_checkpoint(const std::filesystem::path& out_dir, const std::string& command,
                                    std::uint64_t& input_hash, const std::function<void(StateReader&)>& read_options) {
  const std::filesystem::path file = frames_checkpoint_path(out_dir);
  const Checkpoint c = read_checkpoint(file, command);
  input_hash = c.input_hash;
  FramesOnDisk frames;
  try {
    StateReader r(c.payload);
    r.tag(command);
    read_options(r);
    frames.frames_done = r.i64();
    const std::uint64_t n = r.u64();
    if (n > r.remaining() / sizeof(std::uint64_t) || static_cast<long long>(n) != frames.frames_done ||
        frames.frames_done < 0)
      throw StateFormatError("checkpoint: inconsistent frame count");
    frames.image_hashes.resize(n);
    for (std::uint64_t& h : frames.image_hashes) h = r.u64();
    r.tag("end");
  } catch (const StateFormatError& e) {
    throw CheckpointError(file.string() + ": " + e.what());
  }
  return frames;
}

FrameCheckpointer::FrameCheckpointer(double every_s, long long resume_from, Write write)
    : every_s_(every_s), resume_from_(resume_from), write_(std::move(write)), last_(std::chrono::steady_clock::now()) {}

void FrameCheckpointer::frame_written(long long frames, const std::vector<std::uint64_t>& hashes) {
  const int signal = InterruptGuard::interrupt_signal();
  // While a resume only checks the frames on disk, the checkpoint on disk already covers them.
  if (frames <= resume_from_) {
    if (signal != 0) throw FramesInterrupted(signal, resume_from_);
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  const bool due = every_s_ > 0.0 && std::chrono::duration<double>(now - last_).count() >= every_s_;
  if (signal == 0 && !due) return;
  write_({frames, std::vector<std::uint64_t>(hashes.begin(), hashes.begin() + frames)});
  last_ = now;
  if (signal != 0) throw FramesInterrupted(signal, frames);
}

ResumingFrameSink::ResumingFrameSink(std::unique_ptr<FrameSink> inner, long long resume_from,
                                     std::vector<std::uint64_t> resume_hashes, Written on_written)
    : inner_(std::move(inner)),
      resume_from_(resume_from),
      resume_hashes_(std::move(resume_hashes)),
      on_written_(std::move(on_written)) {}

void ResumingFrameSink::write(const std::uint8_t* rgba) {
  const std::size_t bytes = static_cast<std::size_t>(width_px()) * height_px() * 4;
  hashes_.push_back(image_hash({rgba, bytes}));
  if (frames_ < resume_from_) {
    const auto q = static_cast<std::size_t>(frames_);
    if (q >= resume_hashes_.size() || resume_hashes_[q] != hashes_.back())
      throw FramesDiverged("diverged at frame " + std::to_string(frames_) +
                           ": the resumed run draws another image than the one written before the checkpoint");
  } else {
    inner_->write(rgba);
  }
  ++frames_;
  if (on_written_) on_written_(frames_, hashes_);
}

}  // namespace ff
