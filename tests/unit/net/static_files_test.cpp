// Static files: index.html at /, content types, nothing outside the root (traversal, symbolic links), never
// node_modules/, and what a request without a token gets (the page as a 401, scripts and styles, nothing else).
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "net/static_files.h"

namespace smc::net {
namespace {

class StaticFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    base_ = std::filesystem::temp_directory_path() / ("smc_static_" + std::to_string(random()));
    std::filesystem::create_directories(base_ / "web" / "js");
    std::ofstream(base_ / "web" / "index.html") << "<!doctype html>";
    std::ofstream(base_ / "web" / "js" / "app.js") << "export {};";
    std::ofstream(base_ / "web" / "app.css") << "body {}";
    std::ofstream(base_ / "web" / "package.json") << "{}";
    std::filesystem::create_directories(base_ / "web" / "node_modules" / "three");
    std::ofstream(base_ / "web" / "node_modules" / "three" / "index.js") << "export {};";
    std::ofstream(base_ / "secret.txt") << "secret";
    std::filesystem::create_symlink(base_ / "secret.txt", base_ / "web" / "link.txt");
  }
  void TearDown() override { std::filesystem::remove_all(base_); }

  std::optional<Response> get(const StaticFiles& files, const std::string& path) const {
    const Request request{http::verb::get, path, 11};
    return files.serve(request, path);
  }

  std::filesystem::path base_;
};

TEST_F(StaticFilesTest, ServesIndexAndFilesWithTypes) {
  const StaticFiles files(base_ / "web");
  const std::optional<Response> index = get(files, "/");
  ASSERT_TRUE(index);
  EXPECT_EQ(index->body(), "<!doctype html>");
  EXPECT_EQ((*index)[http::field::content_type], "text/html; charset=utf-8");
  const std::optional<Response> script = get(files, "/js/app.js");
  ASSERT_TRUE(script);
  EXPECT_EQ((*script)[http::field::content_type], "text/javascript; charset=utf-8");
}

TEST_F(StaticFilesTest, RefusesEverythingOutsideTheRoot) {
  const StaticFiles files(base_ / "web");
  EXPECT_FALSE(get(files, "/../secret.txt"));
  EXPECT_FALSE(get(files, "/js/../../secret.txt"));
  EXPECT_FALSE(get(files, "/link.txt"));  // a link leading out of web/
  EXPECT_FALSE(get(files, "/missing.html"));
  EXPECT_FALSE(get(files, "/js"));  // a folder
}

TEST_F(StaticFilesTest, NeverServesNodeModules) {
  const StaticFiles files(base_ / "web");
  EXPECT_FALSE(get(files, "/node_modules/three/index.js"));
  EXPECT_FALSE(files.resolve("/node_modules/three/index.js"));
}

TEST_F(StaticFilesTest, WithoutATokenPagesAre401AndScriptsAndStylesLoad) {
  const StaticFiles files(base_ / "web");
  const auto without_token = [&](const std::string& path) {
    const Request request{http::verb::get, path, 11};
    return files.serve_without_token(request, path);
  };
  const std::optional<Response> page = without_token("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->result(), http::status::unauthorized);
  EXPECT_EQ((*page)[http::field::www_authenticate], "Bearer");
  EXPECT_EQ(page->body(), "<!doctype html>");
  const std::optional<Response> script = without_token("/js/app.js");
  ASSERT_TRUE(script);
  EXPECT_EQ(script->result(), http::status::ok);
  EXPECT_EQ(script->body(), "export {};");
  const std::optional<Response> style = without_token("/app.css");
  ASSERT_TRUE(style);
  EXPECT_EQ(style->result(), http::status::ok);
  EXPECT_FALSE(without_token("/package.json"));  // not a script or style: the caller answers 401
  EXPECT_FALSE(without_token("/node_modules/three/index.js"));
  EXPECT_FALSE(without_token("/../secret.txt"));
  EXPECT_FALSE(without_token("/missing.js"));
}

TEST_F(StaticFilesTest, HeadHasTheHeadersWithoutTheBody) {
  const StaticFiles files(base_ / "web");
  const Request request{http::verb::head, "/js/app.js", 11};
  const std::optional<Response> head = files.serve(request, "/js/app.js");
  ASSERT_TRUE(head);
  EXPECT_TRUE(head->body().empty());
  EXPECT_EQ((*head)[http::field::content_length], "10");
}

TEST(ContentType, ByExtension) {
  EXPECT_EQ(content_type_of("a.css"), "text/css; charset=utf-8");
  EXPECT_EQ(content_type_of("a.yaml"), "application/yaml");
  EXPECT_EQ(content_type_of("a.bin"), "application/octet-stream");
}

}  // namespace
}  // namespace smc::net
