#include "net/access.h"

#include <array>
#include <cstdio>
#include <random>

namespace smc::net {

bool constant_time_equal(std::string_view a, std::string_view b) {
  // Compare every byte of the longer input, so the time does not depend on where they first differ.
  const std::size_t length = std::max(a.size(), b.size());
  unsigned difference = a.size() == b.size() ? 0u : 1u;
  for (std::size_t i = 0; i < length; ++i) {
    const auto x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0u;
    const auto y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0u;
    difference |= x ^ y;
  }
  // Keep the compiler from turning the loop into an early-exit comparison.
  volatile unsigned result = difference;
  return result == 0;
}

bool is_loopback(const boost::asio::ip::address& address) {
  if (address.is_v6() && address.to_v6().is_v4_mapped()) {
    return address.to_v6().to_v4().is_loopback();
  }
  return address.is_loopback();
}

std::string generate_token() {
  std::random_device random;  // the kernel's CSPRNG on Linux
  std::string token;
  for (int i = 0; i < 8; ++i) {
    std::array<char, 9> hex{};
    std::snprintf(hex.data(), hex.size(), "%08x", static_cast<unsigned>(random()));
    token += hex.data();
  }
  return token;
}

std::string token_of(const Request& request, const Target& target) {
  const auto authorization = request.find(http::field::authorization);
  if (authorization != request.end()) {
    constexpr std::string_view kBearer = "Bearer ";
    const std::string_view value(authorization->value().data(), authorization->value().size());
    if (value.substr(0, kBearer.size()) == kBearer) return std::string(value.substr(kBearer.size()));
  }
  const auto query = target.query.find("token");
  return query == target.query.end() ? std::string() : query->second;
}

AccessPolicy::AccessPolicy(const boost::asio::ip::address& listen_address, std::string token)
    : required_(!is_loopback(listen_address)), token_(std::move(token)) {}

bool AccessPolicy::allows(const Request& request, const Target& target) const {
  if (!required_) return true;
  return !token_.empty() && constant_time_equal(token_of(request, target), token_);
}

}  // namespace smc::net
