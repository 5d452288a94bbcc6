// The double frame difference (report eq. 2.8) shows the first frame's mover only once the second frame
// arrives: FramePipeline holds the first frame after a reset and returns it, segmented, with the second.
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "pipeline/frame_pipeline.h"
#include "synth/synth.h"

namespace smc::pipeline {
namespace {

synth::SyntheticSource walker() {
  synth::SynthOptions options;
  options.scenario = "walk-toward";
  options.seed = 5;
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
