#include "app/live/live_http_client.hpp"

// First: Boost 1.74's asio/awaitable.hpp uses std::exchange without including <utility>.
#include <utility>

#include <algorithm>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <cctype>
#include <optional>

namespace ff {

namespace http = boost::beast::http;
using tcp = boost::asio::ip::tcp;

namespace {

bool same_name(const std::string& a, const std::string& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

}  // namespace

std::string LiveHttpAnswer::header(const std::string& name) const {
  for (const auto& [n, v] : headers)
    if (same_name(n, name)) return v;
  return {};
}

struct LiveHttpClient::Impl {
  std::string address;
  int port;
  std::chrono::milliseconds timeout;
  boost::asio::io_context io;
  std::optional<boost::beast::tcp_stream> stream;
  boost::beast::flat_buffer buffer;

  LiveHttpAnswer exchange(http::verb verb, const std::string& target, const std::string& body, const Headers& headers) {
    // A kept-alive connection the server closed in between (its deadline) is seen only when
    // used; the request is then sent once more on a new connection.
    for (int attempt = 0; attempt < 2; ++attempt) {
      const bool fresh = !stream;
      try {
        if (!stream) {
          stream.emplace(io);
          buffer.clear();
          stream->expires_after(timeout);
          stream->connect(tcp::endpoint(boost::asio::ip::make_address(address), static_cast<unsigned short>(port)));
        }
        http::request<http::string_body> request(verb, target, 11);
        request.set(http::field::host, address + ":" + std::to_string(port));
        for (const auto& [name, value] : headers) request.set(name, value);
        if (verb == http::verb::post) {
          request.body() = body;
          request.prepare_payload();
        }
        stream->expires_after(timeout);
        http::write(*stream, request);
        http::response_parser<http::string_body> parser;
        parser.body_limit(64u << 20);
        http::read(*stream, buffer, parser);
        LiveHttpAnswer answer;
        const auto& response = parser.get();
        answer.status = static_cast<int>(response.result_int());
        for (const auto& field : response)
          answer.headers.emplace_back(std::string(field.name_string()), std::string(field.value()));
        answer.body = response.body();
        if (!response.keep_alive()) stream.reset();
        return answer;
      } catch (const boost::system::system_error&) {
        stream.reset();
        if (fresh) break;
      }
    }
    return {};
  }
};

LiveHttpClient::LiveHttpClient(std::string address, int port, std::chrono::milliseconds timeout)
    : impl_(std::make_unique<Impl>()) {
  impl_->address = std::move(address);
  impl_->port = port;
  impl_->timeout = timeout;
}
LiveHttpClient::~LiveHttpClient() = default;
LiveHttpClient::LiveHttpClient(LiveHttpClient&&) noexcept = default;

LiveHttpAnswer LiveHttpClient::get(const std::string& target, const Headers& headers) {
  return impl_->exchange(http::verb::get, target, {}, headers);
}

LiveHttpAnswer LiveHttpClient::post(const std::string& target, const std::string& body, const Headers& headers) {
  return impl_->exchange(http::verb::post, target, body, headers);
}

std::string LiveHttpClient::origin() const { return "http://" + impl_->address + ":" + std::to_string(impl_->port); }

}  // namespace ff
