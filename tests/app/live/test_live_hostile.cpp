// Hostile clients against the live HTTP server (app/live/live_server.hpp) on loopback, without GL: each
// attack of docs/LIVE.md's threat model is made as a client would make it, with raw sockets and
// bounded loops, and must be answered within its limit. Meanwhile a prober asks for /state every
// 50 ms and must always be answered within 200 ms, and the process's resident memory may grow by
// at most 16 MB across the whole suite (the attacks send hundreds of megabytes in all).
//
// Built twice: test_live_hostile_raised (FORMFLIGHT_HOSTILE_RAISED_LIMIT) gives the server a
// request deadline of a minute instead of 5 s, and its slow-client check must then fail (a WILL_FAIL
// test): the checks see the limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/live/live_access.hpp"
#include "app/live/live_http_client.hpp"
#include "app/live/live_server.hpp"
#include "support/raw_http_client.hpp"

namespace ff {
namespace {

using namespace std::chrono_literals;
using test::body_of_answer;
using test::RawClient;
using test::status_of_answer;

double resident_mb() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

double now_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

LiveHttpLimits suite_limits() {
  LiveHttpLimits limits;
#ifdef FORMFLIGHT_HOSTILE_RAISED_LIMIT
  limits.request_deadline = 60s;
#endif
  return limits;
}

// A server fed with 320x180 frames at 30 fps, and a /state prober.
class LiveHostile : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    LiveServerOptions o;
    o.port = 0;
    o.page_html = "<html>page</html>";
    o.limits = suite_limits();
    server_ = std::make_unique<LiveServer>(o, frames_, inbox_, state_);
    state_.set("{\"frame\":0}");
    publisher_ = std::thread([] {
      for (long long q = 0; !stop_; ++q) {
        auto f = frames_.buffer();
        f->frame = q;
        f->width_px = 320;
        f->height_px = 180;
        f->rgba.assign(320 * 180 * 4, static_cast<std::uint8_t>(q * 7));
        frames_.publish(f);
        std::this_thread::sleep_for(33ms);
      }
    });
    prober_ = std::thread([] {
      LiveHttpClient c("127.0.0.1", server_->port(), 2s);
      while (!stop_) {
        const double t0 = now_ms();
        const int status = c.get("/state").status;
        const double took = now_ms() - t0;
        if (status != 200) ++probe_failures_;
        double worst = worst_state_ms_.load();
        while (took > worst && !worst_state_ms_.compare_exchange_weak(worst, took)) {
        }
        ++probes_;
        std::this_thread::sleep_for(50ms);
      }
    });
    std::this_thread::sleep_for(300ms);  // the first frames, the prober's connection
    start_rss_mb_ = resident_mb();
  }
  static void TearDownTestSuite() {
    stop_ = true;
    prober_.join();
    publisher_.join();
    server_.reset();
  }
  int port() const { return server_->port(); }
  std::string host() const { return "127.0.0.1:" + std::to_string(port()); }
  // A request head from this suite's own client (a valid Host), `extra` header lines included.
  std::string head(const std::string& request_line, const std::string& extra = "") const {
    return request_line + "\r\nHost: " + host() + "\r\n" + extra + "\r\n";
  }
  // Sends `head` then up to `body_bytes` of `chunk`; returns the answer and how long it took after
  // the head was sent.
  struct Outcome {
    std::string answer;
    double ms = 0;
    std::size_t body_sent = 0;
  };
  Outcome attack(const std::string& head_bytes, const std::string& chunk = "", std::size_t body_bytes = 0) {
    RawClient c(port());
    EXPECT_TRUE(c.connected());
    c.send(head_bytes);
    const double t0 = now_ms();
    Outcome o;
    if (body_bytes) o.body_sent = c.send_repeated(chunk, body_bytes);
    o.answer = c.read_all(3s);
    o.ms = now_ms() - t0;
    return o;
  }

  static inline LiveFrameSlot frames_{80};
  static inline LiveInbox inbox_;
  static inline LiveStateBoard state_;
  static inline std::unique_ptr<LiveServer> server_;
  static inline std::thread publisher_, prober_;
  static inline std::atomic<bool> stop_{false};
  static inline std::atomic<double> worst_state_ms_{0};
  static inline std::atomic<int> probes_{0}, probe_failures_{0};
  static inline double start_rss_mb_ = 0;
};

