#include "app/cli_support.h"

#include <fstream>
#include <iostream>

#include "core/check.h"
#include "core/keypoints.h"

namespace smc::app {

std::filesystem::path bundled_recording() {
  // The bundled sample lives in the source tree's recordings/ (an embedded default of the build).
  return std::filesystem::path(SMC_DEFAULT_RECORDING);
}

namespace {

constexpr char kMaxLevelDigit = static_cast<char>('0' + core::kMaxModelLevel);
const std::string kModelLevels = "auto or 1.." + std::to_string(core::kMaxModelLevel);

bool is_level_digit(const std::string& text) { return text.size() == 1 && text[0] >= '1' && text[0] <= kMaxLevelDigit; }

}  // namespace

int parse_model_level(const std::string& text) {
  if (text == "auto") return 0;
  if (is_level_digit(text)) return text[0] - '0';
  throw core::InputError("--model must be " + kModelLevels + ", got \"" + text + "\"");
}

CLI::Validator model_level_validator() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        if (value == "auto" || is_level_digit(value)) return {};
        return "must be " + kModelLevels + ", got \"" + value + "\"";
      },
      "auto|1.." + std::to_string(core::kMaxModelLevel));
}

pipeline::Config load_config(const std::optional<std::filesystem::path>& config_file, int model_level) {
  pipeline::Config config = config_file ? pipeline::load_config_file(*config_file) : pipeline::Config{};
  config.pose.model_level = model_level;
  const std::vector<std::string> errors = config.validate();
  if (!errors.empty()) throw core::InputError(errors.front());
  return config;
}

void add_process_size_option(CLI::App* command, std::string& text) {
  command->add_option("--process-size", text,
                      "Process at WxH (for example 640x360): the camera's images are resampled to it (MJPEG "
                      "recordings decoded at 1/2, 1/4 or 1/8 scale where that is the size); results stay in the "
                      "camera's pixels");
}

void apply_process_size(const std::string& text, pipeline::Config& config) {
  if (text.empty()) return;
  const std::size_t x = text.find('x');
  int width = 0, height = 0;
  std::size_t used_w = 0, used_h = 0;
  try {
    if (x != std::string::npos) {
      width = std::stoi(text.substr(0, x), &used_w);
      height = std::stoi(text.substr(x + 1), &used_h);
    }
  } catch (const std::exception&) {
    used_w = 0;
  }
  if (x == std::string::npos || used_w != x || used_h != text.size() - x - 1 || width <= 0 || height <= 0) {
    throw core::InputError("--process-size must be WxH with positive integers, got \"" + text + "\"");
  }
  config.stereo.process_width = width;
  config.stereo.process_height = height;
  const std::vector<std::string> errors = config.validate();
  if (!errors.empty()) throw core::InputError("--process-size: " + errors.front());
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
