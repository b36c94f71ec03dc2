// `formflight live SCENARIO.toml`: the real-time interactive session, drawn off screen and driven
// from a browser (docs/LIVE.md), or from a desktop window with --window.
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "app/cli/commands.hpp"
#include "app/cli/view_layer_options.hpp"
#include "app/io/atomic_file.hpp"
#include "app/live/live_server.hpp"
#include "app/live/live_session.hpp"
#include "app/live/live_window.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_setup.hpp"

namespace ff {

namespace {

struct LiveOptions {
  LiveSessionOptions session;
  std::string bind = "127.0.0.1";
  int port = 8080;
  bool window = false;
};

std::atomic<bool> g_stop{false};
extern "C" void request_stop(int) { g_stop.store(true); }

std::string read_page() {
  const auto path = asset_directory() / "live" / "index.html";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read the page " + path.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int run_live(const LiveOptions& o) {
  std::unique_ptr<LiveSession> session;
  try {
    session = std::make_unique<LiveSession>(o.session);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "formflight live: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formflight live: %s\n", e.what());
    return kExitFailure;
  }
  try {
    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);
    std::signal(SIGPIPE, SIG_IGN);
    std::unique_ptr<LiveServer> server;
    std::unique_ptr<LiveWindow> window;
    if (o.window) {
      window = std::make_unique<LiveWindow>(session->width_px(), session->height_px(), session->inbox());
      session->set_frame_hook([&](const LiveFrame& frame) {
        if (!window->show(frame)) g_stop.store(true);
      });
      std::fprintf(stderr, "formflight live: window %dx%d (close it or press Ctrl+C to stop)\n", session->width_px(),
                   session->height_px());
    } else {
      LiveServerOptions so;
      so.bind = o.bind;
      so.port = o.port;
      so.page_html = read_page();
      server = std::make_unique<LiveServer>(so, session->frames(), session->inbox(), session->state());
      std::fprintf(stderr, "formflight live: %s\n", server->url().c_str());
    }
    const LiveSessionResult r = session->run(g_stop);
    server.reset();
    std::fprintf(stderr, "formflight live: %lld frames in %.1f s (%.1f fps)%s%s\n", r.frames, r.wall_s,
                 r.wall_s > 0 ? static_cast<double>(r.frames) / r.wall_s : 0.0,
                 o.session.record.empty() ? "" : ", recorded to ", o.session.record.c_str());
    if (r.simulation_stopped) {
      std::fprintf(stderr, "the simulation stopped: %s\n", r.stop_reason.c_str());
      return kExitPhysicalEvent;
    }
    return kExitOk;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formflight live: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace

void add_live_command(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<LiveOptions>();
  CLI::App* cmd =
      root.add_subcommand("live", "the interactive session: serve frames and take input over HTTP (docs/LIVE.md)");
  cmd->add_option("scenario", o->session.scenario_path, "scenario file (TOML)")->required();
  cmd->add_option("--bind", o->bind, "address to listen on; any but loopback needs the printed token")
      ->capture_default_str();
  cmd->add_option("--port", o->port, "TCP port (0: any free one)")->capture_default_str()->check(CLI::Range(0, 65535));
  cmd->add_option("--size", o->session.size, "WIDTHxHEIGHT (even sides)")->capture_default_str();
  cmd->add_option("--fps", o->session.fps, "frames per second, a whole number 1..120")->capture_default_str();
  cmd->add_option("--time-scale", o->session.time_scale,
                  "simulated seconds per second (default: the scenario's duration in 60 s)");
  cmd->add_option("--frames", o->session.max_frames, "stop after this many frames (default: at Ctrl+C)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--record", o->session.record, "write what the person did as a replay file");
  cmd->add_option("--hash-log", o->session.hash_log, "write 'frame N sim H image H' per frame");
  cmd->add_option("--jpeg-quality", o->session.jpeg_quality, "JPEG quality of the stream, 1..100")
      ->capture_default_str();
  cmd->add_option("--gl", o->session.gl, "osmesa | egl | automatic")
      ->capture_default_str()
      ->check(CLI::IsMember({"osmesa", "egl", "automatic"}));
  add_view_layer_options(*cmd, o->session.layers);
  cmd->add_flag("--window", o->window, "show a desktop window (GLFW; needs a display) instead of serving a page");
  cmd->callback([o, &exit_code] { exit_code = run_live(*o); });
}

}  // namespace ff
