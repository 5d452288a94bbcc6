#include "pose/left_right.h"

#include <gtest/gtest.h>

#include "unit/segment/test_geometry.h"

namespace smc::pose {
namespace {

using core::Direction;

// Report 3.4 and 5.3: index 0 is the candidate at smaller image x, index 1 at larger x.
TEST(LeftCandidate, FacingTheCameraTheLeftIsAtLargerX) {
  EXPECT_EQ(left_candidate(Direction::kBackToFront, kUnknownSide), 1);
  EXPECT_EQ(left_candidate(Direction::kStationary, kUnknownSide), 1);
  EXPECT_EQ(left_candidate(Direction::kBackToFront, 0), 1);  // depth plays no part
}

TEST(LeftCandidate, WalkingAwayTheLeftIsAtSmallerX) {
  EXPECT_EQ(left_candidate(Direction::kFrontToBack, kUnknownSide), 0);
  EXPECT_EQ(left_candidate(Direction::kFrontToBack, 1), 0);
}

TEST(LeftCandidate, LeftToRightTheFartherIsTheLeft) {
  EXPECT_EQ(left_candidate(Direction::kLeftToRight, 0), 0);
  EXPECT_EQ(left_candidate(Direction::kLeftToRight, 1), 1);
}

TEST(LeftCandidate, RightToLeftTheFartherIsTheRight) {
  // "walking from right to left, the furthest foot away would be considered the right foot"
  EXPECT_EQ(left_candidate(Direction::kRightToLeft, 0), 1);
  EXPECT_EQ(left_candidate(Direction::kRightToLeft, 1), 0);
}

TEST(LeftCandidate, LateralWithoutDepthFallsBackToFacingTheCamera) {
  EXPECT_EQ(left_candidate(Direction::kLeftToRight, kUnknownSide), 1);
  EXPECT_EQ(left_candidate(Direction::kRightToLeft, kUnknownSide), 1);
}

TEST(FartherCandidate, SmallerDisparityIsFarther) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  cv::Mat d = test::constant_disparity(g.image_size, 8.0);
  d(cv::Rect(0, 0, 160, 240)).setTo(test::to_fixed(7.5));  // the image-left half is farther
  stereo::DepthLookup depth(d, g, stereo::StereoOptions{});
  EXPECT_EQ(farther_candidate(depth, {100, 100}, {220, 100}, 3), 0);
  EXPECT_EQ(farther_candidate(depth, {220, 100}, {100, 100}, 3), 1);
  EXPECT_EQ(farther_candidate(depth, {200, 100}, {220, 100}, 3), kUnknownSide);  // equal depth
  EXPECT_EQ(depth.stats().lookups, 0);  // comparisons are not counted as key point look-ups

  const cv::Mat none = cv::Mat::zeros(g.image_size, CV_16SC1);
  stereo::DepthLookup empty(none, g, stereo::StereoOptions{});
  EXPECT_EQ(farther_candidate(empty, {100, 100}, {220, 100}, 3), kUnknownSide);
}

}  // namespace
}  // namespace smc::pose
