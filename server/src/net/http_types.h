// The HTTP vocabulary shared by the server, the router and the REST handlers: Beast request and response
// types, a streamed (chunked) reply, and builders for the JSON error body {"error": {"code", "message"}} of
// DESIGN section 5. Thread-safety: values and stateless functions.
#pragma once

#include <boost/beast/http.hpp>

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <variant>

namespace smc::net {

namespace http = boost::beast::http;

using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;

// A reply whose body is produced chunk by chunk (Transfer-Encoding: chunked), e.g. a CSV export. next() appends
// the next chunk to its argument and returns false once the body is complete (after appending its last part).
struct StreamedReply {
  http::response<http::empty_body> header;
  std::function<bool(std::string&)> next;
};

using Reply = std::variant<Response, StreamedReply>;

// The request's path (percent-decoded) and query parameters.
struct Target {
  std::string path;
  std::map<std::string, std::string> query;
};

Response json_response(http::status status, std::string body, unsigned version = 11);
// {"error": {"code": code, "message": message}}
Response json_error(http::status status, std::string_view code, std::string_view message, unsigned version = 11);
Response plain_response(http::status status, std::string_view text, unsigned version = 11);

// A short machine-readable code per status ("not_found", "payload_too_large", ...).
std::string_view error_code_of(http::status status);

}  // namespace smc::net
