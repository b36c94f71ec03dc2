// The live server's access rules (app/live/live_access.hpp) on their own: loopback by the parsed
// address, the Host check, the origin check, the token and its cookie, safe quoting.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "app/live/live_access.hpp"

namespace ff {
namespace {

TEST(LiveAccess, LoopbackIsDecidedByTheParsedAddress) {
  for (const char* a : {"127.0.0.1", "127.0.0.2", "127.1.2.3", "127.255.255.255", "::1", "::ffff:127.0.0.9"})
    EXPECT_EQ(numeric_address_is_loopback(a), true) << a;
  for (const char* a : {"0.0.0.0", "::", "128.0.0.1", "10.0.0.1", "126.255.255.255", "::2", "::ffff:10.0.0.1"})
    EXPECT_EQ(numeric_address_is_loopback(a), false) << a;
  for (const char* a : {"127.", "127.0.0.1.example", "localhost", "127.0.0.1:80", ""})
    EXPECT_EQ(numeric_address_is_loopback(a), std::nullopt) << a;
}

TEST(LiveAccess, HostHeaderMustNameLoopbackAndThePort) {
  for (const char* h : {"127.0.0.1:8080", "127.0.0.2:8080", "localhost:8080", "[::1]:8080"})
    EXPECT_TRUE(host_is_loopback(h, 8080)) << h;
  for (const char* h : {"127.0.0.1:8081", "127.0.0.1", "127.evil.example:8080", "evil.example:8080", "[127.0.0.1]:8080",
                        "::1:8080", "127.0.0.1:8080x", "127.0.0.1:", ":8080", "localhost.evil:8080", ""})
    EXPECT_FALSE(host_is_loopback(h, 8080)) << h;
}

TEST(LiveAccess, InputOnlyFromTheOwnOrigin) {
  EXPECT_TRUE(same_origin_request("http://127.0.0.1:8080", "", "127.0.0.1:8080"));
  EXPECT_TRUE(same_origin_request("http://127.0.0.1:8080", "same-origin", "127.0.0.1:8080"));
  EXPECT_TRUE(same_origin_request("", "same-origin", "127.0.0.1:8080"));
  EXPECT_FALSE(same_origin_request("http://evil.example", "", "127.0.0.1:8080"));
  EXPECT_FALSE(same_origin_request("http://127.0.0.1:8081", "", "127.0.0.1:8080"));
  EXPECT_FALSE(same_origin_request("https://127.0.0.1:8080", "", "127.0.0.1:8080"));
  EXPECT_FALSE(same_origin_request("null", "", "127.0.0.1:8080"));
  EXPECT_FALSE(same_origin_request("", "cross-site", "127.0.0.1:8080"));
  EXPECT_FALSE(same_origin_request("", "same-site", "127.0.0.1:8080"));
  EXPECT_FALSE(same_origin_request("", "", "127.0.0.1:8080"));  // a request that says nothing is refused
  EXPECT_FALSE(same_origin_request("http://", "", ""));
}

TEST(LiveAccess, TokensAre128RandomBits) {
  std::set<std::string> seen;
  std::set<char> digits;
  for (int i = 0; i < 64; ++i) {
    const std::string t = random_token();
    ASSERT_EQ(t.size(), 32u);
    for (char c : t) ASSERT_TRUE((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f')) << t;
    digits.insert(t.begin(), t.end());
    seen.insert(t);
  }
  EXPECT_EQ(seen.size(), 64u);
  EXPECT_EQ(digits.size(), 16u);  // 2048 hex digits: each of the 16 appears (p of a miss < 1e-55)
}

TEST(LiveAccess, SecretsCookiesAndQueries) {
  EXPECT_TRUE(same_secret("abc", "abc"));
  EXPECT_FALSE(same_secret("abc", "abd"));
  EXPECT_FALSE(same_secret("abc", "ab"));
  EXPECT_EQ(cookie_value("a=1; formflight_token=xyz; b=2", kTokenCookie), "xyz");
  EXPECT_EQ(cookie_value("formflight_token=xyz", kTokenCookie), "xyz");
  EXPECT_EQ(cookie_value("xformflight_token=xyz", kTokenCookie), "");
  EXPECT_EQ(cookie_value("", kTokenCookie), "");
  EXPECT_EQ(query_value("after=3&token=t", "token"), "t");
  EXPECT_EQ(query_value("after=3", "token"), std::nullopt);
  EXPECT_EQ(query_value("token", "token"), "");
  EXPECT_EQ(query_without("token=t&view=1", "token"), "view=1");
  EXPECT_EQ(query_without("a=1&token=t&b=2", "token"), "a=1&b=2");
  EXPECT_EQ(query_without("token=t", "token"), "");
}

TEST(LiveAccess, QuotingIsPrintableAndCapped) {
  EXPECT_EQ(quote_safely("plain text"), "plain text");
  EXPECT_EQ(quote_safely(std::string("a\x01\xff\n", 4)), "a\\x01\\xff\\x0a");
  const std::string quoted = quote_safely(std::string(1000, '\x7f'), 160);
  EXPECT_LE(quoted.size(), 163u);
  EXPECT_EQ(quoted.substr(quoted.size() - 3), "...");
}

}  // namespace
}  // namespace ff
