#include "segment/floor_plane.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>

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

// The scene of floor_scene at `scale` times 320x240 (focal length too), with a floor noise of noise_px at
// 320x240: SAD's disparity scatter, like the disparities, grows with the image size.
cv::Mat scaled_floor_scene(const stereo::RectifiedGeometry& g, int scale, double noise_px) {
  cv::Mat d = test::constant_disparity(g.image_size, 3.0 * scale);
  cv::RNG rng(7);
  for (int v = 0; v < d.rows; ++v) {
    const double floor_px = g.baseline_m * (v - g.cy) / kCameraHeightM;
    if (floor_px < 3.0 * scale) continue;
    for (int u = 0; u < d.cols; ++u) d.at<short>(v, u) = test::to_fixed(floor_px + rng.gaussian(noise_px * scale));
  }
  d(cv::Rect(140 * scale, 80 * scale, 40 * scale, 120 * scale)).setTo(test::to_fixed(8.0 * scale));
  return d;
}

TEST(FloorPlane, FitsTheSameSceneAtEverySizeAlike) {
  // At 1280x960 the 0.5 px inlier band tuned at 320x240 held under a third of the floor: no floor was found,
  // and the floor joined the person's silhouette. The fit must agree with the 320x240 one up to scale.
  constexpr double kNoisePx = 0.3;
  const auto fit = [](int scale, FloorPlane& floor) {
    const stereo::RectifiedGeometry g =
        test::make_geometry({320 * scale, 240 * scale}, test::kFocalPx * scale, test::kBaselineM);
    return floor.update(scaled_floor_scene(g, scale, kNoisePx), g, cv::Rect(), 10);
  };
  FloorPlane reference;
  ASSERT_TRUE(fit(1, reference));
  for (const int scale : {2, 4}) {
    SCOPED_TRACE(scale);
    FloorPlane floor;
    ASSERT_TRUE(fit(scale, floor));
    EXPECT_NEAR(floor.camera_height_m(), reference.camera_height_m(), 0.06);  // 5 %: 600 noisy samples
    EXPECT_NEAR(floor.noise_px() / scale, reference.noise_px(), 0.06);
    EXPECT_NEAR(floor.disparity_at(50.0 * scale, 220.0 * scale) / scale, reference.disparity_at(50, 220), 0.1);
  }
}

TEST(FloorPlane, AWallIsNotAFloor) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  FloorPlane floor;
  EXPECT_FALSE(floor.update(test::constant_disparity(g.image_size, 6.0), g, cv::Rect(), 10));
  EXPECT_FALSE(floor.update(cv::Mat::zeros(g.image_size, CV_16SC1), g, cv::Rect(), 10));
  EXPECT_FALSE(floor.valid());
}

// Report 5.1: a wall close behind the person fills the lower part of the image down to where the floor meets it,
// and SAD scatters the floor's disparities by most of a pixel.
cv::Mat near_wall_scene(const stereo::RectifiedGeometry& g, double wall_px, double floor_noise_px) {
  cv::Mat d = test::constant_disparity(g.image_size, wall_px);
  cv::RNG rng(11);
  for (int v = 0; v < d.rows; ++v) {
    const double floor_px = g.baseline_m * (v - g.cy) / kCameraHeightM;
    if (floor_px <= wall_px) continue;
    for (int u = 0; u < d.cols; ++u) d.at<short>(v, u) = test::to_fixed(floor_px + rng.gaussian(floor_noise_px));
  }
  return d;
}

TEST(FloorPlane, AWallCloseBehindThePersonIsLeftOutOfTheFloor) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  const double wall_px = g.baseline_m * 65.0 / kCameraHeightM;  // the floor reaches the wall 65 rows below cy
  FloorPlane floor;
  ASSERT_TRUE(floor.update(near_wall_scene(g, wall_px, 0.6), g, cv::Rect(), 10));
  EXPECT_NEAR(floor.camera_height_m(), kCameraHeightM, 0.1);
  // Above the wall's foot the plane lies far behind the wall, and so behind the person's legs in front of it.
  EXPECT_LT(floor.disparity_at(160, g.cy + 40), wall_px - 1.5);
}

// SAD does not give a wall one disparity: on near-wall's first frame (seed 203) a sixth of the wall's samples lay
// 0.5-1 px below its peak, outside the band around it. Left in the fit, those samples had tilted it.
TEST(FloorPlane, AWallIsLeftOutWithTheRowsItFillsBeyondTheBandOfItsPeak) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  const double wall_px = g.baseline_m * 65.0 / kCameraHeightM;
  cv::Mat d = near_wall_scene(g, wall_px, 0.6);
  cv::RNG rng(5);
  const short wall = test::to_fixed(wall_px), below_band = test::to_fixed(wall_px - 0.75);
  for (int v = 0; v < d.rows; ++v) {
    for (int u = 0; u < d.cols; ++u) {
      short& px = d.at<short>(v, u);
      if (px == wall && rng.uniform(0.0, 1.0) < 1.0 / 6.0) px = below_band;
    }
  }
  FloorPlane floor;
  ASSERT_TRUE(floor.update(d, g, cv::Rect(), 10));
  EXPECT_NEAR(floor.camera_height_m(), kCameraHeightM, 0.06);  // 1.41 m with them
  EXPECT_NEAR(floor.disparity_at(160, g.cy + 100), g.baseline_m * 100.0 / kCameraHeightM, 0.1);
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

