#include "net/static_files.h"

#include <fstream>
#include <map>
#include <sstream>

#include "net/target.h"

namespace smc::net {
namespace {

constexpr std::uintmax_t kMaxFileBytes = 32 * 1024 * 1024;

bool has_segment(const std::filesystem::path& relative, std::string_view name) {
  for (const std::filesystem::path& segment : relative) {
    if (segment == name) return true;
  }
  return false;
}

std::optional<Response> file_response(const Request& request, const std::filesystem::path& file, http::status status) {
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(file, error);
  if (error || size > kMaxFileBytes) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream content;
  content << in.rdbuf();
  Response response{status, request.version()};
  response.set(http::field::content_type, std::string(content_type_of(file)));
  response.set(http::field::cache_control, status == http::status::ok ? "no-cache" : "no-store");
  response.body() = content.str();
  response.prepare_payload();
  if (request.method() == http::verb::head) response.body().clear();
  return response;
}

}  // namespace

std::string_view content_type_of(const std::filesystem::path& file) {
  static const std::map<std::string, std::string_view, std::less<>> kTypes = {
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".yaml", "application/yaml"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".jpg", "image/jpeg"},
      {".ico", "image/x-icon"},
      {".txt", "text/plain; charset=utf-8"},
      {".wasm", "application/wasm"},
  };
  const auto found = kTypes.find(file.extension().string());
  return found == kTypes.end() ? std::string_view("application/octet-stream") : found->second;
}

StaticFiles::StaticFiles(std::filesystem::path root) {
  std::error_code error;
  root_ = std::filesystem::weakly_canonical(root, error);
  if (error) root_ = std::move(root);
}

std::optional<std::filesystem::path> StaticFiles::resolve(std::string_view path) const {
  if (!is_safe_path(path)) return std::nullopt;
  std::string relative(path.substr(1));
  if (relative.empty() || relative.back() == '/') relative += "index.html";
  std::error_code error;
  const std::filesystem::path file = std::filesystem::weakly_canonical(root_ / relative, error);
  if (error) return std::nullopt;
  // A symbolic link inside web/ must not lead outside it.
  const auto [root_end, file_it] = std::mismatch(root_.begin(), root_.end(), file.begin(), file.end());
  if (root_end != root_.end()) return std::nullopt;
  if (has_segment(file.lexically_relative(root_), "node_modules")) return std::nullopt;
  if (!std::filesystem::is_regular_file(file, error)) return std::nullopt;
  return file;
}

std::optional<Response> StaticFiles::serve(const Request& request, std::string_view path) const {
  const std::optional<std::filesystem::path> file = resolve(path);
  if (!file) return std::nullopt;
  return file_response(request, *file, http::status::ok);
}

std::optional<Response> StaticFiles::serve_without_token(const Request& request, std::string_view path) const {
  const std::optional<std::filesystem::path> file = resolve(path);
  if (!file) return std::nullopt;
  const std::string extension = file->extension().string();
  if (extension == ".html") {
    std::optional<Response> page = file_response(request, *file, http::status::unauthorized);
    if (page) page->set(http::field::www_authenticate, "Bearer");
    return page;
  }
  if (extension == ".js" || extension == ".mjs" || extension == ".css") {
    return file_response(request, *file, http::status::ok);
  }
  return std::nullopt;
}

}  // namespace smc::net
