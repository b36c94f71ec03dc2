#pragma once
// What one client can make the live server hold (docs/LIVE.md, "Threat model"). Every request is
// read within these limits before any work is done for it; a request over one gets its status
// code and the connection is closed (its unread rest is never buffered).
#include <chrono>
#include <cstddef>

#include "app/live/live_input.hpp"

namespace ff {

struct LiveHttpLimits {
  // The request line and every header line together (then 431); a browser's requests here take
  // well under 2 KiB.
  std::size_t header_bytes = 8192;
  std::size_t header_lines = 64;    // then 431
  std::size_t target_bytes = 2048;  // the request target (path and query), then 414
  // POST /input only, and only with Content-Length (no Transfer-Encoding, no Content-Encoding).
  std::size_t body_bytes = kMaxInputBodyBytes;  // then 413
  // From the end of the previous answer (or the connection's start) to the last byte of the next
  // request: a client that sends slowly, or not at all, is dropped when it runs out.
  std::chrono::milliseconds request_deadline{5000};
  std::chrono::milliseconds write_deadline{5000};  // to write one answer
  std::size_t connections = 128;                   // open at once, from all clients (beyond: closed at once)
  std::size_t connections_per_address = 48;        // from one client address
  std::size_t waiting_frames = 32;                 // GET /frame long polls waiting, from all clients (then 503)
  std::size_t waiting_frames_per_address = 8;
  std::chrono::milliseconds frame_wait{2000};  // a long poll's wait before 204
  // A long poll for a frame more than this many frames ahead of the latest cannot be answered by
  // waiting a few frame periods: it gets the latest frame at once (so a client that is ahead, e.g.
  // of a restarted session, catches up; and no request holds a waiting slot for nothing).
  long long frames_ahead = 3;
};

}  // namespace ff
