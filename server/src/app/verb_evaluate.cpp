// `stereomocap evaluate RECORDING [--json] [--model auto|1..5] [--config FILE]`: the pipeline against the
// recording's groundtruth.csv, in the layout of the report's Table 4.1.
#include <iostream>

#include "app/verbs.h"
#include "eval/evaluator.h"

namespace smc::app {
namespace {

struct EvaluateArgs {
  std::filesystem::path recording;
  std::optional<std::filesystem::path> config;
  std::string model = "auto";
  bool json = false;
};

int run_evaluate(const EvaluateArgs& args) {
  const pipeline::Config config = load_config(args.config, parse_model_level(args.model));
  const eval::EvaluationReport report = eval::evaluate_recording(args.recording, config);
  if (args.json) {
    std::cout << report.to_json().dump(2) << "\n";
  } else {
    std::cout << report.to_table();
  }
  return 0;
}

}  // namespace

Verb add_evaluate_verb(CLI::App& app) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* command = app.add_subcommand("evaluate", "Compare the pipeline with a recording's ground truth");
  command->add_option("recording", args->recording, "Recording folder with groundtruth.csv")->required();
  command->add_flag("--json", args->json, "Print JSON");
  command->add_option("--model", args->model, "Model level: auto or 1..5")->check(model_level_validator());
  command->add_option("--config", args->config, "JSON configuration file")->check(CLI::ExistingFile);
  return {command, [args] { return run_evaluate(*args); }};
}

}  // namespace smc::app
