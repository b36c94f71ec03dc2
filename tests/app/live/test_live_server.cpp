// The live HTTP server (app/live/live_server.hpp) on a free loopback port, without GL: frames are
// published into the slot by hand. Checks the safety rules (Host check, token, malformed input
// without effect, body limit, bounded waiting clients) and the frame and state endpoints.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "app/live/live_access.hpp"
#include "app/live/live_http_client.hpp"
#include "app/live/live_input.hpp"
#include "app/live/live_server.hpp"

namespace ff {
namespace {

struct Fixture {
  LiveFrameSlot frames;
  LiveInbox inbox;
  LiveStateBoard state;
  std::unique_ptr<LiveServer> server;

  explicit Fixture(std::string token = {}, LiveHttpLimits limits = {}) {
    LiveServerOptions o;
    o.port = 0;
    o.token = std::move(token);
    o.page_html = "<html>page</html>";
    o.limits = limits;
    server = std::make_unique<LiveServer>(o, frames, inbox, state);
  }
  LiveHttpClient client() const { return LiveHttpClient("127.0.0.1", server->port()); }
  void publish(long long q, std::uint64_t seq) {
    auto f = frames.buffer();
    f->frame = q;
    f->input_seq = seq;
    f->width_px = 16;
    f->height_px = 8;
    f->rgba.assign(16 * 8 * 4, static_cast<std::uint8_t>(40 * q));
    frames.publish(f);
  }
};

int status_of(const LiveHttpAnswer& r) { return r.status; }

// The page's own POST: text/plain with its origin.
LiveHttpClient::Headers own_input(const LiveHttpClient& c) {
  return {{"Content-Type", "text/plain"}, {"Origin", c.origin()}};
}

TEST(LiveServer, ServesThePageStateAndFrames) {
  Fixture f;
  f.state.set("{\"frame\":3}");
  f.publish(3, 7);
  auto c = f.client();
  auto page = c.get("/");
  ASSERT_EQ(status_of(page), 200);
  EXPECT_EQ(page.body, "<html>page</html>");
  auto state = c.get("/state");
  ASSERT_EQ(status_of(state), 200);
  EXPECT_EQ(state.body, "{\"frame\":3}");
  auto frame = c.get("/frame?after=-1");
  ASSERT_EQ(status_of(frame), 200);
  EXPECT_EQ(frame.header("Content-Type"), "image/jpeg");
  EXPECT_EQ(frame.header("X-Frame"), "3");
  EXPECT_EQ(frame.header("X-Input-Seq"), "7");
  ASSERT_GE(frame.body.size(), 4u);
  EXPECT_EQ(static_cast<unsigned char>(frame.body[0]), 0xff);  // JPEG SOI marker
  EXPECT_EQ(static_cast<unsigned char>(frame.body[1]), 0xd8);
  EXPECT_EQ(status_of(c.get("/frame?after=x")), 400);
  EXPECT_EQ(status_of(c.get("/frame?after=-2")), 400);
}

TEST(LiveServer, LongPollWaitsForANewerFrame) {
  Fixture f;
  f.publish(0, 0);
  std::thread later([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    f.publish(1, 0);
  });
  auto c = f.client();
  auto frame = c.get("/frame?after=0");
  later.join();
  ASSERT_EQ(status_of(frame), 200);
  EXPECT_EQ(frame.header("X-Frame"), "1");
}

TEST(LiveServer, InputIsDecodedStrictlyAndNumbered) {
  Fixture f;
  auto c = f.client();
  auto ok = c.post("/input", "mouse move 1 2\nmouse press left\n", own_input(c));
  ASSERT_EQ(status_of(ok), 200);
  EXPECT_EQ(ok.body, "{\"seq\":1}");
  auto bad = c.post("/input", "mouse move 1 2\nmouse press thumb\n", own_input(c));
  EXPECT_EQ(status_of(bad), 400);
  EXPECT_NE(bad.body.find("line 2"), std::string::npos);
  EXPECT_EQ(status_of(c.post("/input", std::string(kMaxInputBodyBytes + 1, '\n'), own_input(c))), 413);
  const auto events = f.inbox.take_all();  // the bad and oversized bodies left nothing
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].seq, 1u);
  EXPECT_EQ(events[1].seq, 1u);
  EXPECT_EQ(c.post("/input", "wheel 1\n", own_input(c)).body, "{\"seq\":2}");
}

