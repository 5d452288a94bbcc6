#include "segment/silhouette.h"

#include <gtest/gtest.h>

#include "unit/segment/test_geometry.h"

namespace smc::segment {
namespace {

TEST(RobustDisparity, IsTheInterquartileMeanOfTheMaskedBand) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  cv::Mat d = test::constant_disparity(g.image_size, 3.0);
  cv::Mat mask = cv::Mat::zeros(g.image_size, CV_8UC1);
  const cv::Rect person(100, 50, 40, 100);
  mask(person).setTo(255);
  // Half the person at 8.0 px, half at 8.5 px; a strip of background bled in at 3 px (outside the band).
  d(cv::Rect(100, 50, 40, 50)).setTo(test::to_fixed(8.0));
  d(cv::Rect(100, 100, 40, 50)).setTo(test::to_fixed(8.5));
  d(cv::Rect(100, 50, 3, 100)).setTo(test::to_fixed(3.0));
  std::vector<int> histogram;
  const std::optional<double> robust = robust_disparity(d, mask, person, band_around(8.2, 0.6, g), histogram);
  ASSERT_TRUE(robust);
  EXPECT_NEAR(*robust, 8.25, 1e-9);  // the middle half: a quarter at 8.0, a quarter at 8.5
  // Unlike a median it moves smoothly: one more row at 8.5 moves it a little, not by a 1/16 px step.
  d(cv::Rect(100, 99, 40, 1)).setTo(test::to_fixed(8.5));
  const double moved = *robust_disparity(d, mask, person, band_around(8.2, 0.6, g), histogram);
  EXPECT_GT(moved, 8.25);
  EXPECT_LT(moved, 8.25 + 1.0 / 16);
  EXPECT_FALSE(robust_disparity(d, cv::Mat::zeros(g.image_size, CV_8UC1), person, band_around(8.2, 0.6, g), histogram));
}

TEST(SilhouetteFromMask, DescribesTheMask) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  cv::Mat mask = cv::Mat::zeros(g.image_size, CV_8UC1);
  mask(cv::Rect(100, 50, 40, 100)).setTo(1);  // any non-zero value
  const Silhouette s = silhouette_from_mask(mask, 8.0, g);
  EXPECT_TRUE(s.found);
  EXPECT_EQ(s.bbox, cv::Rect(100, 50, 40, 100));
  EXPECT_DOUBLE_EQ(s.area_px, 4000);
  EXPECT_DOUBLE_EQ(s.com_px.x, 119.5);
  EXPECT_DOUBLE_EQ(s.com_px.y, 99.5);
  EXPECT_EQ(s.mask.at<unsigned char>(60, 110), 255);
  EXPECT_DOUBLE_EQ(s.depth_m, g.depth_at_disparity(8.0));
  EXPECT_FALSE(silhouette_from_mask(cv::Mat::zeros(g.image_size, CV_8UC1), 8.0, g).found);
}

}  // namespace
}  // namespace smc::segment
