// A person standing still leaves no frame difference (report 2.2.1): the segmenter's people detector finds them
// (segment/still_person_detector.h) on every frame, the first included, and keeps finding them past the memory
// of a mover who stopped. Runs the whole pipeline on a rendered stand-wave recording's
// first second, before the arm rises.
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "pipeline/frame_pipeline.h"
#include "synth/synth.h"

namespace smc::pipeline {
namespace {

constexpr int kStillFrames = 28;  // 0.93 s at 30 fps: the arm starts rising at 1 s

struct StillRun {
  int frames_with_person = 0;
  double max_head_error_px = 0;
};

StillRun run_still_person(const Config& config) {
  synth::SynthOptions options;
  options.scenario = "stand-wave";
  options.seed = 11;
  synth::SyntheticSource source(options);
  FramePipeline pipeline(config, source.calibration());
  StillRun run;
  std::vector<cv::Point2d> true_heads;
  std::vector<core::FrameResult> results;
  for (int i = 0; i < kStillFrames; ++i) {
    const core::StereoFrame frame = source.render(i);
    true_heads.push_back(source.ground_truth()[core::Keypoint::kHead].pixel);
    for (core::FrameResult& result : pipeline.process(frame)) results.push_back(std::move(result));
  }
  if (std::optional<core::FrameResult> held = pipeline.flush()) results.push_back(std::move(*held));
  EXPECT_EQ(static_cast<int>(results.size()), kStillFrames);
  for (const core::FrameResult& result : results) {
    if (result.people.empty()) continue;
    ++run.frames_with_person;
    const core::KeypointEstimate& head = result.people.front().skeleton[core::Keypoint::kHead];
    if (!head.found) continue;
    const double error_px = cv::norm(head.pixel - true_heads.at(static_cast<std::size_t>(result.index)));
    run.max_head_error_px = std::max(run.max_head_error_px, error_px);
  }
  return run;
}

// The first frame is segmented once the second shows the difference: the detector runs there too.
TEST(StillPerson, IsFoundOnEveryFrame) {
  const StillRun run = run_still_person(Config{});
  EXPECT_EQ(run.frames_with_person, kStillFrames);
  EXPECT_LT(run.max_head_error_px, 6.0);
}

TEST(StillPerson, IsNotFoundWithoutTheDetector) {
  Config config;
  config.segment.detect_still_people = false;
  EXPECT_EQ(run_still_person(config).frames_with_person, 0);
}

TEST(StillPerson, IsFoundAgainWhenTheMemoryOfThemRunsOut) {
  Config config;
  config.segment.memory_frames = 5;
  config.segment.still_person_interval_frames = 3;
  const StillRun run = run_still_person(config);
  EXPECT_EQ(run.frames_with_person, kStillFrames);
  EXPECT_LT(run.max_head_error_px, 6.0);
}

}  // namespace
}  // namespace smc::pipeline
