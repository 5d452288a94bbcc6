// Routing by method and pattern, path parameters, 405 with Allow, and no match.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "net/router.h"

namespace smc::net {
namespace {

Reply text(std::string body) { return plain_response(http::status::ok, body); }

Router test_router() {
  Router router;
  router.add(http::verb::get, "/api/v1/sessions", [](const auto&, const auto&, const auto&) { return text("list"); });
  router.add(http::verb::post, "/api/v1/sessions",
             [](const auto&, const auto&, const auto&) { return text("create"); });
  router.add(http::verb::get, "/api/v1/sessions/{id}",
             [](const auto&, const auto&, const PathParams& p) { return text("get " + p.at("id")); });
  router.add(http::verb::post, "/api/v1/sessions/{id}/stop",
             [](const auto&, const auto&, const PathParams& p) { return text("stop " + p.at("id")); });
  return router;
}

std::optional<Reply> route(const Router& router, http::verb method, const std::string& path) {
  const Request request{method, path, 11};
  return router.route(request, {path, {}});
}

std::string body_of(const std::optional<Reply>& reply) { return std::get<Response>(*reply).body(); }

TEST(Router, MatchesMethodAndPath) {
  const Router router = test_router();
  EXPECT_EQ(body_of(route(router, http::verb::get, "/api/v1/sessions")), "list");
  EXPECT_EQ(body_of(route(router, http::verb::post, "/api/v1/sessions")), "create");
  EXPECT_EQ(body_of(route(router, http::verb::get, "/api/v1/sessions/42")), "get 42");
  EXPECT_EQ(body_of(route(router, http::verb::post, "/api/v1/sessions/7/stop")), "stop 7");
}

TEST(Router, HeadIsAnsweredLikeGet) {
  EXPECT_EQ(body_of(route(test_router(), http::verb::head, "/api/v1/sessions")), "list");
}

TEST(Router, WrongMethodIs405WithAllow) {
  const std::optional<Reply> reply = route(test_router(), http::verb::delete_, "/api/v1/sessions");
  ASSERT_TRUE(reply);
  const Response& response = std::get<Response>(*reply);
  EXPECT_EQ(response.result(), http::status::method_not_allowed);
  EXPECT_EQ(response[http::field::allow], "GET, POST");
  EXPECT_EQ(nlohmann::json::parse(response.body())["error"]["code"], "method_not_allowed");
}

TEST(Router, NoMatchIsNullopt) {
  const Router router = test_router();
  EXPECT_FALSE(route(router, http::verb::get, "/api/v1/nothing"));
  EXPECT_FALSE(route(router, http::verb::get, "/api/v1/sessions/1/2"));
  EXPECT_FALSE(route(router, http::verb::get, "/"));
}

TEST(JsonError, HasCodeAndMessage) {
  const Response response = json_error(http::status::conflict, "conflict", "session 1 is active");
  EXPECT_EQ(response.result(), http::status::conflict);
  EXPECT_EQ(response[http::field::content_type], "application/json");
  const nlohmann::json body = nlohmann::json::parse(response.body());
  EXPECT_EQ(body, (nlohmann::json{{"error", {{"code", "conflict"}, {"message", "session 1 is active"}}}}));
}

}  // namespace
}  // namespace smc::net
