// Broken invariants and bad external input: the two kinds of failure that are not device faults
// (DESIGN section 7). SMC_CHECK throws CheckFailure with file, line and the failed expression; it is caught
// at a thread's top level, which reports the stage as failed. InputError carries a message that names the
// input (file, field, value) and is turned into exit code 2 by the CLI and into HTTP 4xx by the server.
// Thread-safety: stateless.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace smc::core {

class CheckFailure : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[noreturn]] void throw_check_failure(const char* file, int line, const char* expression, const std::string& detail);

}  // namespace smc::core

// SMC_CHECK(cond) or SMC_CHECK(cond, "detail " << value): throws smc::core::CheckFailure when cond is false.
#define SMC_CHECK(condition, ...)                                                                \
  do {                                                                                           \
    if (!(condition)) {                                                                          \
      std::ostringstream smc_check_detail_;                                                      \
      smc_check_detail_ << "" __VA_OPT__(<< __VA_ARGS__);                                        \
      ::smc::core::throw_check_failure(__FILE__, __LINE__, #condition, smc_check_detail_.str()); \
    }                                                                                            \
  } while (false)
