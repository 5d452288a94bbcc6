// `stereomocap evaluate RECORDING... [--json] [--model auto|1..6] [--config FILE] [--process-size WxH]`: the
// pipeline against each recording's groundtruth.csv, in the layout of the report's Table 4.1, headed by the
// scenario named in recording.json. Given several recordings it adds one summary row per scenario (the
// recordings of a scenario pooled, e.g. several seeds) and per recording; --json then prints
// {"recordings": [...], "scenarios": [...]} instead of the single report.
#include <iostream>

#include "app/verbs.h"
#include "eval/evaluator.h"

namespace smc::app {
namespace {

struct EvaluateArgs {
  std::vector<std::filesystem::path> recordings;
  std::optional<std::filesystem::path> config;
  std::string process_size;  // --process-size WxH
  std::string model = "auto";
  bool json = false;
};

nlohmann::json reports_json(const std::vector<eval::EvaluationReport>& reports) {
  nlohmann::json list = nlohmann::json::array();
  for (const eval::EvaluationReport& report : reports) list.push_back(report.to_json());
  return list;
}

int run_evaluate(const EvaluateArgs& args) {
  pipeline::Config config = load_config(args.config, parse_model_level(args.model));
  apply_process_size(args.process_size, config);
  std::vector<eval::EvaluationReport> reports;
  for (const std::filesystem::path& recording : args.recordings) {
    reports.push_back(eval::evaluate_recording(recording, config));
  }
  if (reports.size() == 1) {
    std::cout << (args.json ? reports.front().to_json().dump(2) + "\n" : reports.front().to_table());
    return 0;
  }
  const std::vector<eval::EvaluationReport> scenarios = eval::pool_by_scenario(reports);
  if (args.json) {
    const nlohmann::json all = {{"recordings", reports_json(reports)}, {"scenarios", reports_json(scenarios)}};
    std::cout << all.dump(2) << "\n";
    return 0;
  }
  for (const eval::EvaluationReport& report : reports) std::cout << report.to_table() << "\n";
  std::cout << "Per recording\n"
            << eval::summary_table(reports) << "\nPer scenario\n"
            << eval::summary_table(scenarios);
  std::cout << "\nPer scenario, by distance\n";
  for (const eval::EvaluationReport& scenario : scenarios) {
    const std::string by_depth = scenario.depth_table();
    if (!by_depth.empty()) std::cout << scenario.scenario << ": " << by_depth;
  }
  return 0;
}

}  // namespace

Verb add_evaluate_verb(CLI::App& app) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* command = app.add_subcommand("evaluate", "Compare the pipeline with recordings' ground truth");
  command->add_option("recording", args->recordings, "Recording folders with groundtruth.csv (one or more)")
      ->required();
  command->add_flag("--json", args->json, "Print JSON");
  command->add_option("--model", args->model, "Model level: auto or 1..6")->check(model_level_validator());
  command->add_option("--config", args->config, "JSON configuration file")->check(CLI::ExistingFile);
  add_process_size_option(command, args->process_size);
  return {command, [args] { return run_evaluate(*args); }};
}

}  // namespace smc::app
