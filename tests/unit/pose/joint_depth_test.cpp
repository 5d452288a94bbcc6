// Depth of the joints from their body parts (pose/joint_depth.h) on hand-made disparity maps.
#include "pose/joint_depth.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stereo/matcher.h"
#include "unit/stereo/test_rig.h"

namespace smc::pose {
namespace {

using core::Keypoint;

class JointDepthTest : public ::testing::Test {
 protected:
  JointDepthTest() {
    mask_(cv::Rect(150, 60, 21, 60)).setTo(255);  // the torso, rows 60..119
    disparity16_(cv::Rect(150, 60, 21, 60)).setTo(to_fixed(kTorsoPx));
    // Fattened edges carry the background's disparity.
    disparity16_(cv::Rect(150, 60, 3, 60)).setTo(to_fixed(2.0));
    disparity16_(cv::Rect(168, 60, 3, 60)).setTo(to_fixed(2.0));
    trunk_.neck = cv::Point2d(160, 60);
    trunk_.waist = cv::Point2d(160, 119);
    trunk_.com = trunk_.waist;
    trunk_.height_px = 120;
    trunk_.person_disparity_px = 6.0;
  }
  static short to_fixed(double px) { return static_cast<short>(px * stereo::kDisparityScale); }
  double torso_depth_m() const { return geometry_.depth_at_disparity(kTorsoPx); }

