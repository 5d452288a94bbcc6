// Serves the web app's files from one root folder (web/ at /): `/` is index.html, content types by
// extension, and nothing outside the root: unsafe targets are refused before touching the disk, and the
// resolved file must still lie under the root after symbolic links are followed.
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
  // The resolved file under the root, or nullopt.
  std::optional<std::filesystem::path> resolve(std::string_view path) const;

 private:
  std::filesystem::path root_;
};

}  // namespace smc::net
