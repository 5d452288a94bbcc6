// `stereomocap synth --scenario NAME [--seed N] [--frames N] [--size WxH] [--distance M] [--speed MPS] --out DIR`
// and `stereomocap synth --list`: renders a stereo recording with exact ground truth.
#include <iostream>
#include <regex>

#include "app/verbs.h"
#include "core/check.h"
#include "synth/synth.h"

namespace smc::app {
namespace {

struct SynthArgs {
  synth::SynthOptions options;
  std::string size = "320x240";
  std::optional<std::filesystem::path> out;
  bool list = false;
};

cv::Size parse_size(const std::string& text) {
  static const std::regex kSize(R"((\d{1,5})x(\d{1,5}))");
  std::smatch match;
  if (!std::regex_match(text, match, kSize)) throw core::InputError("--size must be WxH, got \"" + text + "\"");
  return {std::stoi(match[1]), std::stoi(match[2])};
}

int run_synth(SynthArgs& args) {
  if (args.list) {
    for (const synth::ScenarioInfo& scenario : synth::list_scenarios()) {
      std::cout << scenario.name << std::string(scenario.name.size() < 18 ? 18 - scenario.name.size() : 1, ' ')
                << scenario.description << "\n";
    }
    return 0;
  }
  if (!args.out) throw core::InputError("--out is required (the recording folder to write)");
  args.options.size = parse_size(args.size);
  const std::vector<std::string> errors = args.options.validate();
  if (!errors.empty()) throw core::InputError(errors.front());
  const synth::SynthSummary summary = synth::generate_recording(args.options, *args.out);
  std::cout << "wrote " << args.out->string() << ": " << summary.scenario << ", " << summary.frames << " frames ("
            << summary.duration_s << " s) at " << args.options.size.width << "x" << args.options.size.height
            << " per eye, seed " << args.options.seed << "\n";
  return 0;
}

}  // namespace

Verb add_synth_verb(CLI::App& app) {
  auto args = std::make_shared<SynthArgs>();
  CLI::App* command = app.add_subcommand("synth", "Render a synthetic stereo recording with ground truth");
  command->add_flag("--list", args->list, "List the scenarios");
  command->add_option("--scenario", args->options.scenario, "Scenario name (see --list)")->capture_default_str();
  command->add_option("--seed", args->options.seed, "Seed: clothing, body, background and noise")
      ->capture_default_str();
  command->add_option("--frames", args->options.frames, "Number of frames (0: the scenario's natural length)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command->add_option("--size", args->size, "Image size of one eye, WxH")->capture_default_str();
  command->add_option("--distance", args->options.distance_m, "Distance of the person from the camera, m")
      ->capture_default_str();
  command->add_option("--speed", args->options.speed_mps, "Walking speed, m/s")->capture_default_str();
  command->add_option("--out", args->out, "Recording folder to write");
  return {command, [args] { return run_synth(*args); }};
}

}  // namespace smc::app
