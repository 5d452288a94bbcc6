// The people detector that finds a person standing still (segment/still_person_detector.h), on a rendered
// synthetic frame and on images that hold nobody.
#include "segment/still_person_detector.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "synth/synth.h"

namespace smc::segment {
namespace {

constexpr double kMinScore = 0.5;  // SegmentOptions' default

struct RenderedPerson {
  cv::Mat gray;  // the left image as captured
  cv::Point2d head, left_foot, right_foot;
};

// A person standing facing the camera (stand-wave before the arm rises), 3.5 m away at 320x240.
RenderedPerson standing_person(int seed) {
  synth::SynthOptions options;
  options.scenario = "stand-wave";
  options.seed = static_cast<std::uint64_t>(seed);
  synth::SyntheticSource source(options);
  const core::StereoFrame frame = source.render(0);
  RenderedPerson person;
  cv::cvtColor(frame.left, person.gray, cv::COLOR_BGR2GRAY);
  const capture::GroundTruthRow& truth = source.ground_truth();
  person.head = truth[core::Keypoint::kHead].pixel;
  person.left_foot = truth[core::Keypoint::kFootLeft].pixel;
  person.right_foot = truth[core::Keypoint::kFootRight].pixel;
  return person;
}

// The box holds the point, give or take the few pixels between the captured and the rectified image.
bool holds(const cv::Rect& box, const cv::Point2d& p) {
  constexpr int kSlackPx = 3;
  const cv::Rect grown(box.x - kSlackPx, box.y - kSlackPx, box.width + 2 * kSlackPx, box.height + 2 * kSlackPx);
  return grown.contains(cv::Point(static_cast<int>(p.x), static_cast<int>(p.y)));
}

TEST(StillPersonDetector, FindsAPersonStandingInARenderedRoom) {
  for (const int seed : {7, 8, 9}) {
    const RenderedPerson person = standing_person(seed);
    StillPersonDetector detector(kMinScore);
    const std::optional<PersonDetection> found = detector.detect(person.gray);
    ASSERT_TRUE(found) << "seed " << seed;
    EXPECT_GE(found->score, kMinScore);
    EXPECT_TRUE(holds(found->box, person.head)) << "seed " << seed << " box " << found->box;
    EXPECT_TRUE(holds(found->box, person.left_foot)) << "seed " << seed << " box " << found->box;
    EXPECT_TRUE(holds(found->box, person.right_foot)) << "seed " << seed << " box " << found->box;
    // The core, where the segmenter reads the person's disparity, lies on the body: between head and feet.
    const cv::Rect core = person_core(found->box);
    EXPECT_GT(core.y, found->box.y);
    EXPECT_LT(core.x + core.width / 2.0, std::max(person.left_foot.x, person.right_foot.x) + 10);
    EXPECT_GT(core.x + core.width / 2.0, std::min(person.left_foot.x, person.right_foot.x) - 10);
  }
}

TEST(StillPersonDetector, FindsNobodyInNoiseOrInAPlainImage) {
  StillPersonDetector detector(kMinScore);
  cv::Mat noise(240, 320, CV_8UC1);
  cv::RNG rng(3);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  EXPECT_FALSE(detector.detect(noise));
  EXPECT_FALSE(detector.detect(cv::Mat(240, 320, CV_8UC1, cv::Scalar(128))));
}

TEST(StillPersonDetector, AnImageSmallerThanItsWindowHoldsNobody) {
  StillPersonDetector detector(kMinScore);
  EXPECT_FALSE(detector.detect(cv::Mat(100, 60, CV_8UC1, cv::Scalar(128))));
  EXPECT_FALSE(detector.detect(cv::Mat()));
}

TEST(StillPersonDetector, ALargeImageIsSearchedSmallerAndAnsweredInItsOwnPixels) {
  const RenderedPerson person = standing_person(7);
  cv::Mat large;
  cv::resize(person.gray, large, cv::Size(), 3.0, 3.0, cv::INTER_LINEAR);  // 960x720, searched at 640x480
  StillPersonDetector detector(kMinScore);
  const std::optional<PersonDetection> found = detector.detect(large);
  ASSERT_TRUE(found);
  EXPECT_TRUE(holds(found->box, person.head * 3.0)) << found->box;
  EXPECT_TRUE(holds(found->box, person.left_foot * 3.0)) << found->box;
  EXPECT_LE(found->box.br().x, large.cols + 20);
  EXPECT_LE(found->box.br().y, large.rows + 20);
}

TEST(StillPersonDetector, ThePersonFillsTheMiddleOfTheWindow) {
  EXPECT_EQ(person_core(cv::Rect(10, 20, 64, 128)), cv::Rect(26, 36, 32, 96));
}

}  // namespace
}  // namespace smc::segment
