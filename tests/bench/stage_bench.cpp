// Benchmarks of each stage of the per-frame pipeline (issue 7) on the bundled recording (320x240), plus the
// whole pipeline and the floor design (rectify both eyes + full-frame StereoBM): decoding (TurboJPEG, full and
// half scale), rectification, full-frame and region stereo, region planning, segmentation, the whole frame with
// and without region-of-interest stereo, overlay drawing and JPEG encoding. Run single-threaded (OpenCV's pool
// set to 1) so that the figures compare across machines of different core counts.
// Usage: stage_bench [--benchmark_filter=REGEX] [--benchmark_min_time=S]
#include <benchmark/benchmark.h>
#include <opencv2/core/utility.hpp>

#include <vector>

#include "capture/recording_format.h"
#include "capture/recording_source.h"
#include "pipeline/frame_pipeline.h"
#include "pipeline/stereo_regions.h"
#include "preview/render.h"
#include "stereo/calibration.h"
#include "stereo/matcher.h"
#include "stereo/rectification.h"

namespace {

using namespace smc;

constexpr int kFrames = 90;

// The recording's first frames, decoded once, with their calibration and JPEG packets.
struct Recording {
  std::vector<core::StereoFrame> frames;
  std::vector<std::vector<unsigned char>> packets;
  stereo::StereoCalibration calibration;

  Recording() {
    capture::RecordingSource source(SMC_BENCH_RECORDING, {capture::DecodeMode::kGray, false, {}});
    calibration = stereo::load_calibration(capture::RecordingPaths{SMC_BENCH_RECORDING}.calibration());
    std::vector<unsigned char> jpeg;
    std::int64_t index = 0;
    double time_s = 0;
    while (static_cast<int>(frames.size()) < kFrames && source.next_packet(jpeg, index, time_s)) {
      core::StereoFrame frame = source.decode(jpeg, index, time_s);
      frame.left = frame.left.clone();  // own buffers: the source's pool is reused
      frame.right = frame.right.clone();
      frames.push_back(std::move(frame));
      packets.push_back(jpeg);
    }
  }
};

const Recording& recording() {
  static const Recording loaded;  // read-only after construction
  return loaded;
}

struct SingleThread {
  SingleThread() { cv::setNumThreads(1); }
};

void BM_DecodeJpeg(benchmark::State& state) {
  const SingleThread single;
  const Recording& r = recording();
  const cv::Size eye = r.frames.front().left.size();
  const int denominator = static_cast<int>(state.range(0));
  capture::RecordingSource source(
      SMC_BENCH_RECORDING, {capture::DecodeMode::kGray, false, {eye.width / denominator, eye.height / denominator}});
  std::size_t i = 0;
  for (auto _ : state) {
    core::StereoFrame frame = source.decode(r.packets[i++ % r.packets.size()], 0, 0.0);
    benchmark::DoNotOptimize(frame.left.data);
  }
}
BENCHMARK(BM_DecodeJpeg)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

void BM_RectifyBoth(benchmark::State& state) {
  const SingleThread single;
  const Recording& r = recording();
  const stereo::Rectifier rectifier(r.calibration);
  cv::Mat left, right;
  std::size_t i = 0;
  for (auto _ : state) {
    const core::StereoFrame& f = r.frames[i++ % r.frames.size()];
    rectifier.rectify(f.left, f.right, left, right);
    benchmark::DoNotOptimize(left.data);
  }
}
BENCHMARK(BM_RectifyBoth)->Unit(benchmark::kMicrosecond);

// Rectified pairs of the recording, for the stereo benchmarks.
struct Rectified {
  std::vector<cv::Mat> left, right;
  explicit Rectified(const Recording& r) {
    const stereo::Rectifier rectifier(r.calibration);
    for (const core::StereoFrame& f : r.frames) {
      left.emplace_back();
      right.emplace_back();
      rectifier.rectify(f.left, f.right, left.back(), right.back());
    }
  }
};

void BM_StereoFullFrame(benchmark::State& state) {
  const SingleThread single;
  const Rectified pairs(recording());
  stereo::Matcher matcher(pipeline::Config{}.stereo);
  cv::Mat disparity;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % pairs.left.size();
    matcher.compute(pairs.left[k], pairs.right[k], disparity);
    benchmark::DoNotOptimize(disparity.data);
  }
}
BENCHMARK(BM_StereoFullFrame)->Unit(benchmark::kMicrosecond);

