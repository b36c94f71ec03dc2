#include "app/live/live_server.hpp"

#include <atomic>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "app/live/live_access.hpp"
#include "app/live/live_connection.hpp"

namespace ff {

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

LiveServer::Impl::Impl(LiveServerOptions o, LiveFrameSlot& f, LiveInbox& i, const LiveStateBoard& s)
    : options(std::move(o)), frames(f), inbox(i), state(s) {}

void LiveServer::Impl::accept() {
  acceptor.async_accept([this](boost::system::error_code ec, tcp::socket socket) {
    if (ec || stopping) return;  // the acceptor was closed (shutdown)
    boost::system::error_code address_ec;
    const auto remote = socket.remote_endpoint(address_ec);
    const std::string address = address_ec ? std::string() : remote.address().to_string();
    // Over a cap the connection is closed at once: it costs a file descriptor for a moment only.
    if (!address_ec && connections.size() < options.limits.connections &&
        connections_of[address] < options.limits.connections_per_address)
      std::make_shared<LiveConnection>(*this, std::move(socket), address)->start();
    accept();
  });
}

// The frames' watcher: when a new frame is published while long polls wait, it encodes the frame
// here (off the I/O thread) and hands it to the I/O thread, which answers every poll it satisfies.
void LiveServer::Impl::watch_frames() {
  long long seen = frames.latest_frame();
  while (!stopping && !frames.closed()) {
    const long long latest = frames.wait_published(seen, std::chrono::milliseconds(100));
    if (latest <= seen) continue;
    seen = latest;
    if (waiting_count.load() == 0) continue;
    LiveFrameSlot::Encoded encoded = frames.wait_newer(latest - 1, std::chrono::milliseconds(0));
    if (!encoded.jpeg) continue;
    boost::asio::post(io, [this, encoded = std::move(encoded)] {
      // Copied first: answering a poll takes it out of `waiting`.
      const std::vector<LiveConnection*> ready(waiting.begin(), waiting.end());
      for (LiveConnection* c : ready)
        if (c->waiting_after() < encoded.frame) c->answer_wait(encoded);
    });
  }
}

LiveServer::LiveServer(LiveServerOptions options, LiveFrameSlot& frames, LiveInbox& inbox, const LiveStateBoard& state)
    : impl_(std::make_unique<Impl>(std::move(options), frames, inbox, state)) {
  Impl& m = *impl_;
  const std::string where = m.options.bind + ":" + std::to_string(m.options.port);
  try {
    tcp::resolver resolver(m.io);
    const auto found = resolver.resolve(m.options.bind, std::to_string(m.options.port),
                                        tcp::resolver::numeric_service | tcp::resolver::passive);
    // The first resolved address that can be bound (`localhost` may name ::1 on a host without IPv6).
    tcp::endpoint endpoint;
    boost::system::error_code failure = boost::asio::error::host_not_found;
    for (const auto& entry : found) {
      boost::system::error_code ec;
      m.acceptor.close(ec);
      endpoint = entry.endpoint();
      m.acceptor.open(endpoint.protocol(), ec);
      if (!ec) m.acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
      if (!ec) m.acceptor.bind(endpoint, ec);
      if (!ec) m.acceptor.listen(64, ec);
      failure = ec;
      if (!ec) break;
    }
    if (failure) throw boost::system::system_error(failure);
    m.port = m.acceptor.local_endpoint().port();
    // Loopback by the bound address, not by the text of --bind.
    const bool loopback = numeric_address_is_loopback(endpoint.address().to_string()).value_or(false);
    if (m.options.token.empty() && !loopback) m.options.token = random_token();
  } catch (const boost::system::system_error& e) {
    throw std::runtime_error("cannot listen on " + where + ": " + e.code().message());
  }
  m.accept();
  // A handler that throws (a JPEG encoder failure) loses its own connection, not the server.
  m.io_thread = std::thread([&m] {
    for (;;) try {
        m.io.run();
        return;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "formflight live: %s\n", e.what());
      }
  });
  m.watcher = std::thread([&m] {
    try {
      m.watch_frames();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "formflight live: %s (long polls now wait their full time)\n", e.what());
    }
  });
}

LiveServer::~LiveServer() {
  Impl& m = *impl_;
  m.stopping = true;
  m.frames.close();  // ends the watcher's wait
  m.watcher.join();
  boost::asio::post(m.io, [&m] {
    boost::system::error_code ignored;
    m.acceptor.close(ignored);
    const std::vector<LiveConnection*> open(m.connections.begin(), m.connections.end());
    for (LiveConnection* c : open) c->close();
    // Pending completions are dropped with the io_context: nothing is left to wait for.
    m.io.stop();
  });
  m.io_thread.join();
}

int LiveServer::port() const { return impl_->port; }
bool LiveServer::has_token() const { return !impl_->options.token.empty(); }

std::string LiveServer::url() const {
  const std::string& bind = impl_->options.bind;
  const std::string host = bind.find(':') != std::string::npos ? "[" + bind + "]" : bind;
  std::string url = "http://" + host + ":" + std::to_string(impl_->port) + "/";
  if (has_token()) url += "?token=" + impl_->options.token;
  return url;
}

}  // namespace ff
