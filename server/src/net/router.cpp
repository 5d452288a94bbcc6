#include "net/router.h"

namespace smc::net {

std::vector<std::string> Router::split(std::string_view path) {
  std::vector<std::string> segments;
  std::size_t start = 0;
  while (start < path.size()) {
    if (path[start] == '/') {
      ++start;
      continue;
    }
    const std::size_t end = path.find('/', start);
    segments.emplace_back(path.substr(start, end - start));
    if (end == std::string_view::npos) break;
    start = end;
  }
  return segments;
}

void Router::add(http::verb method, std::string pattern, Handler handler) {
  routes_.push_back({method, split(pattern), std::move(handler)});
}

bool Router::matches(const Route& route, const std::vector<std::string>& segments, PathParams& params) {
  if (route.segments.size() != segments.size()) return false;
  PathParams captured;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::string& pattern = route.segments[i];
    if (pattern.size() > 2 && pattern.front() == '{' && pattern.back() == '}') {
      captured[pattern.substr(1, pattern.size() - 2)] = segments[i];
    } else if (pattern != segments[i]) {
      return false;
    }
  }
  params = std::move(captured);
  return true;
}

std::optional<Reply> Router::route(const Request& request, const Target& target) const {
  const std::vector<std::string> segments = split(target.path);
  std::string allowed;
  for (const Route& route : routes_) {
    PathParams params;
    if (!matches(route, segments, params)) continue;
    const bool head_as_get = request.method() == http::verb::head && route.method == http::verb::get;
    if (route.method == request.method() || head_as_get) return route.handler(request, target, params);
    if (!allowed.empty()) allowed += ", ";
    allowed += std::string(http::to_string(route.method));
  }
  if (allowed.empty()) return std::nullopt;
  Response response =
      json_error(http::status::method_not_allowed, "method_not_allowed",
                 std::string(request.method_string()) + " is not allowed on " + target.path + "; allowed: " + allowed,
                 request.version());
  response.set(http::field::allow, allowed);
  return Reply{std::move(response)};
}

}  // namespace smc::net
