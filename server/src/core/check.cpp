#include "core/check.h"

namespace smc::core {

void throw_check_failure(const char* file, int line, const char* expression, const std::string& detail) {
  std::ostringstream message;
  message << "check failed at " << file << ":" << line << ": " << expression;
  if (!detail.empty()) message << " (" << detail << ")";
  throw CheckFailure(message.str());
}

}  // namespace smc::core