  static constexpr double kTorsoPx = 8.5;
  stereo::RectifiedGeometry geometry_ = stereo::compute_rectified_geometry(stereo::testing::make_test_calibration());
  cv::Mat disparity16_ = cv::Mat(240, 320, CV_16SC1, cv::Scalar(-16));
  cv::Mat mask_ = cv::Mat::zeros(240, 320, CV_8UC1);
  stereo::StereoOptions stereo_options_;
  PoseOptions options_;
  TrunkInputs trunk_;
};

TEST_F(JointDepthTest, TrunkJointsTakeTheTorsoInteriorPlusTheHalfDepth) {
  const stereo::DepthLookup lookup(disparity16_, geometry_, stereo_options_, mask_);
  const JointDepth depth(options_, lookup, trunk_);
  ASSERT_TRUE(depth.centre_depth_m());
  EXPECT_NEAR(*depth.centre_depth_m(), torso_depth_m() + options_.trunk_half_depth_m, 1e-9);
  EXPECT_NEAR(depth.depth_slope_m_per_px(), 0.0, 1e-12);  // a flat torso
  // The head's own pixel (background) does not matter: it lies on the trunk's line, on its own ray, ahead of the
  // neck toward the camera (a standing person is taken to face it).
  const std::optional<cv::Point3d> head = depth.point_of(Keypoint::kHead, {160, 40});
  ASSERT_TRUE(head);
  const double height_m = trunk_.height_px * *depth.centre_depth_m() / geometry_.focal_px;
  EXPECT_NEAR(head->z, *depth.centre_depth_m() - options_.head_forward_ratio * height_m, 1e-9);
  EXPECT_LT(cv::norm(geometry_.project(*head) - cv::Point2d(160, 40)), 1e-6);
  // Standing still (no heading): the hips are not moved toward either side.
  EXPECT_NEAR(depth.point_of(Keypoint::kHipLeft, {155, 119})->z, depth.point_of(Keypoint::kHipRight, {165, 119})->z,
              1e-9);
  EXPECT_FALSE(depth.point_of(Keypoint::kHandLeft, {140, 110}).has_value());  // hands keep their own look-up
}

TEST_F(JointDepthTest, ANarrowTorsoFarAwayTakesOnlyItsCleanMiddle) {
  // A torso 24 px wide (0.3 m at 3 m): the SAD window mixes the background into 8 px inside each edge, a third of
  // the row; the middle half of the row would be one third mixed, more than the interquartile mean drops.
  mask_.setTo(0);
  disparity16_.setTo(-16);
  mask_(cv::Rect(150, 60, 24, 60)).setTo(255);
  disparity16_(cv::Rect(150, 60, 24, 60)).setTo(to_fixed(5.0));
  disparity16_(cv::Rect(158, 60, 8, 60)).setTo(to_fixed(kTorsoPx));
  trunk_.neck = cv::Point2d(161, 60);
  trunk_.waist = trunk_.com = cv::Point2d(161, 119);
  const stereo::DepthLookup lookup(disparity16_, geometry_, stereo_options_, mask_);
  const JointDepth depth(options_, lookup, trunk_);
  ASSERT_TRUE(depth.centre_depth_m());
  EXPECT_NEAR(*depth.centre_depth_m(), torso_depth_m() + options_.trunk_half_depth_m, 1e-9);
}

TEST_F(JointDepthTest, SideViewUsesTheHalfWidthAndMovesTheHipsApart) {
  trunk_.direction = core::Direction::kLeftToRight;
  trunk_.heading_xz = cv::Point2d(1.0, 0.0);  // walking toward image right
  const stereo::DepthLookup lookup(disparity16_, geometry_, stereo_options_, mask_);
  const JointDepth depth(options_, lookup, trunk_);
  ASSERT_TRUE(depth.centre_depth_m());
  EXPECT_NEAR(*depth.centre_depth_m(), torso_depth_m() + options_.trunk_half_width_m, 1e-9);
  const double left_z = depth.point_of(Keypoint::kHipLeft, {160, 119})->z;
  const double right_z = depth.point_of(Keypoint::kHipRight, {160, 119})->z;
  // Walking to the image right, the person's left side faces away from the camera.
  const double height_m = trunk_.height_px * *depth.centre_depth_m() / geometry_.focal_px;
  EXPECT_NEAR(left_z - right_z, 2.0 * options_.hip_half_width_ratio * height_m, 1e-9);
}

TEST_F(JointDepthTest, SeenFromTheSideTheHipsProjectOnTheWaistsVerticalApartByPerspective) {
  // The torso moved 70 px right of the image's centre, where perspective tells the hips apart.
  mask_.setTo(0);
  disparity16_.setTo(-16);
  mask_(cv::Rect(220, 60, 21, 60)).setTo(255);
  disparity16_(cv::Rect(220, 60, 21, 60)).setTo(to_fixed(kTorsoPx));
  trunk_.neck = cv::Point2d(230, 60);
  trunk_.waist = trunk_.com = cv::Point2d(230, 119);
  trunk_.direction = core::Direction::kLeftToRight;
  trunk_.heading_xz = cv::Point2d(1.0, 0.0);
  const stereo::DepthLookup lookup(disparity16_, geometry_, stereo_options_, mask_);
  const JointDepth depth(options_, lookup, trunk_);
  // The silhouette's edges put the hips 6 px either side of the waist; seen from the side they have its x.
  const cv::Point2d left = depth.side_joint_pixel(Keypoint::kHipLeft, {224, 119});
  const cv::Point2d right = depth.side_joint_pixel(Keypoint::kHipRight, {236, 119});
  const cv::Point3d waist = *depth.point_of(Keypoint::kWaist, trunk_.waist);
  EXPECT_NEAR(depth.point_of(Keypoint::kHipLeft, left)->x, waist.x, 1e-9);
  EXPECT_NEAR(depth.point_of(Keypoint::kHipRight, right)->x, waist.x, 1e-9);
  EXPECT_DOUBLE_EQ(left.y, 119.0);
  // Right of the image centre the nearer (right) hip projects farther right.
  ASSERT_GT(waist.x, 0.0);
  const double left_z = depth.point_of(Keypoint::kHipLeft, left)->z;
  const double right_z = depth.point_of(Keypoint::kHipRight, right)->z;
  ASSERT_LT(right_z, left_z);
  EXPECT_NEAR(right.x - left.x, geometry_.focal_px * waist.x * (1.0 / right_z - 1.0 / left_z), 1e-9);
}

TEST_F(JointDepthTest, SeenFromTheFrontTheShouldersLieTheirHalfWidthFromTheNeck) {
  trunk_.direction = core::Direction::kFrontToBack;
  trunk_.heading_xz = cv::Point2d(0.0, 1.0);  // walking away: the person's left is the image's left
  const stereo::DepthLookup lookup(disparity16_, geometry_, stereo_options_, mask_);
  const JointDepth depth(options_, lookup, trunk_);
  const cv::Point2d left = depth.side_joint_pixel(Keypoint::kShoulderLeft, {150, 62});
  const cv::Point2d right = depth.side_joint_pixel(Keypoint::kShoulderRight, {171, 62});
  const double height_m = trunk_.height_px * *depth.centre_depth_m() / geometry_.focal_px;
  const double neck_x = depth.point_of(Keypoint::kNeck, *trunk_.neck)->x;
  EXPECT_NEAR(depth.point_of(Keypoint::kShoulderLeft, left)->x, neck_x - options_.shoulder_half_width_ratio * height_m,
              1e-9);
  EXPECT_NEAR(depth.point_of(Keypoint::kShoulderRight, right)->x,
              neck_x + options_.shoulder_half_width_ratio * height_m, 1e-9);
}

TEST_F(JointDepthTest, WithoutAHeadingTheSideJointsKeepTheirPixels) {
  const stereo::DepthLookup lookup(disparity16_, geometry_, stereo_options_, mask_);
  const JointDepth depth(options_, lookup, trunk_);
  EXPECT_EQ(depth.side_joint_pixel(Keypoint::kHipLeft, {154, 119}), cv::Point2d(154, 119));
  trunk_.heading_xz = cv::Point2d(1.0, 0.0);
  const JointDepth walking(options_, lookup, trunk_);
  EXPECT_EQ(walking.side_joint_pixel(Keypoint::kKneeLeft, {154, 150}), cv::Point2d(154, 150));  // not a trunk joint
}

TEST_F(JointDepthTest, ATiltedTorsoSlopesTheTrunkJoints) {
  disparity16_(cv::Rect(153, 60, 15, 30)).setTo(to_fixed(9.0));  // upper half nearer: leaning toward the camera
  const stereo::DepthLookup lookup(disparity16_, geometry_, stereo_options_, mask_);
  const JointDepth depth(options_, lookup, trunk_);
  EXPECT_GT(depth.depth_slope_m_per_px(), 0.0);
  EXPECT_LT(depth.point_of(Keypoint::kHead, {160, 40})->z, depth.point_of(Keypoint::kWaist, {160, 119})->z);
  PoseOptions flat = options_;
  flat.max_trunk_tilt_deg = 0.0;
  EXPECT_DOUBLE_EQ(JointDepth(flat, lookup, trunk_).depth_slope_m_per_px(), 0.0);
  TrunkInputs side_view = trunk_;
  side_view.heading_xz = cv::Point2d(1.0, 0.0);  // from the side the slope is not used
  EXPECT_DOUBLE_EQ(JointDepth(options_, lookup, side_view).depth_slope_m_per_px(), 0.0);
  TrunkInputs toward = trunk_;
  toward.heading_xz = cv::Point2d(0.0, -1.0);  // seen from the front, as standing
  EXPECT_DOUBLE_EQ(JointDepth(options_, lookup, toward).depth_slope_m_per_px(), depth.depth_slope_m_per_px());
  TrunkInputs away = trunk_;
  away.heading_xz = cv::Point2d(0.0, 1.0);  // nor from the back
  EXPECT_DOUBLE_EQ(JointDepth(options_, lookup, away).depth_slope_m_per_px(), 0.0);
}

TEST_F(JointDepthTest, ATrunkSlopeBeyondAWalkersLeanIsClampedTo12Degrees) {
  // The halves' disparities say 25 degrees: a walker leans 2-4 degrees and the camera looks down by 2, so the
  // rest is the halves' stereo noise (a standing person's trunk 45 -> 40 mm in 3D on seeds 201-203 at 12, not 20).
  disparity16_(cv::Rect(153, 60, 15, 30)).setTo(to_fixed(9.0));
  const stereo::DepthLookup lookup(disparity16_, geometry_, stereo_options_, mask_);
  const JointDepth depth(options_, lookup, trunk_);
  const double centre_m =
      geometry_.depth_at_disparity(*lookup.band_disparity(*trunk_.neck, trunk_.waist, options_.torso_inner_fraction));
  const double tilt_deg = std::atan(depth.depth_slope_m_per_px() * geometry_.focal_px / centre_m) * 180.0 / CV_PI;
  EXPECT_NEAR(tilt_deg, 12.0, 1e-6);
}

// The head sits ahead of the neck the way the person faces, and the torso's slope is not carried up beyond the
// neck to it: extrapolated over the head's rows the slope was noise.
TEST_F(JointDepthTest, TheHeadSitsAheadOfTheNeckTheWayThePersonFaces) {
  disparity16_(cv::Rect(153, 60, 15, 30)).setTo(to_fixed(9.0));  // upper half nearer: leaning toward the camera
  const stereo::DepthLookup lookup(disparity16_, geometry_, stereo_options_, mask_);
  for (const double heading_z : {-1.0, 1.0}) {
    trunk_.direction = heading_z < 0 ? core::Direction::kBackToFront : core::Direction::kFrontToBack;
    trunk_.heading_xz = cv::Point2d(0.0, heading_z);
    const JointDepth depth(options_, lookup, trunk_);
    ASSERT_TRUE(depth.centre_depth_m());
    const double height_m = trunk_.height_px * *depth.centre_depth_m() / geometry_.focal_px;
    const double neck_z = depth.point_of(Keypoint::kNeck, *trunk_.neck)->z;
    const double head_z = depth.point_of(Keypoint::kHead, {160, 40})->z;
    EXPECT_NEAR(head_z - neck_z, heading_z * options_.head_forward_ratio * height_m, 1e-9) << heading_z;
  }
}

TEST_F(JointDepthTest, SeenFromTheSideTheHeadIsBlendedInAgainstAnArmInFrontOfTheTorso) {
  // The head, rows 36..59 above the neck, its centre on the torso's centre line seen from the side.
  const double head_surface_px =
      geometry_.disparity_at_depth(torso_depth_m() + options_.trunk_half_width_m - options_.head_half_width_m);
  const short head_fixed = to_fixed(head_surface_px);
  mask_(cv::Rect(154, 36, 13, 24)).setTo(255);
  disparity16_(cv::Rect(154, 36, 13, 24)).setTo(head_fixed);
  trunk_.head = cv::Point2d(160, 44);  // the band runs from the crown, row 36, to the neck
  trunk_.direction = core::Direction::kLeftToRight;
  trunk_.heading_xz = cv::Point2d(1.0, 0.0);
  const double truth_m = torso_depth_m() + options_.trunk_half_width_m;
  const double head_centre_m = geometry_.depth_at_disparity(static_cast<double>(head_fixed) / stereo::kDisparityScale) +
                               options_.head_half_width_m;
  const double blended_m = 0.5 * truth_m + 0.5 * head_centre_m;  // the side view: the full head_depth_weight
  {
    const stereo::DepthLookup lookup(disparity16_, geometry_, stereo_options_, mask_);
    EXPECT_NEAR(*JointDepth(options_, lookup, trunk_).centre_depth_m(), blended_m, 1e-9);
  }
  // The near arm swung forward covers the torso's middle: the torso alone comes out much too near.
  disparity16_(cv::Rect(153, 60, 15, 60)).setTo(to_fixed(9.5));
  const stereo::DepthLookup lookup(disparity16_, geometry_, stereo_options_, mask_);
  PoseOptions torso_only = options_;
  torso_only.head_depth_weight = 0.0;
  const double torso_error_m = truth_m - *JointDepth(torso_only, lookup, trunk_).centre_depth_m();
  const double blended_error_m = truth_m - *JointDepth(options_, lookup, trunk_).centre_depth_m();
  EXPECT_GT(torso_error_m, 0.1);
  EXPECT_NEAR(blended_error_m, 0.5 * torso_error_m + 0.5 * (truth_m - head_centre_m), 1e-9);
  // Seen from the front the head does not count (its face and hair are not the trunk's surface).
  TrunkInputs toward = trunk_;
  toward.direction = core::Direction::kBackToFront;
  toward.heading_xz = cv::Point2d(0.0, -1.0);
  EXPECT_DOUBLE_EQ(*JointDepth(options_, lookup, toward).centre_depth_m(),
                   *JointDepth(torso_only, lookup, toward).centre_depth_m());
}

TEST_F(JointDepthTest, FeetTakeTheirShinNotTheFloor) {
  mask_(cv::Rect(150, 120, 6, 60)).setTo(255);  // the legs, rows 120..179
  mask_(cv::Rect(165, 120, 6, 60)).setTo(255);
  disparity16_(cv::Rect(150, 120, 6, 60)).setTo(to_fixed(9.0));  // the image-left leg nearer
  disparity16_(cv::Rect(165, 120, 6, 60)).setTo(to_fixed(8.0));
  disparity16_(cv::Rect(140, 177, 40, 3)).setTo(to_fixed(12.0));  // the floor under the soles
  trunk_.heading_xz = cv::Point2d(0.0, -1.0);                     // walking toward the camera
  const stereo::DepthLookup lookup(disparity16_, geometry_, stereo_options_, mask_);
  const JointDepth depth(options_, lookup, trunk_);
  const std::optional<cv::Point3d> near_foot = depth.point_of(Keypoint::kFootLeft, {153, 179});
  const std::optional<cv::Point3d> far_foot = depth.point_of(Keypoint::kFootRight, {168, 179});
  ASSERT_TRUE(near_foot && far_foot);
  const double shin_m = geometry_.depth_at_disparity(9.0);
  const double height_m = trunk_.height_px * shin_m / geometry_.focal_px;
  // Interquartile mean of the band: the 3 floor rows of 15 are trimmed away.
  EXPECT_NEAR(near_foot->z, shin_m + options_.leg_half_depth_m - options_.foot_forward_ratio * height_m, 1e-9);
  EXPECT_GT(far_foot->z, near_foot->z + 0.2);
}

// Walking toward or away, a foot given its leg's depth class (pose/leg_depth_split.h) takes it instead of its shin
// band, here the near leg's, and only leg_class_offset_share of the leg's offsets (the class holds the foot itself);
// the other foot keeps its band and the whole offsets.
TEST_F(JointDepthTest, AFootGivenItsLegsDepthClassTakesItInsteadOfItsBand) {
  mask_(cv::Rect(150, 120, 20, 60)).setTo(255);  // the legs merged, rows 120..179
  disparity16_(cv::Rect(150, 120, 20, 60)).setTo(to_fixed(9.0));
  trunk_.heading_xz = cv::Point2d(0.0, -1.0);  // walking toward the camera
  trunk_.feet_disparity_px = {std::nullopt, 7.5};
  const stereo::DepthLookup lookup(disparity16_, geometry_, stereo_options_, mask_);
  const JointDepth depth(options_, lookup, trunk_);
  const std::optional<cv::Point3d> left = depth.point_of(Keypoint::kFootLeft, {153, 179});
  const std::optional<cv::Point3d> right = depth.point_of(Keypoint::kFootRight, {166, 179});
  ASSERT_TRUE(left && right);
  const auto foot_z = [&](double disparity_px, double share) {
    const double shin_m = geometry_.depth_at_disparity(disparity_px);
    return shin_m + share * (options_.leg_half_depth_m -
                             options_.foot_forward_ratio * trunk_.height_px * shin_m / geometry_.focal_px);
  };
  ASSERT_DOUBLE_EQ(options_.leg_class_offset_share, 0.5);
  EXPECT_NEAR(left->z, foot_z(9.0, 1.0), 1e-9);
  EXPECT_NEAR(right->z, foot_z(7.5, 0.5), 1e-9);

  options_.leg_class_offset_share = 1.0;  // the shin's whole offsets, as before the share
  EXPECT_NEAR(JointDepth(options_, lookup, trunk_).point_of(Keypoint::kFootRight, {166, 179})->z, foot_z(7.5, 1.0),
              1e-9);
  options_.leg_class_offset_share = 1.5;
  ASSERT_EQ(options_.validate().size(), 1u);
  EXPECT_NE(options_.validate()[0].find("leg_class_offset_share"), std::string::npos);
}

// Seen from the side a leg's surface is its side, half the leg's width in front of its axis; seen from the front, its
// front (half its depth); a diagonal view blends the two as the trunk's ellipse does.
TEST_F(JointDepthTest, LegJointsLieBehindTheirBandByTheLegsHalfDepthOrHalfWidth) {
  mask_(cv::Rect(150, 120, 6, 60)).setTo(255);  // one leg, rows 120..179
  disparity16_(cv::Rect(150, 120, 6, 60)).setTo(to_fixed(9.0));
  const stereo::DepthLookup lookup(disparity16_, geometry_, stereo_options_, mask_);
  const double shin_m = geometry_.depth_at_disparity(9.0);
  const auto knee_z = [&](const cv::Point2d& heading) {
    trunk_.heading_xz = heading;
    const std::optional<cv::Point3d> knee =
        JointDepth(options_, lookup, trunk_).point_of(Keypoint::kKneeLeft, {153, 150});
    EXPECT_TRUE(knee);
    return knee ? knee->z : 0.0;
  };
  EXPECT_NEAR(knee_z({1.0, 0.0}), shin_m + options_.leg_half_width_m, 1e-9);   // walking across
  EXPECT_NEAR(knee_z({0.0, -1.0}), shin_m + options_.leg_half_depth_m, 1e-9);  // toward the camera
  const double diagonal = std::sqrt(0.5);
  EXPECT_NEAR(knee_z({diagonal, diagonal}),
              shin_m + std::hypot(options_.leg_half_depth_m, options_.leg_half_width_m) * diagonal, 1e-9);
  // A foot walking across lies neither ahead of nor behind its shin along the ray.
  trunk_.heading_xz = cv::Point2d(1.0, 0.0);
  const std::optional<cv::Point3d> foot =
      JointDepth(options_, lookup, trunk_).point_of(Keypoint::kFootLeft, {153, 179});
  ASSERT_TRUE(foot);
  EXPECT_NEAR(foot->z, shin_m + options_.leg_half_width_m, 1e-9);
}

TEST_F(JointDepthTest, MergedLegsGiveEachFootTheDepthOfItsOwnLeg) {
  // Seen from the front the legs (8 px wide, 4 px apart) merge in the mask: each row's run spans both, its middle
  // is the gap, where the SAD window mixed them. The strip along each leg's line keeps to its leg.
  mask_(cv::Rect(148, 120, 20, 60)).setTo(255);                  // rows 120..179
  disparity16_(cv::Rect(148, 120, 8, 60)).setTo(to_fixed(9.0));  // the image-left leg nearer
  disparity16_(cv::Rect(156, 120, 4, 60)).setTo(to_fixed(8.5));
  disparity16_(cv::Rect(160, 120, 8, 60)).setTo(to_fixed(8.0));
  trunk_.com = cv::Point2d(158, 100);
  trunk_.heading_xz = cv::Point2d(0.0, -1.0);  // walking toward the camera
  const stereo::DepthLookup lookup(disparity16_, geometry_, stereo_options_, mask_);
  const auto foot_z = [&](const PoseOptions& options, Keypoint foot, const cv::Point2d& pixel) {
    const std::optional<cv::Point3d> point = JointDepth(options, lookup, trunk_).point_of(foot, pixel);
    EXPECT_TRUE(point);
    return point ? point->z : 0.0;
  };
  // A foot's point lies ahead of its shin by foot_forward_ratio of the height, toward the camera.
  const auto expected_z = [&](double shin_px) {
    const double shin_m = geometry_.depth_at_disparity(shin_px);
    return shin_m + options_.leg_half_depth_m -
           options_.foot_forward_ratio * trunk_.height_px * shin_m / geometry_.focal_px;
  };
  EXPECT_NEAR(foot_z(options_, Keypoint::kFootLeft, {152, 179}), expected_z(9.0), 1e-9);
  EXPECT_NEAR(foot_z(options_, Keypoint::kFootRight, {164, 179}), expected_z(8.0), 1e-9);
  PoseOptions run_middle = options_;
  run_middle.leg_band_half_width_ratio = 0.0;
  EXPECT_NEAR(foot_z(run_middle, Keypoint::kFootLeft, {152, 179}), expected_z(8.5), 1e-9);
  EXPECT_NEAR(foot_z(run_middle, Keypoint::kFootRight, {164, 179}), expected_z(8.5), 1e-9);
}

TEST(JointDepthOptionsTest, OutOfRangeTunablesAreNamed) {
  PoseOptions options;
  options.trunk_half_width_m = -0.1;
  options.torso_inner_fraction = 0.0;
  const std::vector<std::string> errors = options.validate();
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_NE(errors[0].find("torso_inner_fraction"), std::string::npos);
  EXPECT_NE(errors[1].find("trunk_half_width_m"), std::string::npos);
}

}  // namespace
}  // namespace smc::pose
