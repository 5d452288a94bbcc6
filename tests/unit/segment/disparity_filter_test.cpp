#include "segment/disparity_filter.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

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

// A background at 3 px and a floor 1.2 m below the camera whose SAD disparities scatter by 0.3 px.
cv::Mat noisy_floor(const stereo::RectifiedGeometry& g) {
  constexpr double kCameraHeightM = 1.2;
  cv::Mat d = test::constant_disparity(g.image_size, 3.0);
  cv::RNG rng(9);
  for (int v = 0; v < d.rows; ++v) {
    const double floor_px = g.baseline_m * (v - g.cy) / kCameraHeightM;
    if (floor_px < 3.0) continue;
    for (int u = 0; u < d.cols; ++u) d.at<short>(v, u) = test::to_fixed(floor_px + rng.gaussian(0.3));
  }
  return d;
}

TEST(DisparityFilter, RemovesANoisyFloorButKeepsWhatStandsOnIt) {
  // A floor whose SAD disparities scatter by 0.3 px: 4 cm would leave speckles of it at the person's depth;
  // the margin follows the measured noise.
  const stereo::RectifiedGeometry g = test::make_geometry();
  cv::Mat d = noisy_floor(g);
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

// The noise rule takes the legs' lowest rows with the floor (their disparity is the floor's near the contact);
// restore_floor_contact gives them back down to where the 4 cm rule alone would cut, and takes nothing of the
// floor seen between the legs, far behind their disparity.
TEST(RestoreFloorContact, GivesTheLegsBackTheirLowestRowsButNotTheFloorBetweenThem) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  cv::Mat d = noisy_floor(g);
  const cv::Rect torso(140, 80, 40, 70), left_leg(140, 150, 15, 50), right_leg(165, 150, 15, 50);  // to row 199
  const cv::Rect between(155, 150, 10, 50);
  cv::Mat person = cv::Mat::zeros(d.size(), CV_8UC1);
  for (const cv::Rect& part : {torso, left_leg, right_leg}) {
    d(part).setTo(test::to_fixed(8.0));
    person(part).setTo(255);
  }
  FloorPlane floor;
  ASSERT_TRUE(floor.update(d, g, torso | left_leg | right_leg, 1));
  const DisparityBand band = band_around(8.0, 0.6, g);
  DisparityFilter filter(5);
  cv::Mat mask;
  cv::bitwise_and(filter.filter(d, cv::Rect(80, 40, 160, 200), band, &floor, 0.04), person, mask);
  const cv::Rect box = cv::boundingRect(mask);
  ASSERT_LT(box.y + box.height - 1, 195) << "the noise rule took the lowest rows";

  cv::Mat feet = mask.clone();
  std::vector<int> bottoms;
  const cv::Rect restored = restore_floor_contact(d, mask, box, band, floor, 0.04, 2, feet, bottoms);
  ASSERT_FALSE(restored.empty());
  // 1.2 (8 - d_floor) / 8 >= 0.04 down to row 197: the rows the 4 cm rule keeps.
  constexpr int kLowestKeptRow = 197;
  EXPECT_EQ(restored.y + restored.height - 1, kLowestKeptRow);
  for (const cv::Rect& leg : {left_leg, right_leg}) {
    const cv::Rect kept(leg.x, leg.y, leg.width, kLowestKeptRow - leg.y + 1);
    EXPECT_EQ(cv::countNonZero(feet(kept)), kept.area());
  }
  cv::Mat added = feet - mask;
  EXPECT_EQ(cv::countNonZero(added(between)), 0) << "the floor under the crotch";
  for (const cv::Rect& part : {torso, left_leg, right_leg}) added(part).setTo(0);
  EXPECT_EQ(cv::countNonZero(added), 0) << "nothing outside the person";
}

// A wall filling the image at wall_px, its SAD disparities scattered by wall_noise_px, and a person block in front.
cv::Mat person_before_wall(const cv::Size& size, double person_px, const cv::Rect& person, double wall_px,
                           double wall_noise_px) {
  cv::Mat d(size, CV_16SC1);
  cv::RNG rng(3);
  for (int v = 0; v < d.rows; ++v) {
    for (int u = 0; u < d.cols; ++u) d.at<short>(v, u) = test::to_fixed(wall_px + rng.gaussian(wall_noise_px));
  }
  d(person).setTo(test::to_fixed(person_px));
  return d;
}

