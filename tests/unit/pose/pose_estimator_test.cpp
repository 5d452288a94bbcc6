#include "pose/pose_estimator.h"

#include <gtest/gtest.h>

#include <array>
#include <opencv2/imgproc.hpp>

#include "core/check.h"
#include "segment/silhouette.h"
#include "unit/pose/figures.h"
#include "unit/segment/test_geometry.h"

namespace smc::pose {
namespace {

using core::Direction;
using core::Keypoint;

constexpr double kPersonPx = 8.375;             // 3.5 m from a 12 cm, f = 246 px rig, in 1/16 px steps
constexpr double kStickFigureHeightPx = 162.0;  // the stick figure's extent along its principal axis

class PoseFixture : public ::testing::Test {
 protected:
  // The person of mask at disparity_px, and the depth look-up over the fixture's disparity (constant at
  // disparity_px unless set).
  void prepare(const cv::Mat& mask, double disparity_px = kPersonPx) {
    person_ = segment::silhouette_from_mask(mask, disparity_px, geometry_);
    if (disparity_.empty()) disparity_ = test::constant_disparity(geometry_.image_size, disparity_px);
    depth_.emplace(disparity_, geometry_, stereo::StereoOptions{}, person_.mask);
  }

  // Hand-made silhouettes keep their soles (no floor was removed) and have no SAD fattening: the feet stay
  // where they are drawn.
  static PoseOptions hand_made(PoseOptions options = {}) {
    options.foot_drop_ratio = 0.0;
    options.foot_inset_block_ratio = 0.0;
    return options;
  }

  core::Skeleton estimate(const cv::Mat& mask, const PoseOptions& options = {},
                          Direction direction = Direction::kStationary) {
    prepare(mask);
    return PoseEstimator(hand_made(options)).estimate(person_, *depth_, direction);
  }

  // As the segmentation gives it: the mask, and feet_mask with the rows the floor removal took restored (a
  // hand-made silhouette: no SAD fattening to move the feet in from).
  core::Skeleton estimate_with_feet(const cv::Mat& mask, const cv::Mat& feet_mask) {
    prepare(mask);
    person_.feet_mask = feet_mask;
    person_.feet_bbox = cv::boundingRect(feet_mask);
    return PoseEstimator(hand_made()).estimate(person_, *depth_, Direction::kStationary);
  }

  // mask moved left until its box starts at the matchable area's left edge: a person first seen there walks in.
  cv::Mat at_matchable_left_edge(const cv::Mat& mask) const {
    const cv::Rect matchable = stereo::matchable_area(geometry_.image_size, stereo::StereoOptions{}, kPersonPx);
    const int shift_px = cv::boundingRect(mask).x - matchable.x;
    cv::Mat moved = cv::Mat::zeros(mask.size(), CV_8UC1);
    mask.colRange(shift_px, mask.cols).copyTo(moved.colRange(0, mask.cols - shift_px));
    return moved;
  }

  // The skeleton of a track's first frame (no heading measured yet) of the person in mask.
  core::Skeleton first_frame(const cv::Mat& mask, const PoseOptions& options) {
    prepare(mask);
    SideKeepers keepers;
    return PoseEstimator(options).estimate(person_, *depth_, Direction::kStationary, &keepers);
  }

  PoseOptions forced(int level) const {
    PoseOptions options;
    options.model_level = level;
    return options;
  }

  // Every found key point lies in the silhouette's box grown by 2 px, and exactly the level's points are found.
  void expect_consistent(const core::Skeleton& s) const {
    const std::span<const Keypoint> expected = core::keypoints_of_level(s.model_level);
    cv::Rect2d near_box(person_.bbox);
    near_box = cv::Rect2d(near_box.x - 2, near_box.y - 2, near_box.width + 4, near_box.height + 4);
    for (int i = 0; i < core::kKeypointCount; ++i) {
      const auto k = static_cast<Keypoint>(i);
      const bool in_level = std::find(expected.begin(), expected.end(), k) != expected.end();
      EXPECT_EQ(s[k].found, in_level) << core::name_of(k) << " at level " << s.model_level;
      if (s[k].found) {
        EXPECT_TRUE(near_box.contains(s[k].pixel)) << core::name_of(k) << " " << s[k].pixel;
      }
    }
  }

