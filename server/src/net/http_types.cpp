#include "net/http_types.h"

#include <nlohmann/json.hpp>

namespace smc::net {

Response json_response(http::status status, std::string body, unsigned version) {
  Response response{status, version};
  response.set(http::field::content_type, "application/json");
  response.set(http::field::cache_control, "no-store");
  response.body() = std::move(body);
  response.prepare_payload();
  return response;
}

Response json_error(http::status status, std::string_view code, std::string_view message, unsigned version) {
  const nlohmann::json body = {{"error", {{"code", code}, {"message", message}}}};
  return json_response(status, body.dump(), version);
}

Response plain_response(http::status status, std::string_view text, unsigned version) {
  Response response{status, version};
  response.set(http::field::content_type, "text/plain; charset=utf-8");
  response.body() = std::string(text);
  response.prepare_payload();
  return response;
}

std::string_view error_code_of(http::status status) {
  switch (status) {
    case http::status::bad_request:
      return "bad_request";
    case http::status::unauthorized:
      return "unauthorized";
    case http::status::not_found:
      return "not_found";
    case http::status::method_not_allowed:
      return "method_not_allowed";
    case http::status::conflict:
      return "conflict";
    case http::status::payload_too_large:
      return "payload_too_large";
    case http::status::unsupported_media_type:
      return "unsupported_media_type";
    case http::status::request_header_fields_too_large:
      return "header_too_large";
    case http::status::service_unavailable:
      return "unavailable";
    case http::status::request_timeout:
      return "timeout";
    default:
      return static_cast<unsigned>(status) >= 500 ? "internal" : "error";
  }
}

}  // namespace smc::net