constexpr std::size_t kMB = 1024 * 1024;

// 1. Bodies: only Content-Length, at most 4 KiB, nothing encoded; refused before they are read.
TEST_F(LiveHostile, BodiesAreRefusedWhateverTheFraming) {
  const std::string chunk = "10000\r\n" + std::string(0x10000, 'a') + "\r\n";
  Outcome chunked = attack(
      head("POST /input HTTP/1.1", "Transfer-Encoding: chunked\r\nOrigin: http://" + host() + "\r\n"), chunk, 50 * kMB);
  EXPECT_EQ(status_of_answer(chunked.answer), 411) << chunked.answer;
  EXPECT_LT(chunked.body_sent, 8 * kMB);  // the server stopped reading: the rest was never sent
  Outcome unsized =
      attack(head("POST /input HTTP/1.1", "Origin: http://" + host() + "\r\n"), std::string(65536, 'a'), 50 * kMB);
  EXPECT_EQ(status_of_answer(unsized.answer), 411) << unsized.answer;
  Outcome patch =
      attack(head("PATCH /input HTTP/1.1", "Content-Length: 20971520\r\n"), std::string(65536, 'a'), 20 * kMB);
  EXPECT_EQ(status_of_answer(patch.answer), 405) << patch.answer;
  Outcome gzip = attack(head("POST /input HTTP/1.1",
                             "Content-Length: 4000\r\nContent-Encoding: gzip\r\nOrigin: http://" + host() + "\r\n"),
                        std::string(4000, '\x1f'), 4000);
  EXPECT_EQ(status_of_answer(gzip.answer), 415) << gzip.answer;
  Outcome large = attack(head("POST /input HTTP/1.1", "Content-Length: 52428800\r\nOrigin: http://" + host() + "\r\n"),
                         std::string(65536, 'a'), 50 * kMB);
  EXPECT_EQ(status_of_answer(large.answer), 413) << large.answer;
  for (const Outcome* o : {&chunked, &unsized, &patch, &gzip, &large}) EXPECT_LT(o->ms, 2000.0);
  EXPECT_TRUE(inbox_.take_all().empty());
}

// 2. Header lines: their count and bytes are capped, the request line too.
TEST_F(LiveHostile, HeadersAndRequestLinesAreCapped) {
  Outcome many = attack("GET /state HTTP/1.1\r\n", "X-a: b\r\n", 200000 * 8);
  EXPECT_EQ(status_of_answer(many.answer), 431) << many.answer;
  Outcome lines = attack(head("GET /state HTTP/1.1", [] {
    std::string s;
    for (int i = 0; i < 100; ++i) s += "X-" + std::to_string(i) + ": b\r\n";
    return s;
  }()));
  EXPECT_EQ(status_of_answer(lines.answer), 431) << lines.answer;
  Outcome long_header = attack("GET /state HTTP/1.1\r\nX-a: ", std::string(65536, 'a'), 20 * kMB);
  EXPECT_EQ(status_of_answer(long_header.answer), 431) << long_header.answer;
  Outcome long_line = attack("GET /", std::string(65536, 'a'), 20 * kMB);
  EXPECT_EQ(status_of_answer(long_line.answer), 431) << long_line.answer;
  Outcome long_target = attack(head("GET /state?" + std::string(3000, 'a') + " HTTP/1.1"));
  EXPECT_EQ(status_of_answer(long_target.answer), 414) << long_target.answer;
  for (const Outcome* o : {&many, &long_header, &long_line}) EXPECT_LT(o->body_sent, 8 * kMB);
}

// 2. Slow clients: a deadline for the whole request, not per byte; 20 of them cost /state nothing.
TEST_F(LiveHostile, SlowClientsAreDroppedAtTheRequestDeadline) {
  const std::string request = head("GET /state HTTP/1.1");
  std::vector<std::unique_ptr<RawClient>> slow;
  for (int i = 0; i < 20; ++i) slow.push_back(std::make_unique<RawClient>(port()));
  const double t0 = now_ms();
  // One byte per client every 250 ms (the whole request would take 15 s): all must be closed by the
  // server at its 5 s deadline.
  std::size_t at = 0;
  int closed = 0;
  while (now_ms() - t0 < 6500 && closed < 20) {
    closed = 0;
    for (auto& c : slow) {
      if (!c->closed_by_server()) {
        c->send(request.substr(at % request.size(), 1));
        c->read_all(0ms);
      }
      closed += c->closed_by_server();
    }
    ++at;
    std::this_thread::sleep_for(250ms);
  }
  const double took = now_ms() - t0;
  EXPECT_EQ(closed, 20) << "slow clients still connected after " << took << " ms";
  EXPECT_LT(took, 6500.0);
}

