#include "pose/leg_depth_split.h"

#include <gtest/gtest.h>

#include "unit/stereo/test_rig.h"

namespace smc::pose {
namespace {

constexpr double kHeightPx = 120.0;  // the band: the lowest 30 rows of the person, rows 170-199

// A person walking toward the camera, seen from the front: its legs overlap in the mask (columns 100-130 in one
// run), the far leg (columns 100-113, 7.0 px of disparity) ending at row 190, the near one (114-130, 8.5 px) at 199.
struct FrontalLegs {
  cv::Mat mask = cv::Mat::zeros(240, 320, CV_8UC1);
  cv::Mat disparity16 = cv::Mat::zeros(240, 320, CV_16SC1);
  cv::Rect bbox{100, 80, 31, 120};
  stereo::RectifiedGeometry geometry = stereo::compute_rectified_geometry(stereo::testing::make_test_calibration());
  stereo::StereoOptions stereo_options;

  std::optional<LegDepthClasses> classes(int first_row = 0) const {
    const stereo::DepthLookup depth(disparity16, geometry, stereo_options);
    return leg_depth_classes(mask, bbox, depth, first_row, kHeightPx);
  }

  FrontalLegs() {
    mask(cv::Rect(100, 80, 31, 120)).setTo(255);
    mask(cv::Rect(100, 191, 14, 9)).setTo(0);  // below the far foot
    disparity16(cv::Rect(100, 80, 14, 111)).setTo(7 * 16);
    disparity16(cv::Rect(114, 80, 17, 120)).setTo(8 * 16 + 8);
  }
};

TEST(LegDepthClasses, SplitsTheOverlappingLegsByTheirDisparity) {
  const FrontalLegs legs;
  const std::optional<LegDepthClasses> classes = legs.classes();
  ASSERT_TRUE(classes);
  EXPECT_DOUBLE_EQ(classes->far_disparity_px, 7.0);
  EXPECT_DOUBLE_EQ(classes->near_disparity_px, 8.5);
  // Each foot is the middle of its leg's lowest row.
  EXPECT_EQ(classes->far_foot, cv::Point(106, 190));
  EXPECT_EQ(classes->near_foot, cv::Point(122, 199));
}

TEST(LegDepthClasses, KeepsToTheLowestQuarterOfTheBody) {
  FrontalLegs legs;
  // Above the band (rows 80-169) the far leg's disparity is the near one's: it does not count.
  legs.disparity16(cv::Rect(100, 80, 14, 90)).setTo(8 * 16 + 8);
  const std::optional<LegDepthClasses> classes = legs.classes();
  ASSERT_TRUE(classes);
  EXPECT_DOUBLE_EQ(classes->far_disparity_px, 7.0);
  // Nor does a band that starts below the person's lower body (first_row) hold enough of it.
  EXPECT_FALSE(legs.classes(198));
}

TEST(LegDepthClasses, NoneForOneLegsDepthOrTooSmallAShare) {
  FrontalLegs legs;
  // Both legs at one depth, give or take a quantum of the matcher: its noise, not two legs.
  legs.disparity16(cv::Rect(100, 80, 31, 120)).setTo(8 * 16);
  legs.disparity16(cv::Rect(100, 80, 14, 120)).setTo(8 * 16 + 1);
  EXPECT_FALSE(legs.classes());
  // A far class of 2 columns in 31 (a fattened edge) is under the smallest share.
  legs.disparity16(cv::Rect(100, 80, 31, 120)).setTo(8 * 16 + 8);
  legs.disparity16(cv::Rect(100, 80, 2, 120)).setTo(7 * 16);
  EXPECT_FALSE(legs.classes());
  // Without disparities there is nothing to split; StereoBM's invalid marks are none either.
  legs.disparity16.setTo(0);
  EXPECT_FALSE(legs.classes());
  legs.stereo_options.min_disparity = 4;
  legs.disparity16(cv::Rect(100, 80, 14, 120)).setTo((legs.stereo_options.min_disparity - 1) * 16);
  legs.disparity16(cv::Rect(114, 80, 17, 120)).setTo(8 * 16 + 8);
  EXPECT_FALSE(legs.classes());
}

TEST(LegDepthClasses, RejectsMismatchedImages) {
  const FrontalLegs legs;
  const cv::Mat small = cv::Mat::zeros(120, 160, CV_16SC1);
  const stereo::DepthLookup depth(small, legs.geometry, legs.stereo_options);
  EXPECT_THROW(leg_depth_classes(legs.mask, legs.bbox, depth, 0, kHeightPx), std::exception);
}

TEST(DepthOrderedDisparities, GivesTheFarClassToTheFootBelowTheFarLeg) {
  const LegDepthClasses classes{7.0, 8.5, {106, 190}, {122, 199}};
  // Both tips on the near foot's lowest rows, one of them on the far leg's side: it is the far foot.
  const std::array<double, 2> d = depth_ordered_disparities(classes, {cv::Point2d(112, 199), cv::Point2d(124, 199)});
  EXPECT_DOUBLE_EQ(d[0], 7.0);
  EXPECT_DOUBLE_EQ(d[1], 8.5);
  const std::array<double, 2> swapped =
      depth_ordered_disparities(classes, {cv::Point2d(124, 199), cv::Point2d(112, 199)});
  EXPECT_DOUBLE_EQ(swapped[0], 8.5);
  EXPECT_DOUBLE_EQ(swapped[1], 7.0);
}

TEST(FarFootsPlace, MovesThePointOfTheNearFootFarthestFromItsLowestRow) {
  // The far leg ends at (106, 190), 9 rows above the near foot at (122, 199); both points lie on the near foot.
  const LegDepthClasses classes{7.0, 8.5, {106, 190}, {122, 199}};
  // At kHeightPx one foot's points lie within 14 px of each other, the other foot 6 px or more from them.
  EXPECT_EQ(point_on_the_far_foots_place(classes, {cv::Point2d(118, 198), cv::Point2d(124, 199)}, kHeightPx), 0u);
  EXPECT_EQ(point_on_the_far_foots_place(classes, {cv::Point2d(123, 199), cv::Point2d(117, 197)}, kHeightPx), 1u);
  // One point on each foot: nothing to move.
  EXPECT_FALSE(point_on_the_far_foots_place(classes, {cv::Point2d(106, 191), cv::Point2d(122, 199)}, kHeightPx));
  // The points 20 px apart are two feet, whatever the classes say.
  EXPECT_FALSE(point_on_the_far_foots_place(classes, {cv::Point2d(102, 199), cv::Point2d(122, 199)}, kHeightPx));
  // A point already within 6 px of the far leg's end is on the far foot.
  EXPECT_FALSE(point_on_the_far_foots_place(classes, {cv::Point2d(110, 193), cv::Point2d(120, 199)}, kHeightPx));
}

}  // namespace
}  // namespace smc::pose