  // Distance from p to the nearest silhouette pixel (0 inside).
  double distance_to_mask(const cv::Point2d& p) const {
    cv::Mat outside, distance;
    cv::bitwise_not(person_.mask, outside);
    cv::distanceTransform(outside, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    const cv::Point q(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    return distance.at<float>(q);
  }

  stereo::RectifiedGeometry geometry_ = test::make_geometry();
  cv::Mat disparity_;
  segment::Silhouette person_;
  std::optional<stereo::DepthLookup> depth_;
};

TEST_F(PoseFixture, NoPersonIsLevelZero) {
  const core::Skeleton s = estimate(cv::Mat::zeros(test::kImageSize, CV_8UC1));
  EXPECT_EQ(s.model_level, 0);
  for (const core::KeypointEstimate& e : s.points) EXPECT_FALSE(e.found);
}

TEST_F(PoseFixture, StickFigureGivesLevelFiveWithEveryJointInside) {
  const test::StickFigure figure;
  const core::Skeleton s = estimate(test::draw_stick_figure(figure));
  ASSERT_EQ(s.model_level, 5);
  expect_consistent(s);
  for (const Keypoint k : {Keypoint::kHead, Keypoint::kNeck, Keypoint::kWaist, Keypoint::kHipLeft, Keypoint::kHipRight,
                           Keypoint::kFootLeft, Keypoint::kFootRight}) {
    EXPECT_LE(distance_to_mask(s[k].pixel), 1.0) << core::name_of(k) << " " << s[k].pixel;
  }
}

TEST_F(PoseFixture, HeadOfAStickFigureIsNearTheHeadCentre) {
  const test::StickFigure figure;
  const core::Skeleton s = estimate(test::draw_stick_figure(figure));
  ASSERT_GE(s.model_level, 3);
  // The top is found exactly; the centre is top + head_offset_ratio * body height (0.072 * 162 = 11.7 px
  // against the drawn head's 12 px semi-axis).
  EXPECT_NEAR(s[Keypoint::kHead].pixel.x, figure.head_centre.x, 1.0);
  EXPECT_NEAR(s[Keypoint::kHead].pixel.y, figure.head_centre.y, 2.5);
  // The neck at neck_ratio of the way from the centre of mass (the report's waist) to the head; the report's 75 %.
  PoseOptions report;
  report.neck_ratio = 0.75;
  const cv::Mat mask = test::draw_stick_figure(figure);
  const core::Skeleton r = estimate(mask, report);
  const cv::Moments m = cv::moments(mask, true);
  const cv::Point2d centre(m.m10 / m.m00, m.m01 / m.m00), head = r[Keypoint::kHead].pixel;
  EXPECT_LT(cv::norm(r[Keypoint::kNeck].pixel - (centre + 0.75 * (head - centre))), 1e-6);
}

TEST_F(PoseFixture, HeadIsFoundFromTheCrownBesideAFattenedShoulder) {
  // SAD fattening into a plain background beside a near person's shoulder: a hump up to 12 px below the head's
  // top tilts the upper body's axis toward it. The head is still the blob under the crown.
  const test::StickFigure figure;
  cv::Mat mask = test::draw_stick_figure(figure);
  cv::rectangle(mask, cv::Rect(168, 50, 30, 82), cv::Scalar(255), cv::FILLED);
  const core::Skeleton s = estimate(mask);
  ASSERT_GE(s.model_level, 3);
  EXPECT_NEAR(s[Keypoint::kHead].pixel.x, figure.head_centre.x, 1.5);
  EXPECT_NEAR(s[Keypoint::kHead].pixel.y, figure.head_centre.y, 2.5);
}

TEST_F(PoseFixture, HeadIsFoundAboveTheTopRowsTheMaskLost) {
  // Far away a dark, plain head top gets a disparity between the background's and the person's, below the band:
  // the mask stops short of the head (drawn rows 38..62), but the disparity above it still rises over the
  // background's (the back wall's, 9 m away).
  const test::StickFigure figure;
  const cv::Mat whole = test::draw_stick_figure(figure);
  constexpr double kBackgroundPx = 3.3;
  const auto head_y = [&](int lost_rows, double lost_disparity_px, double lost_crown_share) {
    cv::Mat cut = whole.clone();
    cut.rowRange(0, figure.top() + lost_rows).setTo(0);
    disparity_ = test::constant_disparity(geometry_.image_size, kBackgroundPx);
    disparity_.setTo(test::to_fixed(kPersonPx), whole);
    cv::Mat lost_rows_of_head = cv::Mat::zeros(whole.size(), CV_8UC1);
    whole.rowRange(0, figure.top() + lost_rows).copyTo(lost_rows_of_head.rowRange(0, figure.top() + lost_rows));
    disparity_.setTo(test::to_fixed(lost_disparity_px), lost_rows_of_head);
    PoseOptions options;
    options.lost_crown_share = lost_crown_share;
    const core::Skeleton s = estimate(cut, options);
    EXPECT_GE(s.model_level, 3);
    return s[Keypoint::kHead].pixel.y;
  };
  EXPECT_NEAR(head_y(8, 6.0, 0.3), figure.head_centre.y, 2.5);
  EXPECT_GT(head_y(8, 6.0, 0.0), figure.head_centre.y + 4.0);  // from the mask's top: too low
  // Rows at the background's disparity above the mask are background: the head stays under the mask's top.
  EXPECT_GT(head_y(8, kBackgroundPx, 0.3), figure.head_centre.y + 4.0);
}

TEST_F(PoseFixture, WaistIsTheCentreOfMass) {
  // The report's waist (eq. 3.1, 3.2) when the offset toward the hips and the stature's ratio are off.
  const cv::Mat mask = test::draw_stick_figure();
  PoseOptions options;
  options.waist_offset_ratio = 0.0;
  options.waist_height_ratio = 0.0;
  const core::Skeleton s = estimate(mask, options);
  const cv::Moments m = cv::moments(mask, true);
  EXPECT_NEAR(s[Keypoint::kWaist].pixel.x, m.m10 / m.m00, 1e-6);
  EXPECT_NEAR(s[Keypoint::kWaist].pixel.y, m.m01 / m.m00, 1e-6);
}

TEST_F(PoseFixture, WaistOffsetRaisesTheCentreOfMassAlongTheBodyInSideViews) {
  const cv::Mat mask = test::draw_stick_figure();
  PoseOptions options;
  options.waist_offset_ratio = 0.05;
  options.waist_height_ratio = 0.0;
  options.waist_lean_ratio = 0.0;
  const core::Skeleton s = estimate(mask, options, Direction::kLeftToRight);
  ASSERT_EQ(s.model_level, 5);
  const cv::Moments m = cv::moments(mask, true);
  const double height_px = 199 - test::StickFigure{}.top() + 1;  // the upright figure's extent
  EXPECT_NEAR(s[Keypoint::kWaist].pixel.x, m.m10 / m.m00, 0.5);
  EXPECT_NEAR(s[Keypoint::kWaist].pixel.y, m.m01 / m.m00 - 0.05 * height_px, 0.5);
  // Seen from the front the centre of mass is at hip height already: no offset.
  EXPECT_NEAR(estimate(mask, options, Direction::kBackToFront)[Keypoint::kWaist].pixel.y, m.m01 / m.m00, 1e-6);
  // Level 1 keeps the report's centre of mass: there is no axis to raise it along.
  options.model_level = 1;
  EXPECT_NEAR(estimate(mask, options, Direction::kLeftToRight)[Keypoint::kWaist].pixel.y, m.m01 / m.m00, 1e-6);
}

TEST_F(PoseFixture, WaistLiesAtTheHipJointsShareOfTheStature) {
  // waist_height_ratio of the way from the crown (row 38) to the soles (row 199), seen from any side, and the
  // hips on its row; the centroid only gives the column.
  const test::StickFigure figure;
  const cv::Mat mask = test::draw_stick_figure(figure);
  PoseOptions options;
  options.waist_height_ratio = 0.473;
  const double expected_row = figure.top() + 0.473 * (199 - figure.top());
  const cv::Moments m = cv::moments(mask, true);
  for (const Direction direction : {Direction::kStationary, Direction::kLeftToRight, Direction::kBackToFront}) {
    SCOPED_TRACE(static_cast<int>(direction));
    const core::Skeleton s = estimate(mask, options, direction);
    ASSERT_EQ(s.model_level, 5);
    EXPECT_NEAR(s[Keypoint::kWaist].pixel.y, expected_row, 1e-9);
    if (direction != Direction::kLeftToRight) {  // side views move it back by the trunk's lean
      EXPECT_NEAR(s[Keypoint::kWaist].pixel.x, m.m10 / m.m00, 1e-6);
    }
    for (const Keypoint k : {Keypoint::kHipLeft, Keypoint::kHipRight}) {
      EXPECT_NEAR(s[k].pixel.y, expected_row, 0.5) << core::name_of(k);
    }
  }
  // A hand raised beside the head is not the crown: the waist keeps its row.
  cv::Mat waving = mask.clone();
  cv::rectangle(waving, cv::Rect(172, 62, 20, 5), cv::Scalar(255), cv::FILLED);  // the upper arm, out sideways
  cv::rectangle(waving, cv::Rect(188, 15, 5, 52), cv::Scalar(255), cv::FILLED);  // the forearm, up to row 15
  const core::Skeleton raised = estimate(waving, options);
  ASSERT_GE(raised.model_level, 2);
  EXPECT_NEAR(raised[Keypoint::kWaist].pixel.y, expected_row, 1e-9);
}

TEST_F(PoseFixture, WaistAndHipsMoveBackAgainstTheWalkingDirectionInSideViews) {
  // The trunk's forward lean puts the centre of mass ahead of the pelvis: waist and hips move back by
  // waist_lean_ratio of the height, against the direction of travel, the neck stays on the line from the moved
  // waist to the head, and nothing else moves.
  const cv::Mat mask = test::draw_stick_figure();
  PoseOptions upright;
  upright.waist_lean_ratio = 0.0;
  PoseOptions leaning;
  leaning.waist_lean_ratio = 0.02;
  const double height_px = 199 - test::StickFigure{}.top() + 1;
  for (const Direction direction : {Direction::kLeftToRight, Direction::kRightToLeft}) {
    SCOPED_TRACE(static_cast<int>(direction));
    const core::Skeleton a = estimate(mask, upright, direction), b = estimate(mask, leaning, direction);
    ASSERT_EQ(b.model_level, 5);
    const double back = direction == Direction::kLeftToRight ? -1.0 : 1.0;
    for (const Keypoint k : {Keypoint::kWaist, Keypoint::kHipLeft, Keypoint::kHipRight}) {
      EXPECT_NEAR(b[k].pixel.x - a[k].pixel.x, back * 0.02 * height_px, 0.01) << core::index_of(k);  // axis extent
      EXPECT_DOUBLE_EQ(b[k].pixel.y, a[k].pixel.y);
    }
    for (const Keypoint k : {Keypoint::kHead, Keypoint::kFootLeft, Keypoint::kFootRight}) {
      EXPECT_EQ(b[k].pixel, a[k].pixel) << core::index_of(k);
    }
    const cv::Point2d on_line =
        b[Keypoint::kWaist].pixel + (b[Keypoint::kHead].pixel - b[Keypoint::kWaist].pixel) * leaning.neck_ratio;
    EXPECT_NEAR(cv::norm(b[Keypoint::kNeck].pixel - on_line), 0.0, 1e-9);
    EXPECT_NEAR(b[Keypoint::kNeck].pixel.x - a[Keypoint::kNeck].pixel.x,
                back * (1.0 - leaning.neck_ratio) * 0.02 * height_px, 0.01);
  }
  // Facing or backing the camera there is no lean across the image.
  EXPECT_EQ(estimate(mask, leaning, Direction::kBackToFront)[Keypoint::kWaist].pixel,
            estimate(mask, upright, Direction::kBackToFront)[Keypoint::kWaist].pixel);
}

TEST_F(PoseFixture, FeetOfAStickFigureAreAtItsFeet) {
  const test::StickFigure figure;
  const core::Skeleton s = estimate(test::draw_stick_figure(figure));  // stationary: left at larger x
  ASSERT_GE(s.model_level, 4);
  // The extreme pixel is the outer corner of the sole; the refinement, the centroid of the foot's lowest
  // foot_height_ratio rows near it, pulls it toward the leg's centre and half that height above the sole.
  const cv::Point2d above_sole(0.0, 0.5 * PoseOptions{}.foot_height_ratio * kStickFigureHeightPx);
  EXPECT_LE(cv::norm(s[Keypoint::kFootRight].pixel - (cv::Point2d(figure.left_foot_centre) - above_sole)), 2.5)
      << s[Keypoint::kFootRight].pixel;
  EXPECT_LE(cv::norm(s[Keypoint::kFootLeft].pixel - (cv::Point2d(figure.right_foot_centre) - above_sole)), 2.5)
      << s[Keypoint::kFootLeft].pixel;
}

TEST_F(PoseFixture, FeetComeFromTheMaskWithTheFeetRestored) {
  // The floor removal took the lowest rows of the legs from the mask; the segmentation gives them back in
  // feet_mask, where the feet are searched; everything else still comes from the mask.
  const test::StickFigure figure;
  const cv::Mat whole = test::draw_stick_figure(figure);
  cv::Mat cut = whole.clone();
  constexpr int kCutRows = 10;
  cut.rowRange(figure.left_foot_centre.y + 1 - kCutRows, cut.rows).setTo(0);
  const core::Skeleton from_whole = estimate(whole);
  const core::Skeleton from_cut = estimate(cut);
  ASSERT_GE(from_whole.model_level, 4);
  ASSERT_GE(from_cut.model_level, 4);
  EXPECT_GT(from_whole[Keypoint::kFootLeft].pixel.y - from_cut[Keypoint::kFootLeft].pixel.y, kCutRows - 1.0);

  const core::Skeleton restored = estimate_with_feet(cut, whole);
  ASSERT_GE(restored.model_level, 4);
  // Within a pixel: the centroid's radius and rows scale with the body height, the (shorter) mask's.
  for (const Keypoint k : {Keypoint::kFootLeft, Keypoint::kFootRight}) {
    EXPECT_LT(cv::norm(restored[k].pixel - from_whole[k].pixel), 1.0) << core::name_of(k);
  }
  // The waist's column is the mask's centroid's; its row reaches down to the restored soles.
  EXPECT_DOUBLE_EQ(restored[Keypoint::kWaist].pixel.x, from_cut[Keypoint::kWaist].pixel.x);
  EXPECT_DOUBLE_EQ(restored[Keypoint::kWaist].pixel.y, from_whole[Keypoint::kWaist].pixel.y);
  EXPECT_GT(from_whole[Keypoint::kWaist].pixel.y - from_cut[Keypoint::kWaist].pixel.y, 4.0);
}

TEST_F(PoseFixture, SeenFromTheFrontTheFeetMoveInwardOffTheFattenedEdges) {
  const test::StickFigure figure;
  const cv::Mat mask = test::draw_stick_figure(figure);
  PoseOptions fattened;  // as a matched silhouette: its edges lie half a SAD window out
  fattened.foot_drop_ratio = 0.0;
  const double inset_px = fattened.foot_inset_block_ratio * stereo::StereoOptions{}.block_size;
  for (const Direction direction : {Direction::kStationary, Direction::kFrontToBack, Direction::kLeftToRight}) {
    const core::Skeleton drawn = estimate(mask, {}, direction);  // the fixture's hand-made options: no inset
    const core::Skeleton moved = PoseEstimator(fattened).estimate(person_, *depth_, direction);
    ASSERT_GE(moved.model_level, 4);
    // Seen from the front or the back each foot moves toward the other; walking across nothing moves.
    const double shift = direction == Direction::kLeftToRight ? 0.0 : inset_px;
    for (const Keypoint k : {Keypoint::kFootLeft, Keypoint::kFootRight}) {
      const double inward = drawn[k].pixel.x < 160 ? 1.0 : -1.0;
      EXPECT_NEAR(moved[k].pixel.x - drawn[k].pixel.x, inward * shift, 1e-9) << core::name_of(k);
      EXPECT_DOUBLE_EQ(moved[k].pixel.y, drawn[k].pixel.y);
    }
  }
}

TEST_F(PoseFixture, SideViewsMoveTheTrailingFootAhead) {
  const cv::Mat mask = test::draw_stick_figure();
  PoseOptions none;
  none.trailing_foot_ahead_ratio = 0.0;
  const auto feet_x = [](const core::Skeleton& s) {
    const double a = s[Keypoint::kFootLeft].pixel.x, b = s[Keypoint::kFootRight].pixel.x;
    return std::pair(std::min(a, b), std::max(a, b));
  };
  const auto [back, front] = feet_x(estimate(mask, none, Direction::kLeftToRight));
  const double shift_px = PoseOptions{}.trailing_foot_ahead_ratio * kStickFigureHeightPx;
  // Walking toward larger x the trailing foot is the one at the smaller x; the leading foot stays.
  const auto [back_moved, front_kept] = feet_x(estimate(mask, PoseOptions{}, Direction::kLeftToRight));
  EXPECT_NEAR(back_moved - back, shift_px, 0.5);
  EXPECT_DOUBLE_EQ(front_kept, front);
  // Walking toward smaller x it is the one at the larger x, moved toward smaller x.
  const auto [front_rl, back_rl] = feet_x(estimate(mask, none, Direction::kRightToLeft));
  const auto [front_kept_rl, back_moved_rl] = feet_x(estimate(mask, PoseOptions{}, Direction::kRightToLeft));
  EXPECT_DOUBLE_EQ(front_kept_rl, front_rl);
  EXPECT_NEAR(back_rl - back_moved_rl, shift_px, 0.5);
  // Facing the camera neither foot trails.
  EXPECT_EQ(feet_x(estimate(mask, PoseOptions{}, Direction::kFrontToBack)),
            feet_x(estimate(mask, none, Direction::kFrontToBack)));
}

TEST_F(PoseFixture, FeetOfAnInvertedVAreAtItsTips) {
  const cv::Point tip_left(125, 200), tip_right(195, 200);
  PoseOptions options;
  options.model_level = 4;
  const core::Skeleton s = estimate(test::draw_inverted_v(tip_left, tip_right), options, Direction::kFrontToBack);
  ASSERT_EQ(s.model_level, 4);  // the apex is the "head"; the centre of mass lies between the legs
  expect_consistent(s);
  // Refined within 0.05 body heights of the tips, moved up toward the leg (front_to_back: left at smaller x).
  const double radius = 0.05 * person_.bbox.height + 1.0;
  EXPECT_LE(cv::norm(s[Keypoint::kFootLeft].pixel - cv::Point2d(tip_left)), radius);
  EXPECT_LE(cv::norm(s[Keypoint::kFootRight].pixel - cv::Point2d(tip_right)), radius);
  EXPECT_LT(s[Keypoint::kFootLeft].pixel.y, tip_left.y);
  EXPECT_LT(s[Keypoint::kFootRight].pixel.y, tip_right.y);
}

TEST_F(PoseFixture, ARaisedArmDoesNotTurnTheHeadSearchAway) {
  // Waving: an arm raised up and out turns the upper body's principal axis far from vertical, and a march
  // along it would leave the torso through the shoulder (report 3.4's rule alone misses the head).
  const test::StickFigure figure;
  cv::Mat mask = test::draw_stick_figure(figure);
  cv::line(mask, {150, 66}, {112, 34}, cv::Scalar(255), 7);  // shoulder to hand, above the head's top
  const core::Skeleton s = estimate(mask);
  ASSERT_GE(s.model_level, 3);
  EXPECT_NEAR(s[Keypoint::kHead].pixel.x, figure.head_centre.x, 4.0) << s[Keypoint::kHead].pixel;
  EXPECT_NEAR(s[Keypoint::kHead].pixel.y, figure.head_centre.y, 4.0) << s[Keypoint::kHead].pixel;
  // The hips stay level: scanned across the legs' axis, not the arm-turned whole-body axis.
  ASSERT_EQ(s.model_level, 5);
  EXPECT_NEAR(s[Keypoint::kHipLeft].pixel.y, s[Keypoint::kHipRight].pixel.y, 2.0);
}

TEST_F(PoseFixture, HipsAreInsideTheTorsoOnBothSides) {
  const test::StickFigure figure;
  const core::Skeleton s = estimate(test::draw_stick_figure(figure));
  ASSERT_EQ(s.model_level, 5);
  const cv::Point2d left = s[Keypoint::kHipLeft].pixel, right = s[Keypoint::kHipRight].pixel;
  EXPECT_GT(left.x, right.x);  // facing the camera
  // Torso columns 148..172: the edges moved hip_inward_ratio of the way in toward the centre of mass.
  const double waist_x = s[Keypoint::kWaist].pixel.x;
  const double inward = PoseOptions{}.hip_inward_ratio;
  EXPECT_NEAR(right.x, 148 + inward * (waist_x - 148), 1.0);
  EXPECT_NEAR(left.x, 172 + inward * (waist_x - 172), 1.0);
  EXPECT_NEAR(left.y, s[Keypoint::kWaist].pixel.y, 0.5);  // on the scan through the centre of mass
  EXPECT_NEAR(right.y, s[Keypoint::kWaist].pixel.y, 0.5);
  EXPECT_TRUE(figure.torso.contains(cv::Point(left)));
  EXPECT_TRUE(figure.torso.contains(cv::Point(right)));
}

TEST_F(PoseFixture, LegsCutOffByTheFrameFallBackToLevelThree) {
  // Shifted down by 60 px, the legs leave the image: the farthest pixels lie on its last row.
  const core::Skeleton s = estimate(test::draw_stick_figure({}, 60));
  EXPECT_EQ(s.model_level, 3);
  expect_consistent(s);
  EXPECT_EQ(s[Keypoint::kLowerEnd].pixel.y, 239);
}

TEST_F(PoseFixture, FeetTooCloseToTheWaistFallBackToLevelThree) {
  PoseOptions options;
  options.min_leg_ratio = 0.6;  // the drawn legs are shorter than 0.6 of the body height below the waist
  const core::Skeleton s = estimate(test::draw_stick_figure(), options);
  EXPECT_EQ(s.model_level, 3);
  expect_consistent(s);
  // Level 3's lower bone ends at the lowest row, at the lower body's centroid column.
  EXPECT_EQ(s[Keypoint::kLowerEnd].pixel.y, 199);
  EXPECT_NEAR(s[Keypoint::kLowerEnd].pixel.x, 160, 1.0);
}

TEST_F(PoseFixture, NoCentreOfMassInsideMeansNoHipsLevelFour) {
  const core::Skeleton s = estimate(test::draw_inverted_v());
  EXPECT_EQ(s.model_level, 4);
  expect_consistent(s);
}

TEST_F(PoseFixture, DiscIsLevelOne) {
  const core::Skeleton s = estimate(test::draw_disc());
  ASSERT_EQ(s.model_level, 1);
  expect_consistent(s);
  // A vertical bar through the centre of mass from the highest to the lowest row.
  EXPECT_NEAR(s[Keypoint::kAxisTop].pixel.x, 160, 0.01);
  EXPECT_EQ(s[Keypoint::kAxisTop].pixel.y, 80);
  EXPECT_NEAR(s[Keypoint::kAxisBottom].pixel.x, 160, 0.01);
  EXPECT_EQ(s[Keypoint::kAxisBottom].pixel.y, 160);
}

TEST_F(PoseFixture, ASquatBlobWhoseLegsTheFloorRemovalTookGetsItsAxisFromTheRestoredLegs) {
  // Far away the floor removal can take a walker's lower legs: what is left is not elongated enough for the
  // report's principal axis, the silhouette with its restored legs is.
  cv::Mat squat = cv::Mat::zeros(geometry_.image_size, CV_8UC1);
  squat(cv::Rect(140, 60, 40, 50)).setTo(255);
  cv::Mat with_legs = squat.clone();
  with_legs(cv::Rect(145, 110, 8, 50)).setTo(255);
  with_legs(cv::Rect(167, 110, 8, 50)).setTo(255);
  ASSERT_EQ(estimate(squat).model_level, 1);

  const core::Skeleton s = estimate_with_feet(squat, with_legs);
  EXPECT_GE(s.model_level, 2);
  // The bone itself still runs along the silhouette (vertical here), over its own rows.
  EXPECT_NEAR(s[Keypoint::kAxisTop].pixel.x, s[Keypoint::kAxisBottom].pixel.x, 0.5);
  EXPECT_LE(s[Keypoint::kAxisBottom].pixel.y, 110.0);
}

TEST_F(PoseFixture, HorizontalBarIsLevelTwoAlongItsAxis) {
  const core::Skeleton s = estimate(test::draw_horizontal_bar());
  ASSERT_EQ(s.model_level, 2);  // elongated, but no head above the waist
  expect_consistent(s);
  // The bone spans the bar's extent along its (horizontal) principal axis.
  const cv::Point2d a = s[Keypoint::kAxisTop].pixel, b = s[Keypoint::kAxisBottom].pixel;
  EXPECT_NEAR(std::min(a.x, b.x), 80, 0.5);
  EXPECT_NEAR(std::max(a.x, b.x), 239, 0.5);
  EXPECT_NEAR(a.y, 121.5, 0.5);
  EXPECT_NEAR(b.y, 121.5, 0.5);
}

TEST_F(PoseFixture, ForcedLevelsAreRespected) {
  const cv::Mat mask = test::draw_stick_figure();
  for (int level = 1; level <= 5; ++level) {
    const core::Skeleton s = estimate(mask, forced(level));
    EXPECT_EQ(s.model_level, level);
    expect_consistent(s);
  }
  // Level 2 on the upright figure: a bone along the vertical axis from the head top to the feet.
  const core::Skeleton two = estimate(mask, forced(2));
  EXPECT_NEAR(two[Keypoint::kAxisTop].pixel.y, test::StickFigure{}.top(), 1.5);
  EXPECT_NEAR(two[Keypoint::kAxisBottom].pixel.y, 199, 1.5);
}

TEST_F(PoseFixture, ForcedLevelFallsBackWhenItsInputsAreMissing) {
  const core::Skeleton s = estimate(test::draw_disc(), forced(5));
  EXPECT_EQ(s.model_level, 1);
  expect_consistent(s);
}

TEST_F(PoseFixture, LeftAndRightFollowTheMovementDirection) {
  const test::StickFigure figure;
  const cv::Mat mask = test::draw_stick_figure(figure);
  // The image-right leg is nearer the camera (larger disparity): a person seen from their side.
  disparity_ = test::constant_disparity(geometry_.image_size, kPersonPx);
  disparity_(cv::Rect(160, 132, 160, 108)).setTo(test::to_fixed(kPersonPx + 0.5));
  auto foot_left_x = [&](Direction d) { return estimate(mask, {}, d)[Keypoint::kFootLeft].pixel.x; };
  EXPECT_GT(foot_left_x(Direction::kBackToFront), 160);  // toward the camera: left at larger x
  EXPECT_GT(foot_left_x(Direction::kStationary), 160);   // assumed facing the camera
  EXPECT_LT(foot_left_x(Direction::kFrontToBack), 160);  // away: left at smaller x
  EXPECT_LT(foot_left_x(Direction::kLeftToRight), 160);  // the farther (image-left) foot is the left
  EXPECT_GT(foot_left_x(Direction::kRightToLeft), 160);  // the farther foot is the right
  const core::Skeleton s = estimate(mask, {}, Direction::kRightToLeft);
  EXPECT_GT(s[Keypoint::kFootRight].position_m.z, s[Keypoint::kFootLeft].position_m.z);
}

TEST_F(PoseFixture, ATrackedPersonWhoDoesNotWalkIsLabelledAsFacingTheCamera) {
  // The direction class says left to right (a standing person's raised arm shifts the centre of mass), but the
  // person's track does not move: the sides are those of a person facing the camera, not the depth rule's.
  const test::StickFigure figure;
  const cv::Mat mask = test::draw_stick_figure(figure);
  disparity_ = test::constant_disparity(geometry_.image_size, kPersonPx);
  disparity_(cv::Rect(160, 132, 160, 108)).setTo(test::to_fixed(kPersonPx + 0.5));
  estimate(mask);  // fills person_ and depth_
  SideKeepers keepers;
  const PoseEstimator estimator{PoseOptions{}};
  for (int frame = 0; frame < 10; ++frame) {
    const core::Skeleton s = estimator.estimate(person_, *depth_, Direction::kLeftToRight, &keepers);
    ASSERT_TRUE(s[Keypoint::kFootLeft].found && s[Keypoint::kHipLeft].found);
    EXPECT_GT(s[Keypoint::kFootLeft].pixel.x, s[Keypoint::kFootRight].pixel.x) << "frame " << frame;
    EXPECT_GT(s[Keypoint::kHipLeft].pixel.x, s[Keypoint::kHipRight].pixel.x) << "frame " << frame;
  }
}

TEST_F(PoseFixture, WalkingAwayNearTheCameraTheFarFootEndsItsOwnLeg) {
  // Seen from the back, 162 px tall: the near (image-left) leg to the floor, its foot fattened under the far leg;
  // the far (image-right) leg's foot, forward, ends higher. Eq. 3.8/3.9 put both tips on the near foot.
  test::StickFigure figure;
  figure.left_foot_centre = {152, 199};
  figure.right_foot_centre = {170, 180};
  cv::Mat mask = test::draw_stick_figure(figure);
  cv::rectangle(mask, cv::Rect(144, 192, 28, 8), cv::Scalar(255), cv::FILLED);  // tips 27 px apart: one foot
  const auto far_foot_found = [](const core::Skeleton& s) {
    for (const Keypoint k : {Keypoint::kFootLeft, Keypoint::kFootRight}) {
      if (s[k].found && cv::norm(s[k].pixel - cv::Point2d(170, 180)) < 5.0) return true;
    }
    return false;
  };
  EXPECT_FALSE(far_foot_found(estimate(mask)));  // no heading: the eq. 3.8/3.9 tips
  // Walking away, 5 cm a frame: once the heading is measured the legs are split at their gap.
  const PoseEstimator estimator{hand_made()};
  SideKeepers keepers;
  core::Skeleton last;
  for (int frame = 0; frame < 8; ++frame) {
    const double disparity_px = geometry_.disparity_at_depth(3.5 + 0.05 * frame);
    disparity_ = test::constant_disparity(geometry_.image_size, disparity_px);
    prepare(mask, disparity_px);
    last = estimator.estimate(person_, *depth_, Direction::kFrontToBack, &keepers);
  }
  EXPECT_TRUE(far_foot_found(last)) << last[Keypoint::kFootLeft].pixel << " " << last[Keypoint::kFootRight].pixel;
  EXPECT_TRUE(keepers.heading.heading());
}

TEST_F(PoseFixture, AWalkerFirstSeenAtTheViewsEdgeIsSeenFromTheSideInDepth) {
  // The first frame of a track, no heading measured yet. At the matchable area's left edge the person is
  // assumed to walk in: the trunk's centre line lies its half width behind the surface, as seen from the side.
  // Inside the view they are taken to face the camera: its half depth.
  PoseOptions options = hand_made();
  options.head_depth_weight = 0.0;  // the torso's band alone: the same offset for the waist in both views
  const cv::Mat inside = test::draw_stick_figure();
  const auto first_frame_waist_z = [&](const cv::Mat& mask) {
    const core::Skeleton s = first_frame(mask, options);
    EXPECT_TRUE(s[Keypoint::kWaist].found);
    return s[Keypoint::kWaist].position_m.z;
  };
  const double surface_m = geometry_.depth_at_disparity(kPersonPx);
  EXPECT_NEAR(first_frame_waist_z(at_matchable_left_edge(inside)), surface_m + options.trunk_half_width_m, 1e-6);
  EXPECT_NEAR(first_frame_waist_z(inside), surface_m + options.trunk_half_depth_m, 1e-6);
}

TEST_F(PoseFixture, AWalkerFirstSeenAtTheViewsEdgeHasTheHipsOfASideView) {
  // Seen from the side both hips lie on the waist's vertical, apart in the image by perspective only; from the front
  // a quarter in from each edge. A person first seen at the edge, assumed to walk in, gets the side view's hips
  // before the walk is measured.
  const PoseOptions options = hand_made();
  const cv::Mat inside = test::draw_stick_figure();
  const core::Skeleton facing = first_frame(inside, options);
  ASSERT_TRUE(facing[Keypoint::kHipLeft].found && facing[Keypoint::kHipRight].found);
  EXPECT_GT(std::abs(facing[Keypoint::kHipLeft].pixel.x - facing[Keypoint::kHipRight].pixel.x), 5.0);
  const core::Skeleton entering = first_frame(at_matchable_left_edge(inside), options);
  ASSERT_TRUE(entering[Keypoint::kHipLeft].found && entering[Keypoint::kHipRight].found);
  const cv::Point3d waist = entering[Keypoint::kWaist].position_m;
  for (const Keypoint k : {Keypoint::kHipLeft, Keypoint::kHipRight}) {
    EXPECT_NEAR(entering[k].position_m.x, waist.x, 1e-9) << core::name_of(k);
  }
  // Walking in from the left, the right hip is the nearer: left of the image's centre it projects farther left.
  ASSERT_LT(waist.x, 0.0);
  EXPECT_LT(entering[Keypoint::kHipRight].position_m.z, entering[Keypoint::kHipLeft].position_m.z);
  EXPECT_LT(entering[Keypoint::kHipRight].pixel.x, entering[Keypoint::kHipLeft].pixel.x);
}

TEST_F(PoseFixture, TheJointsFromTheEdgesMoveRightByPartOfTheLeftOcclusionStrip) {
  // The background at 3 px behind a person at kPersonPx: left of the person the left camera alone sees a strip
  // kPersonPx - 3 px wide, and the silhouette's left edge is fattened by part of it.
  const cv::Mat mask = test::draw_stick_figure();
  const auto edge_joints_x = [&](double background_px, double ratio) {
    disparity_ = test::constant_disparity(geometry_.image_size, background_px);
    disparity_.setTo(test::to_fixed(kPersonPx), mask);
    PoseOptions options;
    options.occlusion_shift_ratio = ratio;
    const core::Skeleton s = estimate(mask, options);
    EXPECT_EQ(s.model_level, 5);
    return std::array<double, 6>{s[Keypoint::kWaist].pixel.x,     s[Keypoint::kHipLeft].pixel.x,
                                 s[Keypoint::kHipRight].pixel.x,  s[Keypoint::kFootLeft].pixel.x,
                                 s[Keypoint::kFootRight].pixel.x, s[Keypoint::kHead].pixel.x};
  };
  const std::array<double, 6> unmoved = edge_joints_x(3.0, 0.0);
  const std::array<double, 6> moved = edge_joints_x(3.0, 0.15);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(moved[i] - unmoved[i], 0.15 * (kPersonPx - 3.0), 1e-9) << i;
  EXPECT_DOUBLE_EQ(moved[5], unmoved[5]);  // the head is found from the crown, not from the edges
  // No background disparity beside the person (a plain wall, the view's edge): nothing to undo.
  const std::array<double, 6> plain = edge_joints_x(0.0, 0.15);
  for (std::size_t i = 0; i < plain.size(); ++i) EXPECT_NEAR(plain[i], unmoved[i], 1e-9);
}

TEST_F(PoseFixture, ThreeDimensionsComeFromTheDisparityWithConfidence) {
  const cv::Mat mask = test::draw_stick_figure();
  PoseOptions options;
  options.trunk_depth_from_torso = false;  // the per-pixel lookup (report 3.3) is what this checks
  options.joint_depth_offset_m = 0.0;
  const core::Skeleton s = estimate(mask, options);
  ASSERT_EQ(s.model_level, 5);
  const double depth_m = geometry_.depth_at_disparity(kPersonPx);
  for (const Keypoint k : core::keypoints_of_level(5)) {
    EXPECT_NEAR(s[k].position_m.z, depth_m, 1e-6) << core::name_of(k);
    const cv::Point3d expected = geometry_.reproject(s[k].pixel, kPersonPx);
    EXPECT_LT(cv::norm(s[k].position_m - expected), 1e-9);
    if (k == Keypoint::kWaist) {
      // The centre of mass takes the region's depth, with full confidence.
      EXPECT_EQ(s[k].depth, core::DepthSource::kBodyDepth);
      EXPECT_DOUBLE_EQ(s[k].confidence, 1.0);
    } else if (s[k].depth == core::DepthSource::kDirect) {
      EXPECT_DOUBLE_EQ(s[k].confidence, 1.0);
    } else {
      EXPECT_EQ(s[k].depth, core::DepthSource::kRoiAverage) << core::name_of(k);
      EXPECT_DOUBLE_EQ(s[k].confidence, 0.8);
    }
  }
  EXPECT_EQ(depth_->stats().body_depth, 0);  // the waist's region depth is not a fallback
}

TEST_F(PoseFixture, JointsArePushedBackAlongTheirRays) {
  const cv::Mat mask = test::draw_stick_figure();
  PoseOptions options;
  options.trunk_depth_from_torso = false;  // the per-pixel lookup (report 3.3) is what this checks
  options.joint_depth_offset_m = 0.1;
  const core::Skeleton s = estimate(mask, options);
  ASSERT_EQ(s.model_level, 5);
  for (const Keypoint k : core::keypoints_of_level(5)) {
    const cv::Point3d surface = geometry_.reproject(s[k].pixel, kPersonPx);
    EXPECT_NEAR(cv::norm(s[k].position_m), cv::norm(surface) + 0.1, 1e-9) << core::name_of(k);
    EXPECT_LT(cv::norm(s[k].position_m * (1.0 / cv::norm(s[k].position_m)) - surface * (1.0 / cv::norm(surface))),
              1e-12);  // the same ray: the pixel does not move
    EXPECT_LT(cv::norm(geometry_.project(s[k].position_m) - s[k].pixel), 1e-6);
  }
}

TEST_F(PoseFixture, HolesInTheDisparityUseTheRoiThenTheBodyDepth) {
  const cv::Mat mask = test::draw_stick_figure();
  disparity_ = cv::Mat::zeros(geometry_.image_size, CV_16SC1);
  disparity_(cv::Rect(0, 0, 320, 60)).setTo(test::to_fixed(kPersonPx));  // only the head has disparity
  disparity_(cv::Rect(155, 44, 11, 11)).setTo(0);  // but not at or next to the head key point itself
  PoseOptions options;
  options.trunk_depth_from_torso = false;  // the per-pixel lookup (report 3.3) is what this checks
  options.joint_depth_offset_m = 0.0;
  const core::Skeleton s = estimate(mask, options);
  ASSERT_EQ(s.model_level, 5);
  EXPECT_EQ(s[Keypoint::kHead].depth, core::DepthSource::kRoiAverage);
  EXPECT_EQ(s[Keypoint::kFootLeft].depth, core::DepthSource::kBodyDepth);
  EXPECT_DOUBLE_EQ(s[Keypoint::kFootLeft].confidence, 0.5);
  EXPECT_NEAR(s[Keypoint::kFootLeft].position_m.z, geometry_.depth_at_disparity(kPersonPx), 1e-9);
  int fallbacks = 0;
  for (const Keypoint k : core::keypoints_of_level(5)) {
    if (k != Keypoint::kWaist && s[k].depth == core::DepthSource::kBodyDepth) ++fallbacks;
  }
  EXPECT_EQ(depth_->stats().body_depth, fallbacks);
  EXPECT_GE(fallbacks, 4);
}

TEST_F(PoseFixture, TiltedFigureKeepsItsJointsInside) {
  // The whole figure rotated by 15 degrees: the axis-based searches follow it.
  cv::Mat upright = test::draw_stick_figure(), tilted;
  const cv::Mat rotation = cv::getRotationMatrix2D({160, 120}, 15, 1.0);
  cv::warpAffine(upright, tilted, rotation, upright.size(), cv::INTER_NEAREST);
  const core::Skeleton s = estimate(tilted);
  ASSERT_GE(s.model_level, 4);
  expect_consistent(s);
  for (const Keypoint k : core::keypoints_of_level(s.model_level)) {
    EXPECT_LE(distance_to_mask(s[k].pixel), 1.5) << core::name_of(k) << " " << s[k].pixel;
  }
  // The head follows the tilt: the rotated head centre.
  const cv::Point2d head = s[Keypoint::kHead].pixel;
  const cv::Matx23d r(rotation);
  const cv::Point2d rotated_head(r(0, 0) * 160 + r(0, 1) * 50 + r(0, 2), r(1, 0) * 160 + r(1, 1) * 50 + r(1, 2));
  EXPECT_LE(cv::norm(head - rotated_head), 4.0) << head << " vs " << rotated_head;
}

TEST(PoseOptions, ValidateNamesTheField) {
  PoseOptions options;
  EXPECT_TRUE(options.validate().empty());
  options.model_level = 7;
  const std::vector<std::string> errors = options.validate();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("pose.model_level"), std::string::npos);
  EXPECT_THROW(PoseEstimator estimator(options), core::CheckFailure);
}

}  // namespace
}  // namespace smc::pose
