#pragma once
// The HTTP side of `formflight live` (Boost.Beast on Boost.Asio, one I/O thread; docs/LIVE.md,
// "Protocol" and "Threat model"): one page, a frame stream pulled by the client, an input channel
// and a state endpoint:
//   GET  /                    the page (assets/live/index.html); with ?token=T a 303 to the same URL
//                             without it, setting the token cookie
//   GET  /frame?after=N       the first frame newer than N as image/jpeg (long poll, up to 2 s, else
//                             204); headers X-Frame (its number) and X-Input-Seq (the last input
//                             request that had reached the overlay when it was drawn)
//   POST /input               text/plain event lines (live_input.hpp); 200 {"seq":S}; 400 malformed
//                             (no effect), 413 too large, 503 when the inbox is full
//   GET  /state               JSON: frame, time, parameters in force, widget rectangles
// Every request is read within LiveHttpLimits and checked by the access rules of live_access.hpp
// before any work is done for it; every answer carries the security headers (no framing, no
// sniffing, no referrer, no caching).
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "app/live/live_frames.hpp"
#include "app/live/live_http_limits.hpp"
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
  std::string bind = "127.0.0.1";  // an address or a name; its first resolved address is bound
  int port = 8080;                 // 0: any free port
  // Empty: none when the bound address is loopback (127.0.0.0/8, ::1), else one from random_token().
  std::string token;
  std::string page_html;  // served at /
  LiveHttpLimits limits;
};

class LiveServer {
 public:
  // Binds (throws std::runtime_error naming the address when it cannot) and serves on a thread.
  LiveServer(LiveServerOptions options, LiveFrameSlot& frames, LiveInbox& inbox, const LiveStateBoard& state);
  // Closes the listening socket and every connection (whatever their clients do) and joins, in
  // well under a second.
  ~LiveServer();
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;

  int port() const;
  bool has_token() const;
  // http://ADDR:PORT/ (with ?token=T when there is a token: the one place the token is printed).
  std::string url() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace ff
