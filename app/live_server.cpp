#include "app/live_server.hpp"

#include <httplib.h>

#include <atomic>
#include <charconv>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <random>
#include <stdexcept>

#include "app/live_input.hpp"

namespace ff {

namespace {

// httplib's ThreadPool queues without bound; this one holds at most `backlog` accepted connections
// and makes the accept loop wait beyond that (the kernel's listen backlog then refuses the rest).
class BoundedTaskQueue : public httplib::TaskQueue {
 public:
  BoundedTaskQueue(std::size_t workers, std::size_t backlog) : backlog_(backlog) {
    for (std::size_t i = 0; i < workers; ++i) threads_.emplace_back([this] { work(); });
  }
  void enqueue(std::function<void()> fn) override {
    std::unique_lock lock(mutex_);
    room_.wait(lock, [this] { return shutdown_ || jobs_.size() < backlog_; });
    if (shutdown_) return;  // the server is stopping; httplib closes the socket on its side
    jobs_.push_back(std::move(fn));
    lock.unlock();
    work_.notify_one();
  }
  void shutdown() override {
    {
      std::lock_guard lock(mutex_);
      shutdown_ = true;
    }
    work_.notify_all();
    room_.notify_all();
    for (auto& t : threads_) t.join();
  }

 private:
  void work() {
    for (;;) {
      std::function<void()> fn;
      {
        std::unique_lock lock(mutex_);
        work_.wait(lock, [this] { return shutdown_ || !jobs_.empty(); });
        if (jobs_.empty()) return;
        fn = std::move(jobs_.front());
        jobs_.pop_front();
      }
      room_.notify_one();
      fn();
    }
  }
  std::size_t backlog_;
  std::mutex mutex_;
  std::condition_variable work_, room_;
  std::deque<std::function<void()>> jobs_;
  std::vector<std::thread> threads_;
  bool shutdown_ = false;
};

bool same_secret(const std::string& a, const std::string& b) {
  // Compares every byte whatever the first difference, so the time taken tells nothing.
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

bool parse_frame_number(const std::string& text, long long& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && value >= -1;
}

}  // namespace

std::uint64_t LiveInbox::push(std::vector<render::InputEvent> events) {
  std::lock_guard lock(mutex_);
  if (events_.size() + events.size() > kInboxEvents) return 0;
  const std::uint64_t seq = ++last_seq_;
  for (auto& e : events) events_.push_back({seq, std::move(e)});
  return seq;
}

std::vector<LiveInbox::Entry> LiveInbox::take_all() {
  std::lock_guard lock(mutex_);
  std::vector<Entry> out(std::make_move_iterator(events_.begin()), std::make_move_iterator(events_.end()));
  events_.clear();
  return out;
}

bool is_loopback_address(const std::string& address) {
  return address == "127.0.0.1" || address == "localhost" || address == "::1" || address.rfind("127.", 0) == 0;
}

std::string random_token() {
  std::random_device device;  // /dev/urandom (getrandom) with libstdc++ on Linux
  std::string token;
  for (int i = 0; i < 4; ++i) {
    char part[9];
    std::snprintf(part, sizeof part, "%08x", static_cast<unsigned>(device()));
    token += part;
  }
  return token;
}

struct LiveServer::Impl {
  LiveServerOptions options;
  LiveFrameSlot& frames;
  LiveInbox& inbox;
  const LiveStateBoard& state;
  httplib::Server server;
  std::atomic<std::size_t> waiting{0};

  Impl(LiveServerOptions o, LiveFrameSlot& f, LiveInbox& i, const LiveStateBoard& s)
      : options(std::move(o)), frames(f), inbox(i), state(s) {}

  bool allowed(const httplib::Request& req, int port) const {
    if (!options.token.empty())
      return req.has_param("token") && same_secret(req.get_param_value("token"), options.token);
    const std::string host = req.get_header_value("Host");
    const std::size_t colon = host.rfind(':');
    if (colon == std::string::npos || host.substr(colon + 1) != std::to_string(port)) return false;
    const std::string name = host.substr(0, colon);
    return name == "127.0.0.1" || name == "localhost" || name == "[::1]";
  }

