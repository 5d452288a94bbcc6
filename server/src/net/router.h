// Routes requests by method and path pattern ("/api/v1/sessions/{id}") to handlers. A path that matches a
// route with another method gets 405 with an Allow header; no match is nullopt (the caller decides between a
// JSON 404 under /api and a plain page elsewhere). Thread-safety: add() before serving; match() is then safe
// from any thread.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "net/http_types.h"

namespace smc::net {

using PathParams = std::map<std::string, std::string>;
using Handler = std::function<Reply(const Request&, const Target&, const PathParams&)>;

class Router {
 public:
  void add(http::verb method, std::string pattern, Handler handler);
  // The reply of the matching route, a 405, or nullopt when no pattern matches the path.
  std::optional<Reply> route(const Request& request, const Target& target) const;

 private:
  struct Route {
    http::verb method;
    std::vector<std::string> segments;  // "{name}" captures one segment
    Handler handler;
  };
  static std::vector<std::string> split(std::string_view path);
  static bool matches(const Route& route, const std::vector<std::string>& segments, PathParams& params);

  std::vector<Route> routes_;
};

}  // namespace smc::net
