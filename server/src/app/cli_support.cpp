#include "app/cli_support.h"

#include <fstream>
#include <iostream>

#include "core/check.h"

namespace smc::app {

std::filesystem::path bundled_recording() {
  // The bundled sample lives in the source tree's recordings/ (an embedded default of the build).
  return std::filesystem::path(SMC_DEFAULT_RECORDING);
}

int parse_model_level(const std::string& text) {
  if (text == "auto") return 0;
  if (text.size() == 1 && text[0] >= '1' && text[0] <= '5') return text[0] - '0';
  throw core::InputError("--model must be auto or 1..5, got \"" + text + "\"");
}

CLI::Validator model_level_validator() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        if (value == "auto" || (value.size() == 1 && value[0] >= '1' && value[0] <= '5')) return {};
        return "must be auto or 1..5, got \"" + value + "\"";
      },
      "auto|1..5");
}

pipeline::Config load_config(const std::optional<std::filesystem::path>& config_file, int model_level) {
  pipeline::Config config = config_file ? pipeline::load_config_file(*config_file) : pipeline::Config{};
  config.pose.model_level = model_level;
  const std::vector<std::string> errors = config.validate();
  if (!errors.empty()) throw core::InputError(errors.front());
  return config;
}

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  if (path == "-") {
    std::cout << text;
    return;
  }
  std::ofstream out(path, std::ios::binary);
  if (!out) throw core::InputError(path.string() + ": cannot be written");
  out << text;
  if (!out) throw core::InputError(path.string() + ": write failed");
}

}  // namespace smc::app
