// `formflight live` stops on SIGTERM (and SIGINT) within a second whatever its clients do: with slow clients
// in the middle of a request, long polls waiting and a client that never reads, the process
// exits 0 within 1 s of the signal, every connection is closed, and the recording and the hash
// log are written whole (docs/LIVE.md, "Shutdown").
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "support/process_runner.hpp"
#include "support/raw_http_client.hpp"

extern char** environ;

namespace ff {
namespace {

using namespace std::chrono_literals;

double now_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Waits up to `timeout` for the child to exit; its exit code, or -1 (still running: killed).
int wait_exit(pid_t pid, std::chrono::milliseconds timeout) {
  const double end = now_ms() + static_cast<double>(timeout.count());
  while (now_ms() < end) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::this_thread::sleep_for(5ms);
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  return -1;
}

class LiveShutdown : public ::testing::TestWithParam<int> {};

TEST_P(LiveShutdown, StopsWithinASecondWhateverTheClientsDo) {
  const int signal_number = GetParam();
  test::TempDir dir;
  const std::string err = (dir / "stderr").string(), record = (dir / "session.replay").string(),
                    hashes = (dir / "session.hashes").string();
  const std::string scenario = std::string(FORMFLIGHT_ASSET_DIR) + "/scenarios/tandem.toml";
  std::vector<std::string> args{FORMFLIGHT_BINARY, "live", scenario,   "--port", "0",          "--size", "320x180",
                                "--fps",           "10",   "--record", record,   "--hash-log", hashes};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);

  // The printed URL names the port.
  int port = 0;
  for (double end = now_ms() + 60000; port == 0 && now_ms() < end; std::this_thread::sleep_for(50ms)) {
    std::smatch m;
    const std::string text = test::read_text(err);
    if (std::regex_search(text, m, std::regex("http://127\\.0\\.0\\.1:([0-9]+)/"))) port = std::stoi(m[1]);
  }
  ASSERT_NE(port, 0) << test::read_text(err);
  const std::string host = "Host: 127.0.0.1:" + std::to_string(port) + "\r\n";

  std::vector<std::unique_ptr<test::RawClient>> clients;
  for (int i = 0; i < 10; ++i) {  // in the middle of a request line
    clients.push_back(std::make_unique<test::RawClient>(port));
    clients.back()->send("GET /sta");
  }
  for (int i = 0; i < 4; ++i) {  // long polls one frame ahead
    clients.push_back(std::make_unique<test::RawClient>(port));
    clients.back()->send("GET /frame?after=1000000 HTTP/1.1\r\n" + host + "\r\n");
  }
  for (int i = 0; i < 4; ++i) {  // frames asked for again and again, never read
    clients.push_back(std::make_unique<test::RawClient>(port));
    for (int k = 0; k < 50; ++k) clients.back()->send("GET /frame?after=-1 HTTP/1.1\r\n" + host + "\r\n");
  }
  for (auto& c : clients) ASSERT_TRUE(c->connected());
  std::this_thread::sleep_for(1000ms);  // a few frames with them connected

  const double t0 = now_ms();
  ASSERT_EQ(::kill(pid, signal_number), 0);
  const int code = wait_exit(pid, 5s);
  const double took_ms = now_ms() - t0;
  std::printf("live: exit %d %.0f ms after %s with %zu clients connected\n", code, took_ms,
              signal_number == SIGTERM ? "SIGTERM" : "SIGINT", clients.size());
  EXPECT_EQ(code, 0) << test::read_text(err);
  EXPECT_LT(took_ms, 1000.0);
  int closed = 0;
  for (auto& c : clients) {
    c->read_all(1000ms);
    closed += c->closed_by_server();
  }
  EXPECT_EQ(closed, static_cast<int>(clients.size()));
  const std::string recording = test::read_text(record), log = test::read_text(hashes);
  EXPECT_NE(recording.find("\nframes "), std::string::npos) << recording;
  EXPECT_NE(log.find("\nfinal sim "), std::string::npos) << log;
}

INSTANTIATE_TEST_SUITE_P(Signals, LiveShutdown, ::testing::Values(SIGTERM, SIGINT));

}  // namespace
}  // namespace ff
