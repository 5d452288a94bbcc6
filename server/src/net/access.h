// Access control of DESIGN section 5: on a loopback listen address no token is needed; on any other address
// every request carries the token as `Authorization: Bearer T` or `?token=T` (for <img> tags and WebSockets).
// Tokens are compared in constant time so response timing does not leak how much of a guess was right.
// Thread-safety: stateless functions; AccessPolicy is immutable.
#pragma once

#include <boost/asio/ip/address.hpp>

#include <string>
#include <string_view>

#include "net/http_types.h"

namespace smc::net {

// Equal length and bytes, in time that depends only on the lengths.
bool constant_time_equal(std::string_view a, std::string_view b);

// 127.0.0.0/8, ::1, and IPv4-mapped loopback.
bool is_loopback(const boost::asio::ip::address& address);

// 32 random bytes as 64 hex digits, from the operating system's random device.
std::string generate_token();

// The token of a request: the Bearer credentials, else the token query parameter; empty when none.
std::string token_of(const Request& request, const Target& target);

class AccessPolicy {
 public:
  // A token is required exactly when the listen address is not loopback.
  AccessPolicy(const boost::asio::ip::address& listen_address, std::string token);

  bool token_required() const { return required_; }
  const std::string& token() const { return token_; }
  bool allows(const Request& request, const Target& target) const;

 private:
  bool required_;
  std::string token_;
};

}  // namespace smc::net