// 3. Long polls: `after` far ahead is answered at once, so a few requests cannot hold the slots.
TEST_F(LiveHostile, FarAheadLongPollsAnswerAtOnce) {
  std::vector<std::unique_ptr<RawClient>> polls;
  const double t0 = now_ms();
  for (int i = 0; i < 4; ++i) {
    polls.push_back(std::make_unique<RawClient>(port()));
    polls.back()->send(head("GET /frame?after=9223372036854775807 HTTP/1.1"));
  }
  for (auto& p : polls) {
    const std::string answer = p->read_answer(300ms);
    EXPECT_EQ(status_of_answer(answer), 200) << answer.substr(0, 200);  // the latest frame, at once
  }
  EXPECT_LT(now_ms() - t0, 1000.0);
  LiveHttpClient viewer("127.0.0.1", port());
  const long long latest = frames_.latest_frame();
  for (int i = 0; i < 5; ++i) EXPECT_EQ(viewer.get("/frame?after=" + std::to_string(latest + i)).status, 200);
}

// 4. Cross-site: input only from the session's own origin; the page cannot be framed.
TEST_F(LiveHostile, OtherOriginsCannotDriveOrFrameTheSession) {
  const std::string body = "mouse move 10 10\n";
  const std::string length = "Content-Length: " + std::to_string(body.size()) + "\r\n";
  for (const std::string origin :
       {"Origin: http://evil.example\r\n", "Origin: null\r\n", "Sec-Fetch-Site: cross-site\r\n", ""}) {
    Outcome o = attack(head("POST /input HTTP/1.1", length + "Content-Type: text/plain\r\n" + origin) + body);
    EXPECT_EQ(status_of_answer(o.answer), 403) << origin << o.answer;
  }
  EXPECT_TRUE(inbox_.take_all().empty());
  Outcome own =
      attack(head("POST /input HTTP/1.1", length + "Origin: http://" + host() + "\r\nConnection: close\r\n") + body);
  EXPECT_EQ(status_of_answer(own.answer), 200) << own.answer;
  EXPECT_EQ(inbox_.take_all().size(), 1u);
  for (const std::string target : {"/", "/state", "/nothing"}) {
    Outcome o = attack(head("GET " + target + " HTTP/1.1", "Connection: close\r\n"));
    for (const char* header :
         {"X-Frame-Options: DENY", "Content-Security-Policy: frame-ancestors 'none'", "X-Content-Type-Options: nosniff",
          "Referrer-Policy: no-referrer", "Cache-Control: no-store"})
      EXPECT_NE(o.answer.find(std::string(header) + "\r\n"), std::string::npos) << target << ": " << header;
  }
}

// 5. Ranges: ignored, so an answer is never larger than the resource.
TEST_F(LiveHostile, RangesDoNotAmplify) {
  std::string ranges = "Range: bytes=0-";
  for (int i = 0; i < 1500; ++i) ranges += ",0-";
  ranges += "\r\nConnection: close\r\n";
  Outcome page = attack(head("GET / HTTP/1.1", ranges));
  EXPECT_EQ(status_of_answer(page.answer), 200);
  EXPECT_EQ(body_of_answer(page.answer), "<html>page</html>");
  Outcome frame = attack(head("GET /frame?after=-1 HTTP/1.1", ranges));
  EXPECT_EQ(status_of_answer(frame.answer), 200);
  EXPECT_LT(frame.answer.size(), 320u * 180u * 4u);  // one JPEG
  Outcome refused = attack("GET / HTTP/1.1\r\nHost: evil.example\r\n" + ranges + "\r\n");
  EXPECT_EQ(status_of_answer(refused.answer), 403);
  EXPECT_LT(refused.answer.size(), 1024u);
}

