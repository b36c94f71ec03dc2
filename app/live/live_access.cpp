#include "app/live/live_access.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/random.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace ff {

namespace {

bool v4_is_loopback(const in_addr& a) { return (ntohl(a.s_addr) >> 24) == 127; }

bool v6_is_loopback(const in6_addr& a) {
  if (IN6_IS_ADDR_LOOPBACK(&a)) return true;
  if (!IN6_IS_ADDR_V4MAPPED(&a)) return false;
  in_addr v4;
  std::memcpy(&v4, a.s6_addr + 12, sizeof v4);
  return v4_is_loopback(v4);
}

}  // namespace

std::optional<bool> numeric_address_is_loopback(std::string_view text) {
  if (text.size() > INET6_ADDRSTRLEN) return std::nullopt;
  const std::string s(text);
  in_addr v4;
  if (inet_pton(AF_INET, s.c_str(), &v4) == 1) return v4_is_loopback(v4);
  in6_addr v6;
  if (inet_pton(AF_INET6, s.c_str(), &v6) == 1) return v6_is_loopback(v6);
  return std::nullopt;
}

std::string random_token() {
  unsigned char bytes[16];
  std::size_t got = 0;
  while (got < sizeof bytes) {
    const ssize_t n = getrandom(bytes + got, sizeof bytes - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(std::string("getrandom: ") + std::strerror(errno));
    got += static_cast<std::size_t>(n);
  }
  std::string token;
  for (unsigned char b : bytes) {
    char hex[3];
    std::snprintf(hex, sizeof hex, "%02x", b);
    token += hex;
  }
  return token;
}

bool same_secret(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

std::string_view cookie_value(std::string_view header, std::string_view name) {
  while (!header.empty()) {
    const std::size_t end = header.find(';');
    std::string_view pair = header.substr(0, end);
    header = end == std::string_view::npos ? std::string_view() : header.substr(end + 1);
    while (!pair.empty() && pair.front() == ' ') pair.remove_prefix(1);
    if (pair.size() > name.size() && pair.substr(0, name.size()) == name && pair[name.size()] == '=')
      return pair.substr(name.size() + 1);
  }
  return {};
}

std::optional<std::string_view> query_value(std::string_view query, std::string_view name) {
  while (!query.empty()) {
    const std::size_t end = query.find('&');
    const std::string_view pair = query.substr(0, end);
    query = end == std::string_view::npos ? std::string_view() : query.substr(end + 1);
    if (pair.substr(0, pair.find('=')) == name)
      return pair.size() > name.size() ? pair.substr(name.size() + 1) : std::string_view();
  }
  return std::nullopt;
}

std::string query_without(std::string_view query, std::string_view name) {
  std::string kept;
  while (!query.empty()) {
    const std::size_t end = query.find('&');
    const std::string_view pair = query.substr(0, end);
    query = end == std::string_view::npos ? std::string_view() : query.substr(end + 1);
    if (pair.empty() || pair.substr(0, pair.find('=')) == name) continue;
    if (!kept.empty()) kept += '&';
    kept += pair;
  }
  return kept;
}

bool host_is_loopback(std::string_view host, int port) {
  const std::size_t colon = host.rfind(':');
  if (colon == std::string_view::npos) return false;
  int named_port = -1;
  const std::string_view digits = host.substr(colon + 1);
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), named_port);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size() || named_port != port)
    return false;
  std::string_view name = host.substr(0, colon);
  if (name == "localhost") return true;
  if (name.size() >= 2 && name.front() == '[' && name.back() == ']') {
    name = name.substr(1, name.size() - 2);
    if (name.find(':') == std::string_view::npos) return false;  // [127.0.0.1] is not a URL host
  } else if (name.find(':') != std::string_view::npos) {
    return false;  // an IPv6 address must be bracketed
  }
  return numeric_address_is_loopback(name).value_or(false);
}

bool same_origin_request(std::string_view origin, std::string_view sec_fetch_site, std::string_view host) {
  if (!origin.empty())
    return !host.empty() && origin.size() == 7 + host.size() && origin.substr(0, 7) == "http://" &&
           origin.substr(7) == host;
  return sec_fetch_site == "same-origin";
}

std::string quote_safely(std::string_view text, std::size_t max_bytes) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    char piece[5] = {c, 0};
    if (u < 0x20 || u >= 0x7f) std::snprintf(piece, sizeof piece, "\\x%02x", u);
    if (out.size() + std::strlen(piece) > max_bytes) return out + "...";
    out += piece;
  }
  return out;
}

}  // namespace ff
