// Request targets: splitting path and query, percent-decoding, and the check that refuses paths that could
// leave the web root (`..` segments, backslashes, NUL, encoded slashes). Thread-safety: stateless functions.
#pragma once

#include <optional>
#include <string_view>

#include "net/http_types.h"

namespace smc::net {

// nullopt for a malformed target (bad percent escape, not starting with '/').
std::optional<Target> parse_target(std::string_view target);

// False for paths with a ".." or "." segment, a backslash, a NUL byte or an empty segment inside.
bool is_safe_path(std::string_view path);

}  // namespace smc::net
