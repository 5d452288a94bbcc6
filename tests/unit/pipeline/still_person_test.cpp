// A person standing still leaves no frame difference (report 2.2.1): the segmenter's people detector finds them
// (segment/still_person_detector.h), from the first frame the difference could show motion, and keeps finding
// them past the memory of a mover who stopped. Runs the whole pipeline on a rendered stand-wave recording's
// first second, before the arm rises.
#include <gtest/gtest.h>

#include <vector>

#include "pipeline/frame_pipeline.h"
#include "synth/synth.h"

namespace smc::pipeline {
namespace {

constexpr int kStillFrames = 28;  // 0.93 s at 30 fps: the arm starts rising at 1 s
constexpr int kFirstFrameWithDifference = 1;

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
  for (int i = 0; i < kStillFrames; ++i) {
    const core::StereoFrame frame = source.render(i);
    const core::FrameResult result = pipeline.process(frame);
    if (i < kFirstFrameWithDifference || result.people.empty()) continue;
    ++run.frames_with_person;
    const core::KeypointEstimate& head = result.people.front().skeleton[core::Keypoint::kHead];
    if (!head.found) continue;
    const double error_px = cv::norm(head.pixel - source.ground_truth()[core::Keypoint::kHead].pixel);
    run.max_head_error_px = std::max(run.max_head_error_px, error_px);
  }
  return run;
}

TEST(StillPerson, IsFoundOnEveryFrameOnceTheDifferenceCouldShowMotion) {
  const StillRun run = run_still_person(Config{});
  EXPECT_EQ(run.frames_with_person, kStillFrames - kFirstFrameWithDifference);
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
  EXPECT_EQ(run.frames_with_person, kStillFrames - kFirstFrameWithDifference);
  EXPECT_LT(run.max_head_error_px, 6.0);
}

}  // namespace
}  // namespace smc::pipeline
