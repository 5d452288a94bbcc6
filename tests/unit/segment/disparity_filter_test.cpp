#include "segment/disparity_filter.h"

#include <gtest/gtest.h>

#include "unit/segment/test_geometry.h"

namespace smc::segment {
namespace {

TEST(DisparityBand, CoversTheDepthsAroundThePerson) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  const DisparityBand band = band_around(8.0, 0.6, g);
  const double depth_m = g.depth_at_disparity(8.0);
  EXPECT_NEAR(band.low16 / 16.0, g.disparity_at_depth(depth_m + 0.6), 1.0 / 16);
  EXPECT_NEAR(band.high16 / 16.0, g.disparity_at_depth(depth_m - 0.6), 1.0 / 16);
  EXPECT_TRUE(band.contains(test::to_fixed(8.0)));
  EXPECT_FALSE(band.contains(test::to_fixed(3.0)));
  EXPECT_FALSE(band.contains(test::to_fixed(12.0)));
  EXPECT_TRUE(band_around(0.0, 0.6, g).empty());
}

TEST(DisparityFilter, KeepsTheBandInsideTheWindowOnly) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  cv::Mat d = test::constant_disparity(g.image_size, 3.0);
  d(cv::Rect(100, 50, 40, 100)).setTo(test::to_fixed(8.0));
  d(cv::Rect(250, 50, 40, 100)).setTo(test::to_fixed(8.0));  // same depth but outside the window
  DisparityFilter filter(5);
  const cv::Mat& region = filter.filter(d, cv::Rect(80, 30, 100, 150), band_around(8.0, 0.6, g), nullptr, 0.04);
  EXPECT_EQ(cv::countNonZero(region), 40 * 100);
  EXPECT_EQ(cv::countNonZero(region(cv::Rect(100, 50, 40, 100))), 40 * 100);
  EXPECT_TRUE(cv::Rect(0, 0, 320, 240).contains(filter.region_rect().tl()));
}

TEST(DisparityFilter, ClosesSmallHolesAndOpensAwaySpeckle) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  cv::Mat d = test::constant_disparity(g.image_size, 3.0);
  d(cv::Rect(100, 50, 40, 100)).setTo(test::to_fixed(8.0));
  d(cv::Rect(118, 90, 2, 2)).setTo(0);        // a disparity hole inside the person
  d.at<short>(20, 60) = test::to_fixed(8.0);  // a single speckle at the person's depth
  DisparityFilter filter(5);
  const cv::Mat& region = filter.filter(d, cv::Rect(0, 0, 320, 240), band_around(8.0, 0.6, g), nullptr, 0.04);
  EXPECT_EQ(cv::countNonZero(region(cv::Rect(100, 50, 40, 100))), 40 * 100);
  EXPECT_EQ(region.at<unsigned char>(20, 60), 0);
}

TEST(DisparityFilter, RemovesANoisyFloorButKeepsWhatStandsOnIt) {
  // A floor whose SAD disparities scatter by 0.3 px: 4 cm would leave speckles of it at the person's depth;
  // the margin follows the measured noise.
  const stereo::RectifiedGeometry g = test::make_geometry();
  constexpr double kCameraHeightM = 1.2;
  cv::Mat d = test::constant_disparity(g.image_size, 3.0);
  cv::RNG rng(9);
  for (int v = 0; v < d.rows; ++v) {
    const double floor_px = g.baseline_m * (v - g.cy) / kCameraHeightM;
    if (floor_px < 3.0) continue;
    for (int u = 0; u < d.cols; ++u) d.at<short>(v, u) = test::to_fixed(floor_px + rng.gaussian(0.3));
  }
  const cv::Rect person(140, 80, 40, 120);  // stands on the floor: its bottom row is at the floor's 8 px
  d(person).setTo(test::to_fixed(8.0));
  FloorPlane floor;
  ASSERT_TRUE(floor.update(d, g, person, 1));
  DisparityFilter filter(5);
  const cv::Mat& region = filter.filter(d, cv::Rect(80, 40, 160, 200), band_around(8.0, 0.6, g), &floor, 0.04);
  cv::Mat outside = region.clone();
  outside(person).setTo(0);
  EXPECT_LT(cv::countNonZero(outside), 20) << "floor speckles left";
  // The person loses only its lowest rows: 1.5 sigma = 0.45 px of disparity is ~7 cm, 5 rows at 3.7 m.
  EXPECT_GE(cv::countNonZero(region(person)), 40 * (120 - 8));
  EXPECT_EQ(cv::countNonZero(region(cv::Rect(140, 80, 40, 100))), 40 * 100);
}

}  // namespace
}  // namespace smc::segment
