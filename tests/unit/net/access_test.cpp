// Access control: constant-time comparison, loopback detection, where tokens come from, and the policy.
#include <gtest/gtest.h>

#include <chrono>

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

// The time must not depend on where the first difference is. Timing in a unit test is noisy, so this only
// checks the gross property: a first-byte mismatch is not much faster than a last-byte one.
TEST(ConstantTimeEqual, TimeDoesNotDependOnTheFirstDifference) {
  const std::string token(4096, 'a');
  std::string early = token, late = token;
  early.front() = 'b';
  late.back() = 'b';
  const auto time_of = [&](const std::string& guess) {
    volatile bool sink = false;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 2000; ++i) sink = sink ^ constant_time_equal(token, guess);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  double early_s = 1e9, late_s = 1e9;
  for (int round = 0; round < 5; ++round) {  // best of five rounds, against scheduling noise
    early_s = std::min(early_s, time_of(early));
    late_s = std::min(late_s, time_of(late));
  }
  EXPECT_GT(early_s, 0.5 * late_s) << "early " << early_s << " s, late " << late_s << " s";
}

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
