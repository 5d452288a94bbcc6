#include "pose/moments.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace smc::pose {
namespace {

double degrees(double radians) { return radians * 180.0 / CV_PI; }

// Difference of two axis angles in degrees, modulo 180 (an axis has no sign).
double axis_difference_deg(double a_deg, double b_deg) {
  double d = std::fmod(std::abs(a_deg - b_deg), 180.0);
  return std::min(d, 180.0 - d);
}

cv::Mat full_roi_mask(cv::Size size) { return cv::Mat::zeros(size, CV_8UC1); }

class RotatedEllipse : public ::testing::TestWithParam<double> {};

TEST_P(RotatedEllipse, PrincipalAxisWithinHalfADegree) {
  const double angle_deg = GetParam();
  cv::Mat mask = full_roi_mask({320, 240});
  cv::ellipse(mask, {160, 120}, {70, 22}, angle_deg, 0, 360, cv::Scalar(255), cv::FILLED);
  const RegionMoments m = region_moments(mask, cv::Rect(0, 0, 320, 240));
  const core::PrincipalAxis axis = principal_axis(m);
  ASSERT_TRUE(axis.valid);
  EXPECT_LT(axis_difference_deg(degrees(axis.angle_rad), angle_deg), 0.5) << degrees(axis.angle_rad);
  EXPECT_GT(axis.angle_rad, -CV_PI / 2 - 1e-9);
  EXPECT_LE(axis.angle_rad, CV_PI / 2 + 1e-9);
  EXPECT_NEAR(axis.elongation, 70.0 / 22.0, 0.05 * 70.0 / 22.0);  // semi-axis ratio of a filled ellipse
  EXPECT_NEAR(axis.centroid.x, 160, 0.15);  // cv::ellipse draws a polygon: its centroid is a little off
  EXPECT_NEAR(axis.centroid.y, 120, 0.15);
}

INSTANTIATE_TEST_SUITE_P(Angles, RotatedEllipse, ::testing::Values(0.0, 17.0, 45.0, 63.5, 90.0, 112.0, 135.0, 171.0));

TEST(PrincipalAxis, DiscIsNotElongatedAndAPointHasNoAxis) {
  cv::Mat mask = full_roi_mask({200, 200});
  cv::circle(mask, {100, 100}, 50, cv::Scalar(255), cv::FILLED);
  const core::PrincipalAxis disc = principal_axis(region_moments(mask, cv::Rect(0, 0, 200, 200)));
  ASSERT_TRUE(disc.valid);
  EXPECT_NEAR(disc.elongation, 1.0, 0.02);

  cv::Mat point = full_roi_mask({20, 20});
  point.at<unsigned char>(5, 5) = 255;
  EXPECT_FALSE(principal_axis(region_moments(point, cv::Rect(0, 0, 20, 20))).valid);

  cv::Mat line = full_roi_mask({20, 20});
  line.row(5).setTo(255);  // no width: the capped elongation
  const core::PrincipalAxis thin = principal_axis(region_moments(line, cv::Rect(0, 0, 20, 20)));
  ASSERT_TRUE(thin.valid);
  EXPECT_DOUBLE_EQ(thin.elongation, kMaxElongation);
  EXPECT_NEAR(thin.angle_rad, 0.0, 1e-9);
}

TEST(BodyRegions, SplitsAtTheRowOfTheCentreOfMass) {
  cv::Mat mask = full_roi_mask({100, 100});
  cv::rectangle(mask, cv::Rect(40, 10, 20, 61), cv::Scalar(255), cv::FILLED);  // rows 10..70, centre row 40
  cv::rectangle(mask, cv::Rect(30, 70, 40, 1), cv::Scalar(255), cv::FILLED);   // a wider last row
  const cv::Rect bbox = cv::boundingRect(mask);
  const BodyRegions r = body_regions(mask, bbox);
  EXPECT_EQ(r.split_row, static_cast<int>(std::ceil(r.whole.centroid.y)));
  EXPECT_DOUBLE_EQ(r.upper.area_px + r.lower.area_px, r.whole.area_px);
  EXPECT_EQ(r.lower.area_px, cv::countNonZero(mask(cv::Rect(0, r.split_row, 100, 100 - r.split_row))));
  EXPECT_LT(r.upper.centroid.y, r.split_row);
  EXPECT_GE(r.lower.centroid.y, r.split_row);
  // The lower part's moments equal those computed directly on it.
  const RegionMoments direct = region_moments(mask, r.lower_rect);
  EXPECT_NEAR(direct.mu20, r.lower.mu20, 1e-6 * direct.mu20);
  EXPECT_NEAR(direct.mu02, r.lower.mu02, 1e-6 * direct.mu02);
  EXPECT_NEAR(direct.centroid.y, r.lower.centroid.y, 1e-9);
}

TEST(AxisExtent, OfARotatedRectangle) {
  cv::Mat mask = full_roi_mask({320, 240});
  const cv::RotatedRect truth({160, 120}, {100, 30}, 30);
  cv::Point2f corners[4];
  truth.points(corners);
  std::vector<cv::Point> polygon;
  for (const cv::Point2f& c : corners)
    polygon.emplace_back(static_cast<int>(std::lround(c.x)), static_cast<int>(std::lround(c.y)));
  cv::fillConvexPoly(mask, polygon, cv::Scalar(255));
  const core::PrincipalAxis axis = principal_axis(region_moments(mask, cv::Rect(0, 0, 320, 240)));
  const AxisExtent e = axis_extent(mask, cv::boundingRect(mask), axis.centroid, axis.angle_rad);
  ASSERT_TRUE(e.valid);
  // fillConvexPoly includes the outline (+1 px) and a pixel at 30 degrees spans cos + sin = 1.37 px.
  EXPECT_NEAR(e.length_along(), 100, 2.5);
  EXPECT_NEAR(e.length_across(), 30, 2.5);
  EXPECT_NEAR(0.5 * (e.min_along + e.max_along), 0.0, 1.0);
}

}  // namespace
}  // namespace smc::pose
