// `formflight bench live [--size WxH] [--fps F] [--frames N] [--trials K]`: how fast the live
// mode is on loopback. Runs a live session of assets/scenarios/tandem.toml with its HTTP server
// on a free loopback port and, on a client thread (LiveHttpClient, one request in flight, as the page's script):
//   - frame rate: pulls N frames as JPEG (GET /frame?after=last) and counts them per wall second;
//   - input-to-photon latency: K times, POSTs a pointer move and times until the first frame whose
//     X-Input-Seq shows that the move had reached the overlay when the frame was drawn.
// Prints both; docs/PERFORMANCE.md ("Live mode") records them.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/bench/bench_commands.hpp"
#include "app/io/exit_codes.hpp"
#include "app/live/live_http_client.hpp"
#include "app/live/live_server.hpp"
#include "app/live/live_session.hpp"
#include "app/scenario/scenario_setup.hpp"

namespace ff {

namespace {

struct LiveBenchOptions {
  std::string size = "1280x720", gl = "automatic";
  int fps = 30;
  long long frames = 300;
  int trials = 30;
};

struct ClientResult {
  long long frames = 0;
  double frames_s = 0.0;
  std::size_t jpeg_bytes = 0;
  std::vector<double> latency_ms;
  std::string error;
};

double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

void run_client(int port, const LiveBenchOptions& o, ClientResult& r) {
  LiveHttpClient client("127.0.0.1", port, std::chrono::seconds(5));
  long long last = -1;
  auto pull = [&](std::uint64_t& seq) {
    const LiveHttpAnswer res = client.get("/frame?after=" + std::to_string(last));
    if (res.status != 200) throw std::runtime_error("GET /frame failed");
    last = std::stoll(res.header("X-Frame"));
    seq = std::stoull(res.header("X-Input-Seq"));
    r.jpeg_bytes = res.body.size();
  };
  std::uint64_t seq = 0;
  for (int i = 0; i < 30; ++i) pull(seq);  // warm-up: the renderer's first frames, the caches
  const double start = now_s();
  for (long long i = 0; i < o.frames; ++i) pull(seq);
  r.frames_s = now_s() - start;
  r.frames = o.frames;
  for (int k = 0; k < o.trials; ++k) {
    // A move in the empty part of the 3D view (no widget there, nothing changes the simulation).
    const std::string body = "mouse move " + std::to_string(300 + 10 * (k % 2)) + " 300\n";
    const double t0 = now_s();
    const LiveHttpAnswer res =
        client.post("/input", body, {{"Content-Type", "text/plain"}, {"Origin", client.origin()}});
    if (res.status != 200) throw std::runtime_error("POST /input failed");
    const std::uint64_t want = std::stoull(res.body.substr(res.body.find(':') + 1));
    do pull(seq);
    while (seq < want);
    r.latency_ms.push_back(1e3 * (now_s() - t0));
  }
}

int bench_live(const LiveBenchOptions& o) {
  try {
    LiveSessionOptions so;
    so.scenario_path = (asset_directory() / "scenarios" / "tandem.toml").string();
    so.size = o.size;
    so.gl = o.gl;
    so.fps = o.fps;
    LiveSession session(so);
    LiveServerOptions server_options;
    server_options.port = 0;
    LiveServer server(server_options, session.frames(), session.inbox(), session.state());
    std::atomic<bool> stop{false};
    ClientResult client;
    std::thread thread([&] {
      try {
        run_client(server.port(), o, client);
      } catch (const std::exception& e) {
        client.error = e.what();
      }
      stop.store(true);
    });
    const LiveSessionResult r = session.run(stop);
    thread.join();
    if (!client.error.empty()) throw std::runtime_error(client.error);
    std::vector<double> l = client.latency_ms;
    std::sort(l.begin(), l.end());
    auto at = [&](double p) {
      return l[std::min(l.size() - 1, static_cast<std::size_t>(p * static_cast<double>(l.size())))];
    };
    std::printf(
        "bench live %s, session fps %d: client received %.1f frames/s (%lld frames, JPEG %.0f kB); "
        "session drew %.1f frames/s (%lld rebases)\n",
        o.size.c_str(), o.fps, static_cast<double>(client.frames) / client.frames_s, client.frames,
        static_cast<double>(client.jpeg_bytes) / 1e3, static_cast<double>(r.frames) / r.wall_s, r.pacer_rebases);
    std::printf("input-to-photon latency over %zu moves: median %.1f ms, p90 %.1f ms, max %.1f ms\n", l.size(), at(0.5),
                at(0.9), l.back());
    return kExitOk;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formflight bench live: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace

void add_live_bench_command(CLI::App& bench, int& exit_code) {
  auto o = std::make_shared<LiveBenchOptions>();
  CLI::App* live =
      bench.add_subcommand("live", "frame rate and input-to-photon latency of `formflight live` on loopback");
  live->add_option("--size", o->size, "WIDTHxHEIGHT")->capture_default_str();
  live->add_option("--fps", o->fps, "the session's frame rate (its wall-clock pacing), a whole number 1..120")
      ->capture_default_str()
      ->check(CLI::Range(1, 120));
  live->add_option("--frames", o->frames, "frames to pull for the frame rate")
      ->capture_default_str()
      ->check(CLI::Range(1LL, 100000LL));
  live->add_option("--trials", o->trials, "pointer moves for the latency")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  live->add_option("--gl", o->gl, "osmesa | egl | automatic")
      ->capture_default_str()
      ->check(CLI::IsMember({"osmesa", "egl", "automatic"}));
  live->callback([o, &exit_code] { exit_code = bench_live(*o); });
}

}  // namespace ff
