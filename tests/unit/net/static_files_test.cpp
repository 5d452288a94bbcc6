// Static files: index.html at /, content types, and nothing outside the root (traversal, symbolic links).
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

TEST(ContentType, ByExtension) {
  EXPECT_EQ(content_type_of("a.css"), "text/css; charset=utf-8");
  EXPECT_EQ(content_type_of("a.yaml"), "application/yaml");
  EXPECT_EQ(content_type_of("a.bin"), "application/octet-stream");
}

}  // namespace
}  // namespace smc::net