// 9. Error messages quote input printable and short.
TEST_F(LiveHostile, MessagesQuoteInputSafely) {
  const std::string body = "mouse <script>alert(1)</script>" + std::string(60, '\x01') + "\xff\n";
  Outcome o = attack(head("POST /input HTTP/1.1", "Content-Length: " + std::to_string(body.size()) +
                                                      "\r\nOrigin: http://" + host() + "\r\nConnection: close\r\n") +
                     body);
  EXPECT_EQ(status_of_answer(o.answer), 400);
  EXPECT_NE(o.answer.find("Content-Type: text/plain"), std::string::npos);
  const std::string message = body_of_answer(o.answer);
  EXPECT_LE(message.size(), 205u) << message;
  for (char c : message.substr(0, message.size() - 1)) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << message;
}

// Across every test above: memory and /state held.
TEST_F(LiveHostile, ZzAcrossTheSuiteMemoryAndStateHeld) {
  const double growth_mb = resident_mb() - start_rss_mb_;
  std::printf("hostile suite: resident memory grew %.1f MB; %d /state probes, worst %.1f ms, %d failed\n", growth_mb,
              probes_.load(), worst_state_ms_.load(), probe_failures_.load());
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer keeps freed blocks in its quarantine and adds shadow memory, so resident
  // memory says nothing about the server here; the uninstrumented build checks the bound.
  (void)growth_mb;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  (void)growth_mb;
#else
  EXPECT_LE(growth_mb, 16.0);
#endif
#else
  EXPECT_LE(growth_mb, 16.0);
#endif
  EXPECT_LE(worst_state_ms_.load(), 200.0);
  EXPECT_EQ(probe_failures_.load(), 0);
  EXPECT_GT(probes_.load(), 20);
}

// 6. Loopback by the parsed address: 127.0.0.2 gets no token, and its printed URL works.
TEST(LiveHostileBind, AnyLoopbackAddressWorksWithoutToken) {
  LiveFrameSlot frames;
  LiveInbox inbox;
  LiveStateBoard state;
  LiveServerOptions o;
  o.bind = "127.0.0.2";
  o.port = 0;
  LiveServer server(o, frames, inbox, state);
  EXPECT_FALSE(server.has_token());
  EXPECT_EQ(server.url(), "http://127.0.0.2:" + std::to_string(server.port()) + "/");
  LiveHttpClient c("127.0.0.2", server.port());
  EXPECT_EQ(c.get("/state").status, 200);
  EXPECT_EQ(c.get("/state", {{"Host", "127.evil.example:" + std::to_string(server.port())}}).status, 403);
}

// 7, 8. The token: 128 bits from the kernel, moved into an HttpOnly SameSite=Strict cookie.
TEST(LiveHostileToken, TokenMovesIntoACookie) {
  LiveFrameSlot frames;
  LiveInbox inbox;
  LiveStateBoard state;
  LiveServerOptions o;
  o.port = 0;
  o.token = random_token();
  LiveServer server(o, frames, inbox, state);
  const std::string& token = o.token;
  LiveHttpClient c("127.0.0.1", server.port());
  const LiveHttpAnswer first = c.get("/?token=" + token + "&view=1");
  EXPECT_EQ(first.status, 303);
  EXPECT_EQ(first.header("Location"), "/?view=1");
  EXPECT_EQ(first.header("Set-Cookie"), "formflight_token=" + token + "; HttpOnly; SameSite=Strict; Path=/");
  const LiveHttpClient::Headers cookie{{"Cookie", "other=1; formflight_token=" + token}};
  EXPECT_EQ(c.get("/?view=1", cookie).status, 200);
  EXPECT_EQ(c.get("/state", cookie).status, 200);
  EXPECT_EQ(c.get("/state", {{"Cookie", "formflight_token=" + std::string(32, '0')}}).status, 403);
  EXPECT_EQ(c.get("/state").status, 403);
  // Before any token check, the framing limits hold too.
  RawClient flood(server.port());
  flood.send("GET /state HTTP/1.1\r\n");
  flood.send_repeated("X-a: b\r\n", 200000 * 8);
  EXPECT_EQ(status_of_answer(flood.read_all(3s)), 431);
}

}  // namespace
}  // namespace ff
