#pragma once
// The frames of a live session on their way to the clients: the GL thread publishes each drawn
// frame into one latest-value slot (it never waits for a client); a client's request waits for a
// frame newer than the one it has, takes the latest (frames in between are skipped: frames go out
// at the rate each client consumes them, one in flight per client) and gets it as JPEG. A frame is
// encoded once, by the first client that asks for it (libjpeg-turbo, tjCompress2, 4:2:0).
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace ff {

struct LiveFrame {
  long long frame = -1;         // frame number (0-based)
  std::uint64_t input_seq = 0;  // sequence number of the last input request whose events had reached the overlay
  int width_px = 0, height_px = 0;
  std::vector<std::uint8_t> rgba;  // top row first
};

// RGBA8 (top row first) to a baseline JPEG of the given quality (1..100). Throws std::runtime_error.
std::string encode_jpeg(const std::uint8_t* rgba, int width_px, int height_px, int quality);

class LiveFrameSlot {
 public:
  explicit LiveFrameSlot(int jpeg_quality = 80) : quality_(jpeg_quality) {}

  // A buffer for the GL thread to fill: the one published last-but-one when no client holds it
  // any more (so steady state allocates nothing), else a new one.
  std::shared_ptr<LiveFrame> buffer();
  void publish(std::shared_ptr<LiveFrame> frame);
  // Ends all waits (shutdown); later waits return at once.
  void close();

  struct Encoded {
    long long frame = -1;
    std::uint64_t input_seq = 0;
    std::shared_ptr<const std::string> jpeg;
  };
  // Waits up to `timeout` for a frame newer than `after` and returns the latest as JPEG; frame -1
  // (and no jpeg) on timeout or after close().
  Encoded wait_newer(long long after, std::chrono::milliseconds timeout);
  long long latest_frame() const;
  // Waits up to `timeout` for a frame newer than `after` without encoding it; returns the latest
  // frame's number (-1 when none), at once after close().
  long long wait_published(long long after, std::chrono::milliseconds timeout);
  bool closed() const;

 private:
  int quality_;
  mutable std::mutex mutex_;
  std::condition_variable published_;
  std::shared_ptr<LiveFrame> latest_, spare_;
  long long jpeg_frame_ = -1;
  std::shared_ptr<const std::string> jpeg_;
  bool closed_ = false;
};

}  // namespace ff
