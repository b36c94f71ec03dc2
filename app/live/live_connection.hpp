#pragma once
// Inside the live server (app/live/live_server.hpp): its shared state and one client connection, read
// and answered with Boost.Beast on the server's single I/O thread. Everything here but the atomics
// is touched on that thread only; the frames' watcher thread reaches it through io.post().
// First: Boost 1.74's asio/awaitable.hpp uses std::exchange without including <utility>.
#include <utility>

#include <array>
#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <unordered_map>
#include <unordered_set>

#include "app/live/live_server.hpp"

namespace ff {

using tcp = boost::asio::ip::tcp;
class LiveConnection;

struct LiveServer::Impl {
  LiveServerOptions options;
  LiveFrameSlot& frames;
  LiveInbox& inbox;
  const LiveStateBoard& state;
  int port = 0;
  std::atomic<bool> stopping{false};
  std::atomic<std::size_t> waiting_count{0};  // == waiting.size(), for the watcher thread
  // Open connections and waiting long polls, each also counted per client address.
  std::unordered_set<LiveConnection*> connections, waiting;
  std::unordered_map<std::string, std::size_t> connections_of, waiting_of;
  // Declared after the sets: destroying the io_context destroys the connections its pending
  // handlers hold, and they take themselves out of the sets.
  boost::asio::io_context io{1};
  tcp::acceptor acceptor{io};
  std::thread io_thread, watcher;

  Impl(LiveServerOptions options, LiveFrameSlot& frames, LiveInbox& inbox, const LiveStateBoard& state);
  void accept();
  void watch_frames();
};

class LiveConnection : public std::enable_shared_from_this<LiveConnection> {
 public:
  LiveConnection(LiveServer::Impl& server, tcp::socket socket, std::string address);
  ~LiveConnection();
  void start();
  void close();  // at once, whatever is in flight
  // The frame number a waiting long poll asked to be newer than.
  long long waiting_after() const { return wait_after_; }
  void answer_wait(const LiveFrameSlot::Encoded& frame);

 private:
  using Header = boost::beast::http::request_header<>;
  void read_request();
  void on_header(boost::system::error_code ec);
  void on_body(boost::system::error_code ec);
  bool authorized(const Header& request) const;
  void route_get(std::string_view path, std::string_view query);
  void answer_input(const std::string& body);
  void get_frame(long long after);
  void stop_waiting();
  void send_frame(const LiveFrameSlot::Encoded& frame);
  void send_text(boost::beast::http::status status, std::string_view content_type, std::string body);
  // An answer after which the connection closes; the rest of the request is drained, unread.
  void refuse(boost::beast::http::status status, const std::string& message);
  template <class Message>
  void write(Message& message);
  void on_written(boost::system::error_code ec);
  void drain();

  LiveServer::Impl& server_;
  const LiveHttpLimits& limits_;
  boost::beast::tcp_stream stream_;
  std::string address_;
  boost::beast::flat_buffer buffer_;
  std::optional<boost::beast::http::request_parser<boost::beast::http::empty_body>> header_;
  std::optional<boost::beast::http::request_parser<boost::beast::http::string_body>> body_;
  boost::beast::http::response<boost::beast::http::string_body> text_;
  boost::beast::http::response<boost::beast::http::span_body<const char>> frame_;
  std::shared_ptr<const std::string> jpeg_;  // what frame_'s body points into
  boost::asio::steady_timer wait_timer_;
  std::array<char, 4096> drained_{};
  std::size_t drained_bytes_ = 0;
  long long wait_after_ = 0;
  bool waiting_ = false, keep_alive_ = false, refused_ = false, closed_ = false;
};

}  // namespace ff