TEST(LiveServer, FullInboxRefusesWithoutQueueing) {
  Fixture f;
  auto c = f.client();
  std::string body;
  for (std::size_t i = 0; i < kMaxInputEvents; ++i) body += "wheel 1\n";
  int refused = 0;
  for (std::size_t i = 0; i < LiveInbox::kInboxEvents / kMaxInputEvents + 2; ++i)
    if (status_of(c.post("/input", body, own_input(c))) == 503) ++refused;
  EXPECT_EQ(refused, 2);
  EXPECT_EQ(f.inbox.take_all().size(), LiveInbox::kInboxEvents);
}

TEST(LiveServer, LoopbackRefusesForeignHostHeaders) {
  Fixture f;
  auto c = f.client();
  EXPECT_EQ(status_of(c.get("/state")), 200);
  EXPECT_EQ(status_of(c.get("/state", {{"Host", "evil.example:" + std::to_string(f.server->port())}})), 403);
  EXPECT_EQ(status_of(c.get("/state", {{"Host", "127.0.0.1:1"}})), 403);
  EXPECT_EQ(status_of(c.post("/input", "wheel 1\n", {{"Host", "evil.example"}, {"Origin", "http://evil.example"}})),
            403);
  EXPECT_TRUE(f.inbox.take_all().empty());
}

TEST(LiveServer, TokenIsRequiredWhenSet) {
  const std::string token = random_token();
  ASSERT_EQ(token.size(), 32u);
  EXPECT_NE(token, random_token());
  Fixture f(token);
  auto c = f.client();
  EXPECT_EQ(status_of(c.get("/state")), 403);
  EXPECT_EQ(status_of(c.get("/state?token=" + std::string(32, '0'))), 403);
  EXPECT_EQ(status_of(c.get("/state?token=" + token.substr(1))), 403);
  EXPECT_EQ(status_of(c.get("/state?token=" + token)), 200);
  EXPECT_NE(f.server->url().find("?token=" + token), std::string::npos);
}

TEST(LiveServer, WaitingClientsAreBounded) {
  LiveHttpLimits limits;
  limits.waiting_frames_per_address = 4;
  Fixture f({}, limits);
  f.publish(0, 0);
  // Four clients of one address wait for frame 1 (held up to 2 s); a fifth is refused at once.
  std::atomic<int> served{0};
  std::vector<std::thread> waiting;
  for (int i = 0; i < 4; ++i)
    waiting.emplace_back([&] {
      auto c = f.client();
      if (status_of(c.get("/frame?after=0")) == 200) ++served;
    });
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  auto c = f.client();
  EXPECT_EQ(status_of(c.get("/frame?after=0")), 503);
  f.publish(1, 0);
  for (auto& t : waiting) t.join();
  EXPECT_EQ(served.load(), 4);
}

// A client that asks for a frame and vanishes costs its worker only until the answer fails; the
// server goes on serving (and the process survives the write to the closed socket).
TEST(LiveServer, VanishedClientCostsNothing) {
  Fixture f;
  f.publish(0, 0);
  for (int i = 0; i < 4; ++i) {
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_GE(s, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(f.server->port()));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    const std::string request =
        "GET /frame?after=0 HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(f.server->port()) + "\r\n\r\n";
    ASSERT_EQ(::send(s, request.data(), request.size(), 0), static_cast<ssize_t>(request.size()));
    ::close(s);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  f.publish(1, 0);  // the vanished clients' answers go nowhere
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  f.publish(2, 0);
  auto c = f.client();
  auto frame = c.get("/frame?after=1");
  ASSERT_EQ(status_of(frame), 200);
  EXPECT_EQ(frame.header("X-Frame"), "2");
}

// Loopback by the bound address: a name that resolves to loopback gets no token (the e2e test
// binds 0.0.0.0, which gets one).
TEST(LiveServer, LoopbackIsTheBoundAddress) {
  LiveFrameSlot frames;
  LiveInbox inbox;
  LiveStateBoard state;
  LiveServerOptions o;
  o.port = 0;
  o.bind = "localhost";
  LiveServer server(o, frames, inbox, state);
  EXPECT_FALSE(server.has_token());
  EXPECT_EQ(server.url(), "http://localhost:" + std::to_string(server.port()) + "/");
}

}  // namespace
}  // namespace ff
