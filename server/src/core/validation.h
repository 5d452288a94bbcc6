// Collects configuration errors in one style, naming field, expected range and value:
//   "stereo.num_disparities must be a positive multiple of 16, got 50".
// Each stage's Options::validate() fills one. Thread-safety: not thread-safe (a local value).
#pragma once

#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace smc::core {

class Validator {
 public:
  explicit Validator(std::string section) : section_(std::move(section)) {}

  template <typename T>
  void in_range(std::string_view field, T value, T low, T high) {
    if (!(value >= low && value <= high)) fail(field, range_text(low, high), value);
  }
  template <typename T>
  void positive(std::string_view field, T value) {
    if (!(value > T{0})) fail(field, "positive", value);
  }
  template <typename T>
  void non_negative(std::string_view field, T value) {
    if (!(value >= T{0})) fail(field, "at least 0", value);
  }
  void positive_multiple_of(std::string_view field, int value, int divisor) {
    if (value <= 0 || value % divisor != 0) fail(field, "a positive multiple of " + std::to_string(divisor), value);
  }
  void odd_in_range(std::string_view field, int value, int low, int high) {
    if (value % 2 == 0 || value < low || value > high) fail(field, "odd and " + range_text(low, high), value);
  }
  template <typename T>
  void fail(std::string_view field, const std::string& expected, const T& value) {
    std::ostringstream message;
    message << section_ << "." << field << " must be " << expected << ", got " << value;
    errors_.push_back(message.str());
  }

  const std::vector<std::string>& errors() const { return errors_; }
  std::vector<std::string> take() { return std::move(errors_); }

 private:
  template <typename T>
  static std::string range_text(T low, T high) {
    std::ostringstream text;
    text << "in [" << low << ", " << high << "]";
    return text.str();
  }

  std::string section_;
  std::vector<std::string> errors_;
};

}  // namespace smc::core
