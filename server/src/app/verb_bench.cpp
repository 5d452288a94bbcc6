// `stereomocap bench RECORDING [--json] [--frames N]`: per-stage median milliseconds and the frames per
// second of the whole pipeline, on one core and on all cores. Speed is measured here, not in tests.
#include <algorithm>
#include <iostream>
#include <map>
#include <thread>

#include "app/verbs.h"
#include "capture/recording_format.h"
#include "pipeline/offline_runner.h"

namespace smc::app {
namespace {

struct BenchArgs {
  std::filesystem::path recording;
  std::optional<std::filesystem::path> config;
  bool json = false;
  std::int64_t frames = 0;
};

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

struct StageSamples {
  std::vector<double> decode, rectify, stereo, segment, pose, metrics, total;

  void add(const pipeline::StageTimes& t, double decode_ms) {
    decode.push_back(decode_ms + t.grey_ms);
    rectify.push_back(t.rectify_ms);
    stereo.push_back(t.stereo_ms);
    segment.push_back(t.segment_ms);
    pose.push_back(t.pose_ms);
    metrics.push_back(t.metrics_ms);
    total.push_back(decode_ms + t.total_ms());
  }
  nlohmann::ordered_json medians() const {
    return {{"decode", median(decode)},   {"rectify", median(rectify)}, {"stereo", median(stereo)},
            {"segment", median(segment)}, {"pose", median(pose)},       {"metrics", median(metrics)},
            {"total", median(total)}};
  }
};

int run_bench(const BenchArgs& args) {
  const pipeline::Config config = load_config(args.config, 0);
  const capture::RecordingInfo info = capture::load_recording_info(args.recording);
  StageSamples samples;
  pipeline::OfflineOptions single{1, args.frames};
  const pipeline::OfflineStats single_stats =
      pipeline::process_recording(args.recording, config, single,
                                  [&](const core::FrameResult&, const pipeline::FramePipeline& p, double decode_ms) {
                                    samples.add(p.last_times(), decode_ms);
                                  });
  pipeline::OfflineOptions all{0, args.frames};
  const pipeline::OfflineStats all_stats =
      pipeline::process_recording(args.recording, config, all, [](const auto&, const auto&, double) {});

  nlohmann::ordered_json report = {
      {"size", std::to_string(info.eye_size.width) + "x" + std::to_string(info.eye_size.height)},
      {"frames", single_stats.frames},
      {"cores", std::thread::hardware_concurrency()},
      {"fps_single", single_stats.fps()},
      {"fps_all", all_stats.fps()},
      {"stages_ms", samples.medians()}};
  if (args.json) {
    std::cout << report.dump(2) << "\n";
    return 0;
  }
  std::cout << "bench " << args.recording.string() << ": " << report["size"].get<std::string>() << ", "
            << single_stats.frames << " frames\n";
  for (const auto& [stage, ms] : report["stages_ms"].items()) {
    std::cout << "  " << stage << std::string(10 - stage.size(), ' ') << ms.get<double>() << " ms (median)\n";
  }
  std::cout << "  one core:  " << single_stats.fps() << " frames/s\n"
            << "  all cores: " << all_stats.fps() << " frames/s (" << std::thread::hardware_concurrency()
            << " cores)\n";
  return 0;
}

}  // namespace

Verb add_bench_verb(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* command = app.add_subcommand("bench", "Per-stage times and frames per second of the pipeline");
  command->add_option("recording", args->recording, "Recording folder")->required();
  command->add_flag("--json", args->json, "Print JSON");
  command->add_option("--frames", args->frames, "Process at most this many frames (0: all)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--config", args->config, "JSON configuration file")->check(CLI::ExistingFile);
  return {command, [args] { return run_bench(*args); }};
}

}  // namespace smc::app
