// The double frame difference (report eq. 2.8) shows the first frame's mover only once the second frame
// arrives: FramePipeline holds the first frame after a reset and returns it, segmented, with the second.
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/frame_pipeline.h"
#include "synth/synth.h"

namespace smc::pipeline {
namespace {

synth::SyntheticSource walker(const std::string& scenario = "walk-toward", std::uint64_t seed = 5) {
  synth::SynthOptions options;
  options.scenario = scenario;
  options.seed = seed;
  return synth::SyntheticSource(options);
}

TEST(FirstFrame, ComesWithTheSecondAndHoldsTheMover) {
  synth::SyntheticSource source = walker();
  FramePipeline pipeline(Config{}, source.calibration());
  const core::StereoFrame first = source.render(0);
  const cv::Point2d true_waist = source.ground_truth()[core::Keypoint::kWaist].pixel;
  EXPECT_TRUE(pipeline.process(first).empty());

  const std::vector<core::FrameResult> results = pipeline.process(source.render(1));
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].index, 0);
  EXPECT_EQ(results[1].index, 1);
  EXPECT_DOUBLE_EQ(results[0].time_s, first.time_s);
  ASSERT_EQ(results[0].people.size(), 1u);
  const core::KeypointEstimate& waist = results[0].people.front().skeleton[core::Keypoint::kWaist];
  ASSERT_TRUE(waist.found);
  ASSERT_EQ(results[1].people.size(), 1u);
  const core::KeypointEstimate& second_waist = results[1].people.front().skeleton[core::Keypoint::kWaist];
  ASSERT_TRUE(second_waist.found);
  // As well placed as on the second frame, whose segmentation had the difference in time.
  const double first_error_px = cv::norm(waist.pixel - true_waist);
  EXPECT_LT(first_error_px, 2.0);
  EXPECT_LT(first_error_px, cv::norm(second_waist.pixel - source.ground_truth()[core::Keypoint::kWaist].pixel) + 1.0);

  // From then on one result per frame, and nothing is held at the end.
  EXPECT_EQ(pipeline.process(source.render(2)).size(), 1u);
  EXPECT_FALSE(pipeline.flush().has_value());
}

// On this shadow seed the floor's first fit over the whole lower image falls short of its inlier share; a fit
// without the motion's box removes the floor from the first silhouette, which is then no larger than the next.
TEST(FirstFrame, HasItsFloorRemovedWhereTheWholeImageFitFails) {
  synth::SyntheticSource source = walker("shadow", 44);
  FramePipeline pipeline(Config{}, source.calibration());
  EXPECT_TRUE(pipeline.process(source.render(0)).empty());
  const cv::Point2d first_true_waist = source.ground_truth()[core::Keypoint::kWaist].pixel;
  const std::vector<core::FrameResult> results = pipeline.process(source.render(1));
  const cv::Point2d second_true_waist = source.ground_truth()[core::Keypoint::kWaist].pixel;
  ASSERT_EQ(results.size(), 2u);
  ASSERT_EQ(results[0].people.size(), 1u);
  ASSERT_EQ(results[1].people.size(), 1u);
  EXPECT_LT(results[0].people.front().mask_area_px, 1.2 * results[1].people.front().mask_area_px);
  const core::KeypointEstimate& first = results[0].people.front().skeleton[core::Keypoint::kWaist];
  const core::KeypointEstimate& second = results[1].people.front().skeleton[core::Keypoint::kWaist];
  ASSERT_TRUE(first.found && second.found);
  EXPECT_LT(cv::norm(first.pixel - first_true_waist), cv::norm(second.pixel - second_true_waist) + 1.5);
}

TEST(FirstFrame, IsFlushedEmptyWhenNoSecondFrameCame) {
  synth::SyntheticSource source = walker();
  FramePipeline pipeline(Config{}, source.calibration());
  EXPECT_TRUE(pipeline.process(source.render(0)).empty());
  const std::optional<core::FrameResult> held = pipeline.flush();
  ASSERT_TRUE(held.has_value());
  EXPECT_EQ(held->index, 0);
  EXPECT_TRUE(held->people.empty());
  EXPECT_FALSE(pipeline.flush().has_value());
}

TEST(FirstFrame, IsHeldAgainAfterAReset) {
  synth::SyntheticSource source = walker();
  FramePipeline pipeline(Config{}, source.calibration());
  EXPECT_TRUE(pipeline.process(source.render(0)).empty());
  pipeline.reset();  // the held frame is dropped with everything else
  EXPECT_FALSE(pipeline.flush().has_value());
  EXPECT_TRUE(pipeline.process(source.render(10)).empty());
  const std::vector<core::FrameResult> results = pipeline.process(source.render(11));
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].index, 10);
  EXPECT_FALSE(results[0].people.empty());
}

}  // namespace
}  // namespace smc::pipeline