// A person-sized region: a quarter of the width, the full height.
void BM_StereoRegion(benchmark::State& state) {
  const SingleThread single;
  const Rectified pairs(recording());
  stereo::Matcher matcher(pipeline::Config{}.stereo);
  const cv::Size size = pairs.left.front().size();
  const cv::Rect region(size.width / 2 - size.width / 8, 0, size.width / 4, size.height);
  cv::Mat disparity(size, CV_16SC1, cv::Scalar(matcher.invalid_value()));
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % pairs.left.size();
    matcher.compute_region(pairs.left[k], pairs.right[k], region, disparity);
    benchmark::DoNotOptimize(disparity.data);
  }
}
BENCHMARK(BM_StereoRegion)->Unit(benchmark::kMicrosecond);

// The frame's double difference, which the region planner and the segmentation share.
void BM_FrameDifference(benchmark::State& state) {
  const SingleThread single;
  const Rectified pairs(recording());
  segment::DoubleFrameDifference motion(pipeline::Config{}.segment.difference_threshold);
  std::size_t i = 0;
  for (auto _ : state) {
    motion.push(pairs.left[i++ % pairs.left.size()]);
    benchmark::DoNotOptimize(motion.motion().data);
  }
}
BENCHMARK(BM_FrameDifference)->Unit(benchmark::kMicrosecond);

void BM_PlanRegions(benchmark::State& state) {
  const SingleThread single;
  const Rectified pairs(recording());
  const pipeline::Config config;
  pipeline::StereoRegionPlanner planner(config.segment, config.stereo);
  segment::DoubleFrameDifference motion(config.segment.difference_threshold);
  std::size_t i = 0;
  for (auto _ : state) {
    state.PauseTiming();  // the motion is BM_FrameDifference's; the planner only reads it
    motion.push(pairs.left[i++ % pairs.left.size()]);
    state.ResumeTiming();
    const std::vector<cv::Rect>& regions = planner.plan(motion, pairs.left.front().size(), cv::Rect());
    benchmark::DoNotOptimize(regions.data());
  }
}
BENCHMARK(BM_PlanRegions)->Unit(benchmark::kMicrosecond);

// The whole per-frame pipeline; range(0) = 1 with region-of-interest stereo, 0 full-frame (the report's design).
void BM_PipelineFrame(benchmark::State& state) {
  const SingleThread single;
  const Recording& r = recording();
  pipeline::Config config;
  config.stereo.region_of_interest = state.range(0) != 0;
  pipeline::FramePipeline pipeline(config, r.calibration);
  std::size_t i = 0;
  double stereo_fraction = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % r.frames.size();
    if (k == 0) pipeline.reset();  // the sequence starts again: no jump counted as motion
    std::vector<core::FrameResult> results = pipeline.process(r.frames[k]);
    benchmark::DoNotOptimize(results.data());
    stereo_fraction += pipeline.last_times().stereo_fraction;
  }
  state.counters["stereo_fraction"] = stereo_fraction / static_cast<double>(std::max<std::size_t>(i, 1));
}
BENCHMARK(BM_PipelineFrame)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

// The stages after stereo, timed by the pipeline itself over a whole pass: segmentation, pose and metrics.
void BM_SegmentPoseMetrics(benchmark::State& state) {
  const SingleThread single;
  const Recording& r = recording();
  pipeline::FramePipeline pipeline(pipeline::Config{}, r.calibration);
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % r.frames.size();
    if (k == 0) pipeline.reset();
    pipeline.process(r.frames[k]);
    const pipeline::StageTimes& t = pipeline.last_times();
    state.SetIterationTime((t.segment_ms + t.pose_ms + t.metrics_ms) / 1000.0);
  }
}
BENCHMARK(BM_SegmentPoseMetrics)->UseManualTime()->Unit(benchmark::kMicrosecond);

// Preview work for one watcher: the overlay drawn and encoded.
void BM_OverlayJpeg(benchmark::State& state) {
  const SingleThread single;
  const Recording& r = recording();
  pipeline::FramePipeline pipeline(pipeline::Config{}, r.calibration);
  core::FrameResult result;
  for (int k = 0; k < 30; ++k) {
    for (core::FrameResult& completed : pipeline.process(r.frames[static_cast<std::size_t>(k)])) {
      result = std::move(completed);
    }
  }
  const cv::Mat left = pipeline.artifacts().left_grey.clone();
  for (auto _ : state) {
    const std::string jpeg = preview::encode_jpeg(preview::draw_overlay(left, result), 80);
    benchmark::DoNotOptimize(jpeg.data());
  }
}
BENCHMARK(BM_OverlayJpeg)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
