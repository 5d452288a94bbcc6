// Serves the web app's files from one root folder (web/ at /): `/` is index.html, content types by
// extension, and nothing outside the root: unsafe targets are refused before touching the disk, and the
// resolved file must still lie under the root after symbolic links are followed. `node_modules/` is never
// served: the build copies the few library files the page needs to `vendor/` (web/vendor.mjs).
// Without a valid token (DESIGN section 5) pages answer 401 with their body, so a browser shows the page
// and the page asks for the token; scripts and styles, which hold no data, answer as usual.
// Thread-safety: immutable after construction, safe from any thread.
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

#include "net/http_types.h"

namespace smc::net {

std::string_view content_type_of(const std::filesystem::path& file);

class StaticFiles {
 public:
  explicit StaticFiles(std::filesystem::path root);

  // The file's response for GET/HEAD (body empty for HEAD), or nullopt when not found or outside the root.
  std::optional<Response> serve(const Request& request, std::string_view path) const;
  // The same for a request that lacks a valid token: an HTML page comes with status 401 and
  // `WWW-Authenticate: Bearer`, scripts and styles with 200, any other file is nullopt (the caller answers 401).
  std::optional<Response> serve_without_token(const Request& request, std::string_view path) const;
  // The resolved file under the root, or nullopt.
  std::optional<std::filesystem::path> resolve(std::string_view path) const;

 private:
  std::filesystem::path root_;
};

}  // namespace smc::net