// Report 5.1: a wall 0.5 m behind the person lies in the band (+- 0.6 m) and would join the silhouette.
TEST(BackgroundCut, MovesTheBandsFarEndInFrontOfANearWall) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  const double person_px = 8.0;
  const double wall_px = g.disparity_at_depth(g.depth_at_disparity(person_px) + 0.5);
  const cv::Rect person(140, 60, 40, 120);
  const cv::Mat d = person_before_wall(g.image_size, person_px, person, wall_px, 0.1);
  const DisparityBand band = band_around(person_px, 0.6, g);
  ASSERT_TRUE(band.contains(test::to_fixed(wall_px)));
  std::vector<int> histogram;
  const cv::Rect window(80, 20, 160, 200);
  const DisparityBand cut = cut_before_background(band, person_px, d, window, person, nullptr, g, 0.15, histogram);
  EXPECT_FALSE(cut.contains(test::to_fixed(wall_px)));
  EXPECT_FALSE(cut.contains(test::to_fixed(wall_px + 0.15))) << "the wall's noise stays out";
  EXPECT_TRUE(cut.contains(test::to_fixed(person_px)));
  EXPECT_TRUE(cut.contains(test::to_fixed(0.5 * (person_px + wall_px) + 0.1))) << "the person's far side stays in";
  EXPECT_EQ(cut.high16, band.high16);

  DisparityFilter filter(5);
  const cv::Mat& region = filter.filter(d, window, cut, nullptr, 0.04);
  EXPECT_EQ(cv::countNonZero(region), person.area());
}

// The same scene at twice the size: the disparities and their SAD scatter double (here a wall's 0.7 px at 320x240,
// 1.4 px at 640x480). The peak's run and the cut's margin scale with them; unscaled, no 0.5 px run held the wall's
// share at 640x480 and the band kept the wall (near-wall-201 at 640x480: the waist 105 px off, detection 19 %).
TEST(BackgroundCut, CutsTheWallAlikeAtEverySize) {
  for (const int scale : {1, 2}) {
    SCOPED_TRACE(scale);
    const stereo::RectifiedGeometry g = test::make_geometry({320 * scale, 240 * scale}, test::kFocalPx * scale);
    const double person_px = 8.0 * scale;
    const double wall_px = g.disparity_at_depth(g.depth_at_disparity(person_px) + 0.5);
    const cv::Rect person(140 * scale, 60 * scale, 40 * scale, 120 * scale);
    const cv::Mat d = person_before_wall(g.image_size, person_px, person, wall_px, 0.7 * scale);
    const DisparityBand band = band_around(person_px, 0.6, g);
    std::vector<int> histogram;
    const cv::Rect window(80 * scale, 20 * scale, 160 * scale, 200 * scale);
    const DisparityBand cut = cut_before_background(band, person_px, d, window, person, nullptr, g, 0.15, histogram);
    EXPECT_FALSE(cut.contains(test::to_fixed(wall_px)));
    EXPECT_TRUE(cut.contains(test::to_fixed(person_px)));
  }
}

TEST(BackgroundCut, KeepsTheBandWhenTheBackgroundIsFarOrNearTheSameDepth) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  const double person_px = 8.0;
  const cv::Rect person(140, 60, 40, 120), window(80, 20, 160, 200);
  const DisparityBand band = band_around(person_px, 0.6, g);
  std::vector<int> histogram;
  for (const double gap_m : {2.0, 0.1}) {  // beyond the band; too close to tell from the person's own depths
    cv::Mat d = test::constant_disparity(g.image_size, g.disparity_at_depth(g.depth_at_disparity(person_px) + gap_m));
    d(person).setTo(test::to_fixed(person_px));
    const DisparityBand cut = cut_before_background(band, person_px, d, window, person, nullptr, g, 0.15, histogram);
    EXPECT_EQ(cut.low16, band.low16) << gap_m;
    EXPECT_EQ(cut.high16, band.high16) << gap_m;
  }
  // A background surface too small to matter (under the configured share of the window) is left alone.
  cv::Mat d = test::constant_disparity(g.image_size, 3.0);
  d(cv::Rect(90, 30, 20, 20)).setTo(test::to_fixed(g.disparity_at_depth(g.depth_at_disparity(person_px) + 0.5)));
  d(person).setTo(test::to_fixed(person_px));
  EXPECT_EQ(cut_before_background(band, person_px, d, window, person, nullptr, g, 0.15, histogram).low16, band.low16);
}

}  // namespace
}  // namespace smc::segment
