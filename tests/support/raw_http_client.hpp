#pragma once
// Test support: a loopback TCP client that writes exactly the bytes a hostile client would (no
// HTTP library in between), with every wait bounded, and reads whatever the server answers.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

namespace ff::test {

class RawClient {
 public:
  explicit RawClient(int port, const char* address = "127.0.0.1") {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    timeval send_timeout{1, 0};  // a server that stops reading makes send() give up, not hang
    ::setsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &send_timeout, sizeof send_timeout);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    ::inet_pton(AF_INET, address, &a.sin_addr);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~RawClient() {
    if (fd_ >= 0) ::close(fd_);
  }
  RawClient(const RawClient&) = delete;
  RawClient& operator=(const RawClient&) = delete;

  bool connected() const { return connected_; }
  // Sends all of `bytes`; false when the server has closed, stopped reading, or started answering
  // (a refused request is not sent on).
  bool send(std::string_view bytes) {
    while (!bytes.empty()) {
      if (answer_waiting()) return false;
      const ssize_t n = ::send(fd_, bytes.data(), std::min<std::size_t>(bytes.size(), 65536), MSG_NOSIGNAL);
      if (n <= 0) return false;
      sent_ += static_cast<std::size_t>(n);
      bytes.remove_prefix(static_cast<std::size_t>(n));
    }
    return true;
  }
  // Sends `chunk` repeatedly up to `total` bytes, stopping as send() does.
  std::size_t send_repeated(std::string_view chunk, std::size_t total) {
    const std::size_t start = sent_;
    while (sent_ - start < total && send(chunk)) {
    }
    return sent_ - start;
  }
  // Everything the server sends until it closes or `timeout` passes (0: what is there now).
  std::string read_all(std::chrono::milliseconds timeout) {
    std::string got;
    read_until(got, timeout, [](const std::string&) { return false; });
    return got;
  }
  // One answer: its head and Content-Length bytes of body, or what came until `timeout`.
  std::string read_answer(std::chrono::milliseconds timeout) {
    std::string got;
    read_until(got, timeout, [](const std::string& s) {
      const std::size_t head = s.find("\r\n\r\n");
      if (head == std::string::npos) return false;
      const std::size_t field = s.find("Content-Length: ");
      const std::size_t length = field < head ? std::stoul(s.substr(field + 16)) : 0;
      return s.size() >= head + 4 + length;
    });
    return got;
  }
  // True once read_all() saw the server close the connection.
  bool closed_by_server() const { return closed_by_server_; }

 private:
  template <class Done>
  void read_until(std::string& got, std::chrono::milliseconds timeout, Done done) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (!done(got)) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(std::max<long long>(0, left.count()))) <= 0) break;
      char buffer[65536];
      const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
      if (n <= 0) {
        closed_by_server_ = true;
        break;
      }
      got.append(buffer, static_cast<std::size_t>(n));
    }
  }
  bool answer_waiting() const {
    pollfd p{fd_, POLLIN, 0};
    return ::poll(&p, 1, 0) > 0;
  }
  int fd_ = -1;
  bool connected_ = false, closed_by_server_ = false;
  std::size_t sent_ = 0;
};

// The status code of an HTTP answer's first line, or -1.
inline int status_of_answer(const std::string& answer) {
  if (answer.size() < 12 || answer.compare(0, 5, "HTTP/") != 0) return -1;
  return std::stoi(answer.substr(9, 3));
}

// The answer's body (after the blank line).
inline std::string body_of_answer(const std::string& answer) {
  const std::size_t at = answer.find("\r\n\r\n");
  return at == std::string::npos ? std::string() : answer.substr(at + 4);
}

}  // namespace ff::test
