#include "app/live/live_connection.hpp"

#include <charconv>
#include <limits>

#include "app/live/live_access.hpp"
#include "app/live/live_input.hpp"

namespace ff {

namespace http = boost::beast::http;
using boost::system::error_code;
using Status = http::status;

namespace {

std::string_view view(boost::beast::string_view s) { return {s.data(), s.size()}; }

bool parse_frame_number(std::string_view text, long long& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && value >= -1;
}

// On every answer, whatever its status: the page must not be framed by another site (clickjacking
// of the overlay), a body must be taken as its declared type (an error message quoting input is
// text, never HTML), the token never leaves in a Referer, and nothing is cached.
template <class Fields>
void set_security_headers(Fields& fields) {
  fields.set("X-Frame-Options", "DENY");
  fields.set("Content-Security-Policy", "frame-ancestors 'none'");
  fields.set("X-Content-Type-Options", "nosniff");
  fields.set("Referrer-Policy", "no-referrer");
  fields.set(http::field::cache_control, "no-store");
}

bool is_http_error(const error_code& ec) {
  return ec.category() == make_error_code(http::error::bad_target).category();
}

}  // namespace

LiveConnection::LiveConnection(LiveServer::Impl& server, tcp::socket socket, std::string address)
    : server_(server),
      limits_(server.options.limits),
      stream_(std::move(socket)),
      address_(std::move(address)),
      buffer_(server.options.limits.header_bytes + server.options.limits.body_bytes),
      wait_timer_(server.io) {}

LiveConnection::~LiveConnection() {
  stop_waiting();
  server_.connections.erase(this);
  if (auto it = server_.connections_of.find(address_); it != server_.connections_of.end() && --it->second == 0)
    server_.connections_of.erase(it);
}

void LiveConnection::start() {
  server_.connections.insert(this);
  ++server_.connections_of[address_];
  read_request();
}

void LiveConnection::close() {
  if (closed_) return;
  closed_ = true;
  stop_waiting();
  error_code ignored;
  stream_.socket().shutdown(tcp::socket::shutdown_both, ignored);
  stream_.close();
}

void LiveConnection::read_request() {
  if (server_.stopping) return close();
  header_.emplace();
  header_->header_limit(static_cast<std::uint32_t>(limits_.header_bytes));
  // The body's size is judged in on_header, by method and path (the parser's own default limit
  // would answer every large Content-Length as malformed).
  header_->body_limit(std::numeric_limits<std::uint64_t>::max());
  body_.reset();
  // One deadline for the whole request (header and body), not per byte: a client that trickles
  // one byte a second is dropped when it runs out, like one that sends nothing.
  stream_.expires_after(limits_.request_deadline);
  http::async_read_header(stream_, buffer_, *header_,
                          [self = shared_from_this()](error_code ec, std::size_t) { self->on_header(ec); });
}

void LiveConnection::on_header(error_code ec) {
  if (closed_) return;
  if (ec == http::error::header_limit || ec == http::error::buffer_overflow)
    return refuse(Status::request_header_fields_too_large,
                  "request line and headers over " + std::to_string(limits_.header_bytes) + " bytes");
  if (ec && is_http_error(ec)) return refuse(Status::bad_request, "malformed request");
  if (ec) return close();  // the deadline, or the client went away
  const Header& request = header_->get();
  if (static_cast<std::size_t>(std::distance(request.begin(), request.end())) > limits_.header_lines)
    return refuse(Status::request_header_fields_too_large,
                  "more than " + std::to_string(limits_.header_lines) + " header lines");
  if (request.target().size() > limits_.target_bytes)
    return refuse(Status::uri_too_long, "request target over " + std::to_string(limits_.target_bytes) + " bytes");
  // A body is taken only as Content-Length bytes, as sent: no chunks to reassemble, nothing to inflate.
  if (request.find(http::field::transfer_encoding) != request.end())
    return refuse(Status::length_required, "Transfer-Encoding is not accepted; send Content-Length");
  if (request.find(http::field::content_encoding) != request.end())
    return refuse(Status::unsupported_media_type, "Content-Encoding is not accepted");
  const bool get = request.method() == http::verb::get, post = request.method() == http::verb::post;
  if (!get && !post) return refuse(Status::method_not_allowed, "only GET and POST");
  if (!authorized(request))
    return refuse(Status::forbidden, server_.options.token.empty()
                                         ? "forbidden: the Host header must name this server's loopback address"
                                         : "forbidden: this server wants its access token (?token=...)");
  const std::string_view target = view(request.target());
  const std::size_t mark = target.find('?');
  const std::string_view path = target.substr(0, mark);
  const std::string_view query = mark == std::string_view::npos ? std::string_view() : target.substr(mark + 1);
  const auto length = header_->content_length();
  if (get) {
    if (length && *length > 0) return refuse(Status::bad_request, "a GET request has no body");
    keep_alive_ = header_->keep_alive();
    return route_get(path, query);
  }
  if (path != "/input")
    return refuse(path == "/" || path == "/state" || path == "/frame" ? Status::method_not_allowed : Status::not_found,
                  "no such endpoint");
  if (!length) return refuse(Status::length_required, "POST /input needs Content-Length");
  if (*length > limits_.body_bytes)
    return refuse(Status::payload_too_large, "body over " + std::to_string(limits_.body_bytes) + " bytes");
  // Browsers send a cross-site text/plain POST without asking first; only the session's own page
  // may drive it.
  if (!same_origin_request(view(request[http::field::origin]), view(request["Sec-Fetch-Site"]),
                           view(request[http::field::host])))
    return refuse(Status::forbidden, "forbidden: input from another origin");
  body_.emplace(std::move(*header_));
  header_.reset();
  body_->body_limit(limits_.body_bytes);
  http::async_read(stream_, buffer_, *body_,
                   [self = shared_from_this()](error_code ec, std::size_t) { self->on_body(ec); });
}

void LiveConnection::on_body(error_code ec) {
  if (closed_) return;
  if (ec == http::error::body_limit)
    return refuse(Status::payload_too_large, "body over " + std::to_string(limits_.body_bytes) + " bytes");
  if (ec && is_http_error(ec)) return refuse(Status::bad_request, "malformed request");
  if (ec) return close();
  keep_alive_ = body_->get().keep_alive();
  answer_input(body_->get().body());
}

bool LiveConnection::authorized(const Header& request) const {
  const std::string& token = server_.options.token;
  if (token.empty()) return host_is_loopback(view(request[http::field::host]), server_.port);
  const std::string_view target = view(request.target());
  const std::size_t mark = target.find('?');
  if (mark != std::string_view::npos)
    if (const auto given = query_value(target.substr(mark + 1), "token"); given && same_secret(*given, token))
      return true;
  return same_secret(cookie_value(view(request[http::field::cookie]), kTokenCookie), token);
}

void LiveConnection::route_get(std::string_view path, std::string_view query) {
  if (path == "/") {
    const std::string& token = server_.options.token;
    if (const auto given = query_value(query, "token"); given && !token.empty() && same_secret(*given, token)) {
      // First visit: the token moves into a cookie that scripts cannot read and other sites cannot
      // send, and the page's URL (history, bookmarks, screen) drops it.
      const std::string rest = query_without(query, "token");
      send_text(Status::see_other, "text/plain; charset=utf-8", "the token is now in a cookie\n");
      text_.set(http::field::location, rest.empty() ? "/" : "/?" + rest);
      text_.set(http::field::set_cookie,
                std::string(kTokenCookie) + "=" + token + "; HttpOnly; SameSite=Strict; Path=/");
      return write(text_);
    }
    send_text(Status::ok, "text/html; charset=utf-8", server_.options.page_html);
    return write(text_);
  }
  if (path == "/state") {
    send_text(Status::ok, "application/json", server_.state.get());
    return write(text_);
  }
  if (path == "/frame") {
    long long after = -1;
    if (const auto given = query_value(query, "after"); given && !parse_frame_number(*given, after))
      return refuse(Status::bad_request, "bad 'after' (a frame number >= -1)");
    return get_frame(after);
  }
  refuse(Status::not_found, "no such endpoint");
}

void LiveConnection::answer_input(const std::string& body) {
  try {
    std::vector<render::InputEvent> events = decode_input_body(body);
    const std::uint64_t seq = server_.inbox.push(std::move(events));
    if (seq == 0) send_text(Status::service_unavailable, "text/plain; charset=utf-8", "input inbox full\n");
    else send_text(Status::ok, "application/json", "{\"seq\":" + std::to_string(seq) + "}");
  } catch (const InputDecodeError& e) {
    // The reason quotes the offending input: printable and short whatever was sent.
    send_text(Status::bad_request, "text/plain; charset=utf-8", quote_safely(e.what(), 200) + "\n");
  }
  write(text_);
}

void LiveConnection::get_frame(long long after) {
  LiveFrameSlot& frames = server_.frames;
  const long long latest = frames.latest_frame();
  const bool ahead = after > latest + limits_.frames_ahead;
  if (frames.closed() || after < latest || ahead) {
    // At once: a newer frame is there, or the one asked for cannot come within a few frames.
    const LiveFrameSlot::Encoded f = latest >= 0
                                         ? frames.wait_newer(std::min(after, latest - 1), std::chrono::milliseconds(0))
                                         : LiveFrameSlot::Encoded{};
    return send_frame(f);
  }
  if (server_.waiting.size() >= limits_.waiting_frames ||
      server_.waiting_of[address_] >= limits_.waiting_frames_per_address) {
    send_text(Status::service_unavailable, "text/plain; charset=utf-8", "too many waiting frame requests\n");
    return write(text_);
  }
  // Counted before the frame is checked again, so the watcher either sees this poll or this check
  // sees its frame.
  ++server_.waiting_count;
  server_.waiting.insert(this);
  ++server_.waiting_of[address_];
  waiting_ = true;
  wait_after_ = after;
  wait_timer_.expires_after(limits_.frame_wait);
  wait_timer_.async_wait([self = shared_from_this()](error_code ec) {
    if (ec || !self->waiting_) return;
    self->stop_waiting();
    self->send_frame({});
  });
  if (frames.latest_frame() > after) answer_wait(frames.wait_newer(after, std::chrono::milliseconds(0)));
}

void LiveConnection::answer_wait(const LiveFrameSlot::Encoded& frame) {
  if (!waiting_) return;
  stop_waiting();
  send_frame(frame);
}

void LiveConnection::stop_waiting() {
  if (!waiting_) return;
  waiting_ = false;
  server_.waiting.erase(this);
  --server_.waiting_count;
  if (auto it = server_.waiting_of.find(address_); it != server_.waiting_of.end() && --it->second == 0)
    server_.waiting_of.erase(it);
  wait_timer_.cancel();
}

void LiveConnection::send_frame(const LiveFrameSlot::Encoded& f) {
  if (!f.jpeg) {
    send_text(Status::no_content, "", "");
    return write(text_);
  }
  jpeg_ = f.jpeg;
  frame_ = {};
  frame_.result(Status::ok);
  frame_.version(11);
  set_security_headers(frame_);
  frame_.set(http::field::content_type, "image/jpeg");
  frame_.set("X-Frame", std::to_string(f.frame));
  frame_.set("X-Input-Seq", std::to_string(f.input_seq));
  frame_.body() = http::span_body<const char>::value_type(jpeg_->data(), jpeg_->size());
  frame_.keep_alive(keep_alive_);
  frame_.prepare_payload();
  write(frame_);
}

void LiveConnection::send_text(Status status, std::string_view content_type, std::string body) {
  text_ = {};
  text_.result(status);
  text_.version(11);
  set_security_headers(text_);
  if (!content_type.empty()) text_.set(http::field::content_type, std::string(content_type));
  text_.body() = std::move(body);
  text_.keep_alive(keep_alive_);
  text_.prepare_payload();
}

void LiveConnection::refuse(Status status, const std::string& message) {
  keep_alive_ = false;
  refused_ = true;
  send_text(status, "text/plain; charset=utf-8", message + "\n");
  if (status == Status::method_not_allowed) text_.set(http::field::allow, "GET, POST");
  write(text_);
}

template <class Message>
void LiveConnection::write(Message& message) {
  stream_.expires_after(limits_.write_deadline);
  http::async_write(stream_, message,
                    [self = shared_from_this()](error_code ec, std::size_t) { self->on_written(ec); });
}

void LiveConnection::on_written(error_code ec) {
  if (closed_) return;
  jpeg_.reset();
  if (ec) return close();
  if (refused_) {
    // The client may still be sending what was refused; closing now would reset the connection
    // and could discard the answer before it reads it. Read and drop it for a moment instead.
    error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    stream_.expires_after(std::chrono::milliseconds(500));
    return drain();
  }
  if (!keep_alive_) return close();
  read_request();
}

void LiveConnection::drain() {
  stream_.async_read_some(boost::asio::buffer(drained_), [self = shared_from_this()](error_code ec, std::size_t n) {
    if (self->closed_) return;
    self->drained_bytes_ += n;
    if (ec || self->drained_bytes_ > (std::size_t{1} << 20)) return self->close();
    self->drain();
  });
}

}  // namespace ff