// floor_scene with the whole floor raised by offset_px of disparity.
cv::Mat offset_floor_scene(const stereo::RectifiedGeometry& g, double offset_px) {
  cv::Mat d = floor_scene(g, 0.0);
  cv::Mat floor_rows = d.rowRange(static_cast<int>(g.cy) + 1, d.rows);
  cv::Mat raised = floor_rows > test::to_fixed(3.0);
  cv::add(floor_rows, cv::Scalar(test::to_fixed(offset_px)), floor_rows, raised);
  return d;
}

TEST(FloorPlane, AveragesItsFitsSinceTheFloorDoesNotMove) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  const double truth = g.baseline_m * (210 - g.cy) / kCameraHeightM;
  FloorPlane floor;
  // Refits that scatter by +-0.3 px about the floor (SAD on a textured floor does, from refit to refit): the
  // model is their mean at first, then follows each new one by a fifth, not half (+-0.1 px).
  for (int refit = 0; refit < 30; ++refit) {
    ASSERT_TRUE(floor.update(offset_floor_scene(g, refit % 2 == 0 ? 0.3 : -0.3), g, cv::Rect(), 1));
    const double error_px = std::abs(floor.disparity_at(160, 210) - truth);
    if (refit == 1) {
      EXPECT_LT(error_px, 0.02);
    }
    if (refit >= 10) {
      EXPECT_LT(error_px, 0.05) << refit;
    }
  }
}

TEST(FloorPlane, ARefitAtLargerSizesReadsOneBandPerFrame) {
  // Issue 7: at 640x480 a refit of a valid model reads the lower part as three bands on its last three frames,
  // so that no single frame matches all of the floor's rows; the plane is the one the whole part gives.
  constexpr int kScale = 2, kRefresh = 10;
  const stereo::RectifiedGeometry g =
      test::make_geometry({320 * kScale, 240 * kScale}, test::kFocalPx * kScale, test::kBaselineM);
  const cv::Mat scene = scaled_floor_scene(g, kScale, 0.0);
  FloorPlane banded;
  EXPECT_EQ(banded.due_region(kRefresh, g.image_size), FloorPlane::sample_region(g.image_size));  // first fit
  ASSERT_TRUE(banded.update(scene, g, cv::Rect(), kRefresh));
  std::vector<cv::Rect> due;
  for (int frame = 1; frame <= kRefresh; ++frame) {
    due.push_back(banded.due_region(kRefresh, g.image_size));
    // Only the due rows hold disparities: a fit that read any other row would see none there.
    cv::Mat visible = test::constant_disparity(g.image_size, -1.0);
    if (!due.back().empty()) scene(due.back()).copyTo(visible(due.back()));
    ASSERT_TRUE(banded.update(visible, g, cv::Rect(), kRefresh));
  }
  for (int frame = 0; frame < kRefresh - FloorPlane::kBands; ++frame) EXPECT_TRUE(due[frame].empty()) << frame;
  const cv::Rect lower = FloorPlane::sample_region(g.image_size);
  int rows = 0;
  for (int band = 0; band < FloorPlane::kBands; ++band) {
    const cv::Rect& r = due[kRefresh - FloorPlane::kBands + band];
    EXPECT_EQ(r, FloorPlane::sample_band(g.image_size, band, FloorPlane::kBands));
    EXPECT_EQ(r.width, g.image_size.width);
    rows += r.height;
  }
  EXPECT_EQ(rows, lower.height);  // the bands tile the lower part
  FloorPlane whole;
  ASSERT_TRUE(whole.update(scene, g, cv::Rect(), kRefresh));
  EXPECT_NEAR(banded.camera_height_m(), kCameraHeightM, 0.01);
  EXPECT_NEAR(banded.disparity_at(100, 440), whole.disparity_at(100, 440), 0.02);
  // The refit happened on the last band's frame: the next frames collect nothing until the next cycle.
  EXPECT_TRUE(banded.due_region(kRefresh, g.image_size).empty());
}

TEST(FloorPlane, SmallImagesReadTheWholeLowerPartOnTheRefitFrame) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  FloorPlane floor;
  ASSERT_TRUE(floor.update(floor_scene(g, 0.0), g, cv::Rect(), 3));
  for (int frame = 1; frame < 3; ++frame) {
    EXPECT_TRUE(floor.due_region(3, g.image_size).empty()) << frame;
    ASSERT_TRUE(floor.update(floor_scene(g, 0.0), g, cv::Rect(), 3));
  }
  EXPECT_EQ(floor.due_region(3, g.image_size), FloorPlane::sample_region(g.image_size));
}

}  // namespace
}  // namespace smc::segment
