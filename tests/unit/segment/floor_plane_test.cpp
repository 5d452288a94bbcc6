#include "segment/floor_plane.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "unit/segment/test_geometry.h"

namespace smc::segment {
namespace {

// A level camera 1.2 m above the floor: d = B (v - cy) / h below the horizon (report eq. 2.3 on a plane);
// a wall at 3 px above where the floor would be farther, and a "person" block standing on the floor.
constexpr double kCameraHeightM = 1.2;

cv::Mat floor_scene(const stereo::RectifiedGeometry& g, double noise_px) {
  cv::Mat d = test::constant_disparity(g.image_size, 3.0);
  cv::RNG rng(7);
  for (int v = 0; v < d.rows; ++v) {
    const double floor_px = g.baseline_m * (v - g.cy) / kCameraHeightM;
    if (floor_px < 3.0) continue;
    for (int u = 0; u < d.cols; ++u) d.at<short>(v, u) = test::to_fixed(floor_px + rng.gaussian(noise_px));
  }
  d(cv::Rect(140, 80, 40, 120)).setTo(test::to_fixed(8.0));
  return d;
}

TEST(FloorPlane, FitsTheFloorAndRecoversTheCameraHeight) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  FloorPlane floor;
  ASSERT_TRUE(floor.update(floor_scene(g, 0.0), g, cv::Rect(), 10));
  EXPECT_NEAR(floor.camera_height_m(), kCameraHeightM, 0.01);
  EXPECT_NEAR(floor.disparity_at(20, 230), g.baseline_m * (230 - g.cy) / kCameraHeightM, 0.02);
  EXPECT_NEAR(floor.disparity_at(300, 180), g.baseline_m * (180 - g.cy) / kCameraHeightM, 0.02);
}

TEST(FloorPlane, ToleratesDisparityNoiseAndIsDeterministic) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  const cv::Mat scene = floor_scene(g, 0.15);
  FloorPlane first, second;
  ASSERT_TRUE(first.update(scene, g, cv::Rect(), 10));
  ASSERT_TRUE(second.update(scene, g, cv::Rect(), 10));
  EXPECT_NEAR(first.camera_height_m(), kCameraHeightM, 0.03);
  EXPECT_DOUBLE_EQ(first.disparity_at(100, 200), second.disparity_at(100, 200));
}

TEST(FloorPlane, MeasuresTheFloorsDisparityNoise) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  FloorPlane clean, noisy;
  ASSERT_TRUE(clean.update(floor_scene(g, 0.0), g, cv::Rect(), 10));
  ASSERT_TRUE(noisy.update(floor_scene(g, 0.3), g, cv::Rect(), 10));
  EXPECT_LT(clean.noise_px(), 0.05);  // the 1/16 px quanta only
  EXPECT_NEAR(noisy.noise_px(), 0.3, 0.06);
}

TEST(FloorPlane, AWallIsNotAFloor) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  FloorPlane floor;
  EXPECT_FALSE(floor.update(test::constant_disparity(g.image_size, 6.0), g, cv::Rect(), 10));
  EXPECT_FALSE(floor.update(cv::Mat::zeros(g.image_size, CV_16SC1), g, cv::Rect(), 10));
  EXPECT_FALSE(floor.valid());
}

TEST(FloorPlane, KeepsItsModelBetweenRefreshes) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  FloorPlane floor;
  ASSERT_TRUE(floor.update(floor_scene(g, 0.0), g, cv::Rect(), 3));
  const double before = floor.disparity_at(50, 220);
  // A wall-only frame cannot be fitted; the previous model stays.
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(floor.update(test::constant_disparity(g.image_size, 6.0), g, cv::Rect(), 3));
  EXPECT_DOUBLE_EQ(floor.disparity_at(50, 220), before);
  floor.reset();
  EXPECT_FALSE(floor.valid());
}

}  // namespace
}  // namespace smc::segment
