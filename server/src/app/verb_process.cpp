// `stereomocap process RECORDING [--csv OUT.csv] [--json OUT.json] [--model auto|1..6] [--config FILE]`
#include <iostream>

#include "app/verbs.h"
#include "core/frame_csv.h"
#include "pipeline/offline_runner.h"
#include "pipeline/run_summary.h"

namespace smc::app {
namespace {

struct ProcessArgs {
  std::filesystem::path recording;
  std::optional<std::filesystem::path> csv, json, config;
  std::string process_size;  // --process-size WxH
  std::string model = "auto";
};

int run_process(const ProcessArgs& args) {
  pipeline::Config config = load_config(args.config, parse_model_level(args.model));
  apply_process_size(args.process_size, config);
  pipeline::RunSummary summary(config.metrics.speed_window_frames);
  std::string csv;
  if (args.csv) csv = core::frame_csv_header() + "\n";
  const pipeline::OfflineStats stats = pipeline::process_recording(
      args.recording, config, {}, [&](const core::FrameResult& frame, const pipeline::FramePipeline&, double) {
        summary.add(frame);
        if (args.csv) core::append_frame_csv_rows(frame, csv);
      });
  if (args.csv) write_text_file(*args.csv, csv);
  nlohmann::json report = summary.to_json();
  report["recording"] = args.recording.string();
  report["fps_processed"] = stats.fps();
  report["wall_s"] = stats.wall_s;
  if (args.json) write_text_file(*args.json, report.dump(2) + "\n");
  std::ostream& out = (args.json && *args.json == "-") || (args.csv && *args.csv == "-") ? std::cerr : std::cout;
  out << "processed " << summary.frames() << " frames of " << args.recording.string() << " at " << stats.fps()
      << " frames/s\n"
      << "  person found in " << summary.frames_with_person()
      << " frames; model levels 0..6: " << report["levels"].dump() << "\n"
      << "  duration " << summary.duration_s() << " s, distance " << summary.distance_m() << " m, walking speed "
      << summary.mean_walking_speed_mps() << " m/s (max " << summary.max_walking_speed_mps()
      << "), 5-frame speed (report 3.5) " << summary.mean_speed_mps() << " m/s (max " << summary.max_speed_mps()
      << ")\n"
      << "  joint depths: " << summary.depth_stats().body_part << " from their body part's interior, "
      << summary.depth_stats().lookups << " per-pixel look-ups (report 3.3), of which "
      << 100.0 * summary.depth_fallback_rate() << " % without a disparity of their own\n";
  return 0;
}

}  // namespace

Verb add_process_verb(CLI::App& app) {
  auto args = std::make_shared<ProcessArgs>();
  CLI::App* command = app.add_subcommand("process", "Run the whole pipeline over a recording as fast as possible");
  command->add_option("recording", args->recording, "Recording folder (DESIGN section 3)")->required();
  command->add_option("--csv", args->csv, "Write the per-frame CSV here ('-' for standard output)");
  command->add_option("--json", args->json, "Write the JSON summary here ('-' for standard output)");
  command->add_option("--model", args->model, "Model level: auto or 1..6")->check(model_level_validator());
  command->add_option("--config", args->config, "JSON configuration file")->check(CLI::ExistingFile);
  add_process_size_option(command, args->process_size);
  return {command, [args] { return run_process(*args); }};
}

}  // namespace smc::app
