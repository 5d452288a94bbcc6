// `stereomocap bench RECORDING [--json] [--frames N] [--process-size WxH] [--config FILE]` (issue 7): per-stage
// median milliseconds and the frames per second of the whole pipeline on one core and on all cores; floor_ms,
// the cost per frame of the report's design before any segmentation or pose (decoding, rectifying both images
// and full-frame StereoBM with the same parameters), measured in the same single-threaded pass on the same
// frames, so that the ratio of the two holds under any machine load; the latency of a frame (decoding started
// to result) with all cores; and the resident memory. Speed is measured here, not in tests.
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <thread>

#include "app/verbs.h"
#include "capture/recording_format.h"
#include "capture/recording_source.h"
#include "core/opencv_threads.h"
#include "pipeline/frame_pipeline.h"
#include "pipeline/offline_runner.h"
#include "stereo/calibration.h"
#include "stereo/matcher.h"
#include "stereo/rectification.h"

namespace smc::app {
namespace {

using Clock = std::chrono::steady_clock;

struct BenchArgs {
  std::filesystem::path recording;
  std::optional<std::filesystem::path> config;
  std::string process_size;
  bool json = false;
  std::int64_t frames = 0;
};

double ms_since(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

double mean(const std::vector<double>& values) {
  return values.empty() ? 0.0 : std::accumulate(values.begin(), values.end(), 0.0) / values.size();
}

double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(rank, values.size() - 1)];
}

// Resident set size of this process, from /proc/self/status (0 where there is none).
double resident_mb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      double kb = 0;
      status >> kb;
      return kb / 1024.0;
    }
    status.ignore(1 << 12, '\n');
  }
  return 0.0;
}

struct StageSamples {
  std::vector<double> decode, rectify, motion, regions, stereo, segment, pose, metrics, total, stereo_fraction;

  void add(const pipeline::StageTimes& t, double decode_ms, double total_ms) {
    decode.push_back(decode_ms + t.grey_ms);
    rectify.push_back(t.rectify_ms);
    motion.push_back(t.motion_ms);
    regions.push_back(t.regions_ms);
    stereo.push_back(t.stereo_ms);
    segment.push_back(t.segment_ms);
    pose.push_back(t.pose_ms);
    metrics.push_back(t.metrics_ms);
    total.push_back(total_ms);
    stereo_fraction.push_back(t.stereo_fraction);
  }
  nlohmann::ordered_json medians() const {
    return {{"decode", median(decode)},   {"rectify", median(rectify)}, {"motion", median(motion)},
            {"regions", median(regions)}, {"stereo", median(stereo)},   {"segment", median(segment)},
            {"pose", median(pose)},       {"metrics", median(metrics)}, {"total", median(total)}};
  }
};

// The report's design on the same frame: rectify both eyes and match the full frame (decoding is shared).
class FloorDesign {
 public:
  FloorDesign(const stereo::StereoCalibration& calibration, cv::Size size, const stereo::StereoOptions& options)
      : rectifier_(calibration, size), matcher_(options) {}
  double run_ms(const core::StereoFrame& frame) {
    const auto start = Clock::now();
    const cv::Mat left = grey_of(frame.left, left_grey_), right = grey_of(frame.right, right_grey_);
    rectifier_.rectify(resized(left, left_sized_), resized(right, right_sized_), left_rect_, right_rect_);
    matcher_.compute(left_rect_, right_rect_, disparity16_);
    return ms_since(start);
  }

 private:
  static cv::Mat grey_of(const cv::Mat& image, cv::Mat& buffer) {
    if (image.channels() == 1) return image;
    cv::cvtColor(image, buffer, cv::COLOR_BGR2GRAY);
    return buffer;
  }
  cv::Mat resized(const cv::Mat& image, cv::Mat& buffer) const {
    if (image.size() == rectifier_.geometry().image_size) return image;
    cv::resize(image, buffer, rectifier_.geometry().image_size, 0, 0, cv::INTER_AREA);
    return buffer;
  }
  stereo::Rectifier rectifier_;
  stereo::Matcher matcher_;
  cv::Mat left_grey_, right_grey_, left_sized_, right_sized_, left_rect_, right_rect_, disparity16_;
};

struct SinglePass {
  StageSamples samples;
  std::vector<double> pipeline_ms, floor_ms;
};

