#pragma once
// Who may use a live session's HTTP server (docs/LIVE.md, "Threat model"): the rules on the text
// of a request, apart from the HTTP library, so that each can be tested on its own.
//   - Loopback is decided by the parsed address: any of 127.0.0.0/8 and ::1 (never by a name's text).
//   - Without a token (loopback binds) the Host header must name a loopback address or `localhost`
//     with the server's port (a page on another site cannot reach the port by DNS rebinding).
//   - With a token (every other bind) a request carries it as ?token=T or in the session cookie.
//   - POST /input must come from the session's own origin (Origin, or Sec-Fetch-Site: same-origin).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace ff {

// Whether a numeric address is in 127.0.0.0/8 or is ::1 (also IPv4-mapped ::ffff:127.x.y.z);
// nullopt when `text` is not a numeric address. The server asks it of the address it bound, so a
// name is judged by what it resolved to.
std::optional<bool> numeric_address_is_loopback(std::string_view text);

// 128 bits from the kernel's random source (getrandom(2)) as 32 lowercase hex digits. Throws
// std::runtime_error when the kernel refuses.
std::string random_token();
// Compares every byte whatever the first difference, so the time taken tells nothing.
bool same_secret(std::string_view a, std::string_view b);

// The session cookie that carries the token after the first visit.
inline constexpr std::string_view kTokenCookie = "formflight_token";
// The cookie's value in a Cookie header (`a=1; formflight_token=T`), or empty.
std::string_view cookie_value(std::string_view cookie_header, std::string_view name);
// A query parameter's raw value (no percent-decoding: the values used here are hex and digits).
std::optional<std::string_view> query_value(std::string_view query, std::string_view name);
// The query string without `name=...` (to drop the token from the page's URL); no '?'.
std::string query_without(std::string_view query, std::string_view name);

// Host header `NAME:PORT` naming a loopback address (127.0.0.0/8, [::1]) or `localhost`, and `port`.
bool host_is_loopback(std::string_view host, int port);
// POST /input's origin check: Origin equal to http://HOST (the Host the request named), or no
// Origin and Sec-Fetch-Site `same-origin`. Anything else (no header at all included) is refused.
bool same_origin_request(std::string_view origin, std::string_view sec_fetch_site, std::string_view host);

// `text` for an error message: printable ASCII kept, every other byte as \xNN, at most
// `max_bytes` of the result (then "...").
std::string quote_safely(std::string_view text, std::size_t max_bytes = 160);

}  // namespace ff