  void routes(int& port) {
    // A kept-alive connection holds its worker while idle (up to the keep-alive time-out), so there
    // are workers for a few connections per client besides the waiting frame requests.
    server.new_task_queue = [this] { return new BoundedTaskQueue(4 * options.max_clients, 16); };
    server.set_payload_max_length(kMaxInputBodyBytes);
    server.set_read_timeout(5, 0);
    server.set_write_timeout(5, 0);
    server.set_keep_alive_timeout(2);
    server.set_keep_alive_max_count(1000);
    server.set_pre_routing_handler([this, &port](const httplib::Request& req, httplib::Response& res) {
      if (allowed(req, port)) return httplib::Server::HandlerResponse::Unhandled;
      res.status = 403;
      res.set_content("forbidden: this server wants its access token (?token=...)\n", "text/plain");
      return httplib::Server::HandlerResponse::Handled;
    });
    server.Get("/", [this](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-store");
      res.set_content(options.page_html, "text/html; charset=utf-8");
    });
    server.Get("/state", [this](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-store");
      res.set_content(state.get(), "application/json");
    });
    server.Get("/frame", [this](const httplib::Request& req, httplib::Response& res) {
      long long after = -1;
      if (req.has_param("after") && !parse_frame_number(req.get_param_value("after"), after)) {
        res.status = 400;
        res.set_content("bad 'after' (a frame number >= -1)\n", "text/plain");
        return;
      }
      if (waiting.fetch_add(1) >= options.max_clients) {
        waiting.fetch_sub(1);
        res.status = 503;
        res.set_content("too many clients\n", "text/plain");
        return;
      }
      const LiveFrameSlot::Encoded f = frames.wait_newer(after, std::chrono::milliseconds(2000));
      waiting.fetch_sub(1);
      res.set_header("Cache-Control", "no-store");
      if (!f.jpeg) {
        res.status = 204;
        return;
      }
      res.set_header("X-Frame", std::to_string(f.frame));
      res.set_header("X-Input-Seq", std::to_string(f.input_seq));
      res.set_content(*f.jpeg, "image/jpeg");
    });
    server.Post("/input", [this](const httplib::Request& req, httplib::Response& res) {
      try {
        std::vector<render::InputEvent> events = decode_input_body(req.body);
        const std::uint64_t seq = inbox.push(std::move(events));
        if (seq == 0) {
          res.status = 503;
          res.set_content("input inbox full\n", "text/plain");
          return;
        }
        res.set_content("{\"seq\":" + std::to_string(seq) + "}", "application/json");
      } catch (const InputDecodeError& e) {
        res.status = 400;
        res.set_content(std::string(e.what()) + "\n", "text/plain");
      }
    });
  }
};

LiveServer::LiveServer(LiveServerOptions options, LiveFrameSlot& frames, LiveInbox& inbox, const LiveStateBoard& state)
    : impl_(std::make_unique<Impl>(std::move(options), frames, inbox, state)) {
  impl_->routes(port_);
  const LiveServerOptions& o = impl_->options;
  if (o.port == 0) {
    port_ = impl_->server.bind_to_any_port(o.bind);
    if (port_ < 0) throw std::runtime_error("cannot listen on " + o.bind);
  } else {
    if (!impl_->server.bind_to_port(o.bind, o.port))
      throw std::runtime_error("cannot listen on " + o.bind + ":" + std::to_string(o.port));
    port_ = o.port;
  }
  thread_ = std::thread([this] { impl_->server.listen_after_bind(); });
}

LiveServer::~LiveServer() {
  impl_->frames.close();  // wakes waiting frame requests so the workers can finish
  impl_->server.stop();
  thread_.join();
}

std::string LiveServer::url() const {
  const std::string& bind = impl_->options.bind;
  const std::string host = bind.find(':') != std::string::npos ? "[" + bind + "]" : bind;
  std::string url = "http://" + host + ":" + std::to_string(port_) + "/";
  if (!impl_->options.token.empty()) url += "?token=" + impl_->options.token;
  return url;
}

}  // namespace ff
