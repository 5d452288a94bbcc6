// Access control: constant-time comparison, loopback detection, where tokens come from, and the policy.
#include <gtest/gtest.h>

#include "net/access.h"

namespace smc::net {
namespace {

namespace asio = boost::asio;

Request request_with(const std::string& target, const std::string& authorization = "") {
  Request request{http::verb::get, target, 11};
  if (!authorization.empty()) request.set(http::field::authorization, authorization);
  return request;
}

TEST(ConstantTimeEqual, ComparesWholeStrings) {
  EXPECT_TRUE(constant_time_equal("", ""));
  EXPECT_TRUE(constant_time_equal("secret", "secret"));
  EXPECT_FALSE(constant_time_equal("secret", "secreT"));
  EXPECT_FALSE(constant_time_equal("secret", "secret2"));
  EXPECT_FALSE(constant_time_equal("secret", "secre"));
  EXPECT_FALSE(constant_time_equal("", "x"));
  EXPECT_FALSE(constant_time_equal(std::string_view("a\0b", 3), std::string_view("a\0c", 3)));
}

// That its time does not depend on where the first difference lies is measured, not asserted (timing in a test
// is noise): tests/bench/net_bench.cpp.

TEST(IsLoopback, KnowsTheLoopbackRanges) {
  EXPECT_TRUE(is_loopback(asio::ip::make_address("127.0.0.1")));
  EXPECT_TRUE(is_loopback(asio::ip::make_address("127.0.0.2")));
  EXPECT_TRUE(is_loopback(asio::ip::make_address("::1")));
  EXPECT_TRUE(is_loopback(asio::ip::make_address("::ffff:127.0.0.1")));
  EXPECT_FALSE(is_loopback(asio::ip::make_address("0.0.0.0")));
  EXPECT_FALSE(is_loopback(asio::ip::make_address("::")));
  EXPECT_FALSE(is_loopback(asio::ip::make_address("192.0.2.10")));
}

TEST(TokenOf, ReadsBearerThenQuery) {
  EXPECT_EQ(token_of(request_with("/", "Bearer abc"), {"/", {}}), "abc");
  EXPECT_EQ(token_of(request_with("/"), {"/", {{"token", "xyz"}}}), "xyz");
  EXPECT_EQ(token_of(request_with("/", "Basic abc"), {"/", {}}), "");
}

TEST(AccessPolicy, LoopbackNeedsNoToken) {
  const AccessPolicy policy(asio::ip::make_address("127.0.0.1"), "");
  EXPECT_FALSE(policy.token_required());
  EXPECT_TRUE(policy.allows(request_with("/"), {"/", {}}));
}

TEST(AccessPolicy, OtherAddressesNeedTheToken) {
  const AccessPolicy policy(asio::ip::make_address("0.0.0.0"), "t0k3n");
  EXPECT_TRUE(policy.token_required());
  EXPECT_FALSE(policy.allows(request_with("/"), {"/", {}}));
  EXPECT_FALSE(policy.allows(request_with("/", "Bearer wrong"), {"/", {}}));
  EXPECT_FALSE(policy.allows(request_with("/"), {"/", {{"token", "t0k3"}}}));
  EXPECT_TRUE(policy.allows(request_with("/", "Bearer t0k3n"), {"/", {}}));
  EXPECT_TRUE(policy.allows(request_with("/"), {"/", {{"token", "t0k3n"}}}));
}

TEST(GenerateToken, IsLongRandomHex) {
  const std::string a = generate_token(), b = generate_token();
  EXPECT_EQ(a.size(), 64u);
  EXPECT_EQ(a.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_NE(a, b);
}

}  // namespace
}  // namespace smc::net
