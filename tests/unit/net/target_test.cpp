// Request targets: path and query parsing, percent-decoding, and refusing paths that could leave the web root.
#include <gtest/gtest.h>

#include "net/target.h"

namespace smc::net {
namespace {

TEST(ParseTarget, SplitsPathAndDecodedQuery) {
  const std::optional<Target> target = parse_target("/stream/left.mjpg?fps=10&token=a%2Bb&flag&x=1+2");
  ASSERT_TRUE(target);
  EXPECT_EQ(target->path, "/stream/left.mjpg");
  EXPECT_EQ(target->query.at("fps"), "10");
  EXPECT_EQ(target->query.at("token"), "a+b");
  EXPECT_EQ(target->query.at("flag"), "");
  EXPECT_EQ(target->query.at("x"), "1 2");
}

TEST(ParseTarget, DecodesThePath) {
  EXPECT_EQ(parse_target("/a%20b.html")->path, "/a b.html");
  EXPECT_EQ(parse_target("/%2e%2e/x")->path, "/../x");  // decoded, then refused by is_safe_path
}

TEST(ParseTarget, RefusesMalformedTargets) {
  EXPECT_FALSE(parse_target(""));
  EXPECT_FALSE(parse_target("relative/path"));
  EXPECT_FALSE(parse_target("http://example.invalid/"));
  EXPECT_FALSE(parse_target("/bad%zz"));
  EXPECT_FALSE(parse_target("/cut%2"));
  EXPECT_FALSE(parse_target("/..%2fetc%2fpasswd"));  // an encoded slash
  EXPECT_FALSE(parse_target("/a%2Fb"));
}

TEST(IsSafePath, AcceptsOrdinaryPaths) {
  for (const char* path : {"/", "/index.html", "/js/app.js", "/api/v1/sessions/3/frames.csv", "/dir/"}) {
    EXPECT_TRUE(is_safe_path(path)) << path;
  }
}

TEST(IsSafePath, RefusesTraversalAndOddSegments) {
  for (const char* path : {"/..", "/../etc/passwd", "/a/../../b", "/a/..", "/./a", "/a/./b", "//etc/passwd", "/a//b",
                           "/a\\..\\b", "relative"}) {
    EXPECT_FALSE(is_safe_path(path)) << path;
  }
  EXPECT_FALSE(is_safe_path(std::string_view("/a\0b", 4)));
}

}  // namespace
}  // namespace smc::net
