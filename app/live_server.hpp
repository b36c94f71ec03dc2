#pragma once
// The HTTP side of `formflight live` (cpp-httplib, Debian's libcpp-httplib): one page, a frame
// stream pulled by the client, an input channel and a state endpoint (docs/LIVE.md, "Protocol"):
//   GET  /                    the page (assets/live/index.html)
//   GET  /frame?after=N       the first frame newer than N as image/jpeg (long poll, up to 2 s, else
//                             204); headers X-Frame (its number) and X-Input-Seq (the last input
//                             request that had reached the overlay when it was drawn)
//   POST /input               text/plain event lines (live_input.hpp); 200 {"seq":S}; 400 malformed
//                             (no effect), 413 too large, 503 when the inbox is full
//   GET  /state               JSON: frame, time, parameters in force, widget rectangles
// Safety: with a token (any bind other than loopback) every request must carry ?token=T, else 403;
// without one the Host header must name the loopback address (no DNS rebinding), else 403. At most
// max_clients frame requests wait at once (503 beyond), a fixed pool of worker threads with a
// bounded backlog serves the connections (the accept loop waits when it is full), bodies are
// limited to kMaxInputBodyBytes, and read and write time-outs drop a stalled or vanished client.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "app/live_frames.hpp"
#include "render/overlay_input.hpp"

namespace ff {

// Input requests waiting for the GL thread; bounded (kInboxEvents events).
class LiveInbox {
 public:
  static constexpr std::size_t kInboxEvents = 512;
  // Appends the events of one request and returns its sequence number (1, 2, ...); 0 when they do
  // not fit (nothing is added).
  std::uint64_t push(std::vector<render::InputEvent> events);
  struct Entry {
    std::uint64_t seq;
    render::InputEvent event;
  };
  std::vector<Entry> take_all();

 private:
  std::mutex mutex_;
  std::deque<Entry> events_;
  std::uint64_t last_seq_ = 0;
};

// The JSON the GL thread last published for GET /state.
class LiveStateBoard {
 public:
  void set(std::string json) {
    std::lock_guard lock(mutex_);
    json_ = std::move(json);
  }
  std::string get() const {
    std::lock_guard lock(mutex_);
    return json_;
  }

 private:
  mutable std::mutex mutex_;
  std::string json_ = "{}";
};

struct LiveServerOptions {
  std::string bind = "127.0.0.1";
  int port = 8080;        // 0: any free port
  std::string token;      // empty: no token (loopback binds)
  std::string page_html;  // served at /
  std::size_t max_clients = 4;
};

bool is_loopback_address(const std::string& address);
// 32 hex digits from std::random_device (the kernel's random source on Linux).
std::string random_token();

class LiveServer {
 public:
  // Binds (throws std::runtime_error naming the address when it cannot) and serves on a thread.
  LiveServer(LiveServerOptions options, LiveFrameSlot& frames, LiveInbox& inbox, const LiveStateBoard& state);
  ~LiveServer();  // stops serving and joins
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;

  int port() const { return port_; }
  // http://ADDR:PORT/ (with ?token=T when there is a token).
  std::string url() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
  std::thread thread_;
};

}  // namespace ff
