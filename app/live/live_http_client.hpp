#pragma once
// A small blocking HTTP/1.1 client for the live server (Boost.Beast): `formflight bench live`
// pulls frames and posts input with it, as the page does, and the tests use it as a well-behaved
// client. One kept-alive connection, opened again when the server has closed it.
#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ff {

struct LiveHttpAnswer {
  int status = -1;  // -1: no answer (refused, reset, timed out)
  std::vector<std::pair<std::string, std::string>> headers;
  std::string body;
  // The first header of that name (case-insensitive), or empty.
  std::string header(const std::string& name) const;
};

class LiveHttpClient {
 public:
  using Headers = std::vector<std::pair<std::string, std::string>>;
  // Host defaults to ADDRESS:PORT; every request sends it unless `headers` names one.
  LiveHttpClient(std::string address, int port, std::chrono::milliseconds timeout = std::chrono::seconds(10));
  ~LiveHttpClient();
  LiveHttpClient(LiveHttpClient&&) noexcept;
  LiveHttpClient(const LiveHttpClient&) = delete;
  LiveHttpClient& operator=(const LiveHttpClient&) = delete;

  LiveHttpAnswer get(const std::string& target, const Headers& headers = {});
  // POST with Content-Length; add {"Origin", origin()} for the live server's input channel.
  LiveHttpAnswer post(const std::string& target, const std::string& body, const Headers& headers = {});
  // http://ADDRESS:PORT, the origin of the server's own page.
  std::string origin() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ff
