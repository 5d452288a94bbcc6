#include "metrics/boxes.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "pose/moments.h"
#include "unit/segment/test_geometry.h"

namespace smc::metrics {
namespace {

// Drawn with 8 fractional bits, so that the corners are not rounded to whole pixels.
cv::Mat draw_rotated_rect(const cv::RotatedRect& r, cv::Size size = {320, 240}) {
  constexpr int kShift = 8;
  cv::Mat mask = cv::Mat::zeros(size, CV_8UC1);
  cv::Point2f corners[4];
  r.points(corners);
  std::vector<cv::Point> polygon;
  for (const cv::Point2f& c : corners) {
    polygon.emplace_back(static_cast<int>(std::lround(c.x * (1 << kShift))),
                         static_cast<int>(std::lround(c.y * (1 << kShift))));
  }
  cv::fillConvexPoly(mask, polygon, cv::Scalar(255), cv::LINE_8, kShift);
  return mask;
}

double angle_difference_deg(double a, double b) {
  double d = std::fmod(std::abs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}

class RotatedRectangle : public ::testing::TestWithParam<float> {};

TEST_P(RotatedRectangle, BoxesMatch) {
  const cv::RotatedRect truth({160.0f, 120.0f}, {110.0f, 36.0f}, GetParam());
  const cv::Mat mask = draw_rotated_rect(truth);
  const cv::Rect roi(0, 0, mask.cols, mask.rows);
  const core::PrincipalAxis axis = pose::principal_axis(pose::region_moments(mask, roi));
  const core::RegionBoxes boxes = region_boxes(mask, roi, axis);
  ASSERT_TRUE(boxes.valid);
  // Axis aligned: exactly the mask's bounding rectangle, which encloses the true corners.
  EXPECT_EQ(cv::Rect(boxes.axis_aligned), cv::boundingRect(mask));
  const cv::Rect2f true_bounds = truth.boundingRect2f();
  EXPECT_NEAR(boxes.axis_aligned.x, true_bounds.x, 1.0);
  EXPECT_NEAR(boxes.axis_aligned.width, true_bounds.width, 2.0);
  // Principal-axis aligned: the drawn rectangle (fillConvexPoly adds its outline, about a pixel, and a pixel
  // at angle a spans cos a + sin a along the axis: up to 2.5 px on each side length).
  EXPECT_NEAR(boxes.oriented.center.x, truth.center.x, 0.6);
  EXPECT_NEAR(boxes.oriented.center.y, truth.center.y, 0.6);
  EXPECT_NEAR(boxes.oriented.size.width, truth.size.width, 2.5);
  EXPECT_NEAR(boxes.oriented.size.height, truth.size.height, 2.5);
  EXPECT_LT(angle_difference_deg(boxes.oriented.angle, truth.angle), 0.5);
  // Every pixel of the mask lies in the oriented box grown by half a pixel diagonal.
  cv::RotatedRect grown = boxes.oriented;
  grown.size += cv::Size2f(1.5f, 1.5f);
  cv::Mat outside = mask.clone();
  cv::Point2f corners[4];
  grown.points(corners);
  std::vector<cv::Point> polygon;
  for (const cv::Point2f& c : corners)
    polygon.emplace_back(static_cast<int>(std::floor(c.x)), static_cast<int>(std::floor(c.y)));
  cv::fillConvexPoly(outside, polygon, cv::Scalar(0));
  EXPECT_EQ(cv::countNonZero(outside), 0);
}

INSTANTIATE_TEST_SUITE_P(Angles, RotatedRectangle, ::testing::Values(0.0f, 20.0f, 45.0f, 70.0f, -35.0f));

TEST(RegionBoxes, EmptyRegionIsInvalidAndAnInvalidAxisGivesAnUnrotatedBox) {
  const cv::Mat mask = cv::Mat::zeros(50, 50, CV_8UC1);
  EXPECT_FALSE(region_boxes(mask, cv::Rect(0, 0, 50, 50), core::PrincipalAxis{}).valid);
  cv::Mat dot = mask.clone();
  dot.at<unsigned char>(10, 20) = 255;
  const core::RegionBoxes boxes = region_boxes(dot, cv::Rect(0, 0, 50, 50), core::PrincipalAxis{});
  ASSERT_TRUE(boxes.valid);
  EXPECT_EQ(boxes.axis_aligned, cv::Rect2d(20, 10, 1, 1));
  EXPECT_FLOAT_EQ(boxes.oriented.angle, 0.0f);
  EXPECT_FLOAT_EQ(boxes.oriented.size.width, 1.0f);
  EXPECT_FLOAT_EQ(boxes.oriented.center.x, 20.0f);
}

TEST(Box3dEstimator, EnclosesThePersonAtItsDepth) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  cv::Mat mask = cv::Mat::zeros(g.image_size, CV_8UC1);
  const cv::Rect person(140, 60, 40, 130);
  mask(person).setTo(255);
  cv::Mat disparity = test::constant_disparity(g.image_size, 3.0);  // the wall behind
  disparity(person).setTo(test::to_fixed(8.0));
  // About 1 % of the person's pixels carry the wall's disparity (SAD windows bleeding over its edge).
  cv::RNG rng(3);
  for (int i = 0; i < 52; ++i) disparity.at<short>(rng.uniform(60, 190), rng.uniform(140, 180)) = test::to_fixed(3.0);
  stereo::DepthLookup depth(disparity, g, stereo::StereoOptions{}, mask);
  Box3dEstimator estimator;
  const core::Box3d box = estimator.estimate(mask, person, depth);
  ASSERT_TRUE(box.valid);
  const double z = g.depth_at_disparity(8.0);
  EXPECT_NEAR(box.min_m.z, z, 1e-9);  // the wall samples are cut by the percentiles
  EXPECT_NEAR(box.max_m.z, z, 1e-9);
  const cv::Point3d top_left = g.reproject({140, 60}, 8.0), bottom_right = g.reproject({179, 189}, 8.0);
  EXPECT_NEAR(box.min_m.x, top_left.x, 0.04 * (bottom_right.x - top_left.x) + 0.02);
  EXPECT_NEAR(box.max_m.x, bottom_right.x, 0.04 * (bottom_right.x - top_left.x) + 0.02);
  EXPECT_NEAR(box.min_m.y, top_left.y, 0.04 * (bottom_right.y - top_left.y) + 0.02);
  EXPECT_NEAR(box.max_m.y, bottom_right.y, 0.04 * (bottom_right.y - top_left.y) + 0.02);
  EXPECT_EQ(depth.stats().lookups, 0);  // sampling is not a key point look-up
}

TEST(Box3dEstimator, NoDisparityNoBox) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  cv::Mat mask = cv::Mat::zeros(g.image_size, CV_8UC1);
  mask(cv::Rect(140, 60, 40, 130)).setTo(255);
  const cv::Mat disparity = cv::Mat::zeros(g.image_size, CV_16SC1);
  stereo::DepthLookup depth(disparity, g, stereo::StereoOptions{}, mask);
  Box3dEstimator estimator;
  EXPECT_FALSE(estimator.estimate(mask, cv::Rect(140, 60, 40, 130), depth).valid);
}

}  // namespace
}  // namespace smc::metrics