// One core: each frame is decoded once, then run through the pipeline and through the floor design.
SinglePass run_single(const BenchArgs& args, const pipeline::Config& config) {
  const core::OpenCvThreads single_thread(1);
  capture::RecordingSource source(args.recording, {capture::DecodeMode::kGray, false, config.stereo.process_size()});
  const stereo::StereoCalibration calibration =
      stereo::load_calibration(capture::RecordingPaths{args.recording}.calibration());
  pipeline::FramePipeline pipeline(config, calibration);
  FloorDesign floor(calibration, pipeline.geometry().image_size, pipeline.config().stereo);  // same range
  SinglePass pass;
  while (args.frames <= 0 || static_cast<std::int64_t>(pass.pipeline_ms.size()) < args.frames) {
    const auto decode_start = Clock::now();
    std::optional<core::StereoFrame> frame = source.next();
    if (!frame) break;
    const double decode_ms = ms_since(decode_start);
    const auto start = Clock::now();
    pipeline.process(*frame);
    const double total_ms = decode_ms + ms_since(start);
    pass.samples.add(pipeline.last_times(), decode_ms, total_ms);
    pass.pipeline_ms.push_back(total_ms);
    pass.floor_ms.push_back(decode_ms + floor.run_ms(*frame));
  }
  return pass;
}

std::string size_text(cv::Size size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

int run_bench(const BenchArgs& args) {
  pipeline::Config config = load_config(args.config, 0);
  apply_process_size(args.process_size, config);
  const capture::RecordingInfo info = capture::load_recording_info(args.recording);
  const cv::Size processed = config.stereo.process_size().area() > 0 ? config.stereo.process_size() : info.eye_size;

  const SinglePass single = run_single(args, config);
  pipeline::OfflineOptions all{0, args.frames, 1};  // one decoded frame waiting: latency stays near a frame
  const pipeline::OfflineStats all_stats =
      pipeline::process_recording(args.recording, config, all, [](const auto&, const auto&, double) {});

  // Medians per frame: on a shared machine a preempted frame inflates a mean; fps_single is the mean rate.
  const double pipeline_mean = mean(single.pipeline_ms);
  const double pipeline_median = median(single.pipeline_ms), floor_median = median(single.floor_ms);
  nlohmann::ordered_json report = {
      {"size", size_text(processed)},
      {"camera_size", size_text(info.eye_size)},
      {"frames", static_cast<std::int64_t>(single.pipeline_ms.size())},
      {"cores", std::thread::hardware_concurrency()},
      {"fps_single", pipeline_mean > 0 ? 1000.0 / pipeline_mean : 0.0},
      {"fps_all", all_stats.fps()},
      {"stages_ms", single.samples.medians()},
      {"pipeline_ms", pipeline_median},
      {"floor_ms", floor_median},
      {"ratio_to_floor", floor_median > 0 ? pipeline_median / floor_median : 0.0},
      {"stereo_fraction", median(single.samples.stereo_fraction)},
      {"latency_ms",
       {{"p50", percentile(all_stats.latency_ms, 0.50)}, {"p99", percentile(all_stats.latency_ms, 0.99)}}},
      {"rss_mb", resident_mb()}};
  if (args.json) {
    std::cout << report.dump(2) << "\n";
    return 0;
  }
  std::cout << "bench " << args.recording.string() << ": " << report["size"].get<std::string>() << " (camera "
            << report["camera_size"].get<std::string>() << "), " << report["frames"] << " frames\n";
  for (const auto& [stage, ms] : report["stages_ms"].items()) {
    std::cout << "  " << stage << std::string(10 - std::min<std::size_t>(10, stage.size()), ' ') << ms.get<double>()
              << " ms (median, one core)\n";
  }
  std::cout << "  pipeline   " << pipeline_median << " ms/frame (median, one core, decoding included)\n"
            << "  floor      " << floor_median << " ms/frame: decode + rectify + full-frame StereoBM (ratio "
            << report["ratio_to_floor"].get<double>() << ")\n"
            << "  stereo on  " << 100.0 * report["stereo_fraction"].get<double>() << " % of the image (median)\n"
            << "  one core:  " << report["fps_single"].get<double>() << " frames/s\n"
            << "  all cores: " << all_stats.fps() << " frames/s (" << std::thread::hardware_concurrency()
            << " cores), latency p50 " << report["latency_ms"]["p50"].get<double>() << " ms, p99 "
            << report["latency_ms"]["p99"].get<double>() << " ms\n"
            << "  memory:    " << report["rss_mb"].get<double>() << " MB resident\n";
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
  add_process_size_option(command, args->process_size);
  return {command, [args] { return run_bench(*args); }};
}

}  // namespace smc::app
