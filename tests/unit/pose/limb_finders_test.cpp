// Level-6 limb finders on hand-drawn silhouettes: a front view with the body's proportions (height 150 px:
// shoulders 0.105 H beside the neck inside a 0.04 H round end, legs from the hips to the feet with the knees
// half way, arms hanging beside the hips with the hands at their ends, the hands drawn fattened by half the
// edge's fattening as a front view's are), an arm held out sideways, an arm raised beside the head, a head
// leaning off the trunk's line, and legs that touch in one wide run; hands on straight outer edges, over the
// trunk, and labelled on a diagonal.
#include "pose/limb_finders.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <vector>

namespace smc::pose {
namespace {

constexpr double kHeight = 150.0;
const cv::Size kSize(320, 240);

struct FrontFigure {
  cv::Point2d neck{160, 55};  // head top at 28, feet at 178
  cv::Point2d waist{160, 108};
  double shoulder_half = 0.105 * kHeight;               // 15.75 px
  double shoulder_radius = 0.04 * kHeight;              // 6 px
  cv::Point2d hip_left{167, 108}, hip_right{153, 108};  // facing the camera: the person's left at image right
  cv::Point2d foot_left{172, 176}, foot_right{148, 176};
  cv::Point2d hand_left{186, 112}, hand_right{134, 112};
  cv::Point2d head{160, 39};  // the head's centre (16 px above the neck)
  double head_tilt_deg = 0.0;
  bool right_arm_out = false;
  bool right_arm_raised = false;  // waving: the upper arm out, the forearm up beside the head
};

// A waving right arm: the elbow out at the shoulders' height, the hand above the head's centre beside it.
const cv::Point2d kRaisedElbow{116, 60}, kRaisedHand{112, 30};
const cv::Size kHandSemi(4, 5);        // a hand's semi-axes at H = 150 (0.026 H wide, 0.035 H long)
const cv::Size kFrontFattening(3, 3);  // half of edge_fattening_px, a hand's edge seen from the front

// The band ends 0.42 H below the neck, 6 px below the hanging hands' centres (0.38 H): seen from the front the
// lowest pixel of a hand's outer edge is the band's last row, so the found hand lies up to that much low.
constexpr double kBandEndBelowHandPx = 6.0;

// A hand found in a front view: across within 2 px of its centre, along the body no lower than the band's end.
void expect_hanging_hand(const cv::Point2d& found, const cv::Point2d& drawn) {
  EXPECT_NEAR(found.x, drawn.x, 2.0) << found;
  EXPECT_GE(found.y, drawn.y - 1.0) << found;
  EXPECT_LE(found.y, drawn.y + kBandEndBelowHandPx + 0.5) << found;
}

cv::Point at(const cv::Point2d& p) { return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))}; }

cv::Mat draw(const FrontFigure& f) {
  cv::Mat mask = cv::Mat::zeros(kSize, CV_8UC1);
  const cv::Scalar on(255);
  cv::ellipse(mask, at(f.head), cv::Size(7, 11), f.head_tilt_deg, 0, 360, on, cv::FILLED);
  // Shoulder girdle: a capsule between the shoulder joints.
  const cv::Point2d sl = f.neck + cv::Point2d(f.shoulder_half, 0), sr = f.neck - cv::Point2d(f.shoulder_half, 0);
  cv::line(mask, at(sl), at(sr), on, 2 * static_cast<int>(f.shoulder_radius) + 1);
  cv::circle(mask, at(sl), static_cast<int>(f.shoulder_radius), on, cv::FILLED);
  cv::circle(mask, at(sr), static_cast<int>(f.shoulder_radius), on, cv::FILLED);
  cv::rectangle(mask, cv::Rect(148, 55, 25, 58), on, cv::FILLED);  // torso and pelvis
  // Legs 8 px wide from each hip to its foot.
  for (const auto& [hip, foot] : {std::pair{f.hip_left, f.foot_left}, std::pair{f.hip_right, f.foot_right}}) {
    cv::line(mask, at(hip), at(foot), on, 8);
  }
  // Arms hanging from the shoulders to the hands (4 px), hands as 8x10 ellipses grown by half the edge's
  // fattening (a front view's hands, pose/limb_finders.cpp); the right arm may be held out.
  cv::line(mask, at(sl), at(f.hand_left), on, 4);
  cv::ellipse(mask, at(f.hand_left), kHandSemi + kFrontFattening, 0, 0, 360, on, cv::FILLED);
  if (f.right_arm_raised) {
    cv::line(mask, at(sr), at(kRaisedElbow), on, 4);
    cv::line(mask, at(kRaisedElbow), at(kRaisedHand), on, 4);
    cv::ellipse(mask, at(kRaisedHand), cv::Size(4, 5), 0, 0, 360, on, cv::FILLED);
    return mask;
  }
  const cv::Point2d hand_right = f.right_arm_out ? sr + cv::Point2d(-55, 0) : f.hand_right;
  cv::line(mask, at(sr), at(hand_right), on, 4);
  cv::ellipse(mask, at(hand_right), cv::Size(5, 4), 0, 0, 360, on, cv::FILLED);
  return mask;
}

LimbInputs inputs_of(const FrontFigure& f) {
  return {f.waist, f.neck, f.head, {f.hip_left, f.hip_right}, {f.foot_left, f.foot_right}, kHeight, 0.0, std::nullopt};
}

TEST(LimbOptions, DefaultsAreValidAndErrorsNameTheField) {
  EXPECT_TRUE(LimbOptions{}.validate().empty());
  LimbOptions o;
  o.knee_height_ratio = 2.0;
  ASSERT_EQ(o.validate().size(), 1u);
  EXPECT_EQ(o.validate().front(), "pose.limbs.knee_height_ratio must be in [0.1, 0.5], got 2");
}

TEST(LimbFinders, FrontViewFindsEveryLimbJointWhereItWasDrawn) {
  const FrontFigure f;
  const std::optional<Limbs> limbs = find_limbs(draw(f), inputs_of(f), LimbOptions{});
  ASSERT_TRUE(limbs.has_value());
  // Knees 0.29 H above the lowest row, on each leg's medial line.
  const cv::Mat mask = draw(f);
  const cv::Rect box = cv::boundingRect(mask);
  const double knee_y = box.y + box.height - 1 - 0.29 * kHeight;
  const auto on_leg = [knee_y](const cv::Point2d& hip, const cv::Point2d& foot) {
    return hip + (foot - hip) * ((knee_y - hip.y) / (foot.y - hip.y));
  };
  EXPECT_LT(cv::norm(limbs->knees[0] - on_leg(f.hip_left, f.foot_left)), 1.5);
  EXPECT_LT(cv::norm(limbs->knees[1] - on_leg(f.hip_right, f.foot_right)), 1.5);
  // Shoulders at the joints: the edge of the girdle moved inward by its radius.
  EXPECT_NEAR(limbs->shoulders[0].x, f.neck.x + f.shoulder_half, 2.0);  // drawn with whole pixels
  EXPECT_NEAR(limbs->shoulders[1].x, f.neck.x - f.shoulder_half, 2.0);
  EXPECT_NEAR(limbs->shoulders[0].y, f.neck.y, 0.5);
  // Hands across within a couple of pixels of their centres, left at image right (the figure faces the camera).
  expect_hanging_hand(limbs->hands[0], f.hand_left);
  expect_hanging_hand(limbs->hands[1], f.hand_right);
}

TEST(LimbFinders, AWalkersKneesSitAtTheWalkingShareOfTheHeight) {
  // With a heading the knees lie knee_height_ratio_walking (0.31) of the height above the lowest row, not 0.29.
  const FrontFigure f;
  const cv::Mat mask = draw(f);
  LimbInputs walking = inputs_of(f);
  walking.heading = cv::Point2d(0.0, -1.0);  // toward the camera
  const std::optional<Limbs> standing = find_limbs(mask, inputs_of(f), LimbOptions{});
  const std::optional<Limbs> walker = find_limbs(mask, walking, LimbOptions{});
  ASSERT_TRUE(standing.has_value());
  ASSERT_TRUE(walker.has_value());
  const cv::Rect box = cv::boundingRect(mask);
  for (std::size_t side = 0; side < 2; ++side) {
    EXPECT_NEAR(walker->knees[side].y, box.y + box.height - 1 - 0.31 * kHeight, 1.0) << side;
    EXPECT_NEAR(standing->knees[side].y - walker->knees[side].y, 0.02 * kHeight, 0.5) << side;
  }
}

TEST(LimbFinders, LabelsFollowTheHipsFromBehind) {
  FrontFigure f;  // the same silhouette seen from behind: the person's left is at image left
  std::swap(f.hip_left, f.hip_right);
  std::swap(f.foot_left, f.foot_right);
  const std::optional<Limbs> limbs = find_limbs(draw(f), inputs_of(f), LimbOptions{});
  ASSERT_TRUE(limbs.has_value());
  EXPECT_LT(limbs->shoulders[0].x, f.neck.x);
  EXPECT_LT(limbs->hands[0].x, f.neck.x);
  EXPECT_LT(limbs->knees[0].x, f.neck.x);
}

// The figure seen from the side: both hips at the waist, the feet where given.
FrontFigure side_figure(const cv::Point2d& foot_left, const cv::Point2d& foot_right) {
  FrontFigure f;
  f.hip_left = f.hip_right = f.waist;
  f.foot_left = foot_left;
  f.foot_right = foot_right;
  return f;
}

TEST(LimbFinders, SideViewHandsSwingOppositeToTheFeet) {
  // Walking to image right, seen from the side: the right foot forward (image right), so the left arm is
  // forward and the left hand is the one at image right.
  const FrontFigure f = side_figure({142, 176}, {178, 176});
  LimbInputs in = inputs_of(f);
  in.side_share = 1.0;  // seen from the side
  const std::optional<Limbs> limbs = find_limbs(draw(f), in, LimbOptions{});
  ASSERT_TRUE(limbs.has_value());
  EXPECT_GT(limbs->hands[0].x, f.neck.x);
  EXPECT_LT(limbs->hands[1].x, f.neck.x);
}

TEST(LimbFinders, AWalkersHandsFollowTheFeetAFrameAhead) {
  // Walking to image right, seen from the side, the feet about to pass: the right foot 4 px ahead, but the left one
  // swinging forward at 6 px a frame while the right stands. The thigh leads the foot, so the arms are already where
  // the feet will be: the left foot ahead, the right arm forward, the right hand at image right.
  const FrontFigure f = side_figure({158, 176}, {162, 176});
  LimbInputs in = inputs_of(f);
  in.side_share = 1.0;
  in.heading = cv::Point2d(1.0, 0.0);
  in.feet_velocity = {cv::Point2d(6.0, 0.0), cv::Point2d()};
  const cv::Mat mask = draw(f);
  const std::optional<Limbs> walking = find_limbs(mask, in, LimbOptions{});
  ASSERT_TRUE(walking.has_value());
  EXPECT_LT(walking->hands[0].x, f.neck.x);
  EXPECT_GT(walking->hands[1].x, f.neck.x);
  // Without a heading (standing) the feet's velocities are noise and are not read: the positions decide.
  in.heading.reset();
  const std::optional<Limbs> standing = find_limbs(mask, in, LimbOptions{});
  ASSERT_TRUE(standing.has_value());
  EXPECT_GT(standing->hands[0].x, f.neck.x);
  EXPECT_LT(standing->hands[1].x, f.neck.x);
}

TEST(LimbFinders, OnADiagonalTheHeadingPutsTheLeftHandOnThePersonsLeft) {
  // Walking diagonally, the shoulders' separation shows across the image as the hips' does not (here they
  // overlap), and the right foot a little ahead (image right) would alone put the left hand forward there.
  const FrontFigure f = side_figure({158, 176}, {162, 176});
  LimbInputs in = inputs_of(f);
  in.heading = cv::Point2d(0.8, 0.6);  // right and away: the person's left, (-z, x), is toward image left
  in.side_share = std::pow(in.heading->x, 4);
  const std::optional<Limbs> away = find_limbs(draw(f), in, LimbOptions{});
  ASSERT_TRUE(away.has_value());
  EXPECT_LT(away->hands[0].x, f.neck.x);
  EXPECT_GT(away->hands[1].x, f.neck.x);
  in.heading = cv::Point2d(0.8, -0.6);  // right and toward the camera: the left is toward image right
  const std::optional<Limbs> toward = find_limbs(draw(f), in, LimbOptions{});
  ASSERT_TRUE(toward.has_value());
  EXPECT_GT(toward->hands[0].x, f.neck.x);
  EXPECT_LT(toward->hands[1].x, f.neck.x);
}

// A trunk (half width 12 px, 0.08 H) with arms hanging on either side: the left one straight, its outer edge
// along the axis, the right one leaning in by 2 px from the band's first row (88) to its end (a ragged edge within the
// tolerance).
struct HangingArms {
  cv::Point2d neck{160, 55}, waist{160, 108}, head{160, 39};
  cv::Mat mask = cv::Mat::zeros(kSize, CV_8UC1);
  HangingArms(bool left_arm, bool right_arm) {
    const cv::Scalar on(255);
    cv::rectangle(mask, cv::Rect(148, 55, 25, 59), on, cv::FILLED);               // rows 55..113
    if (left_arm) cv::rectangle(mask, cv::Rect(126, 60, 4, 46), on, cv::FILLED);  // x 126..129, to 105
    if (right_arm) {
      const std::vector<cv::Point> arm{{190, 60}, {193, 60}, {193, 88}, {191, 110}, {188, 110}};  // to 110
      cv::fillConvexPoly(mask, arm, on);
    }
  }
};

TEST(LimbFinders, AHandIsTheLowestPixelOfItsOuterEdgeInsideByTheFattening) {
  // The band (0.22 to 0.42 H below the neck: rows 88..118) holds the arms' outer edges from row 88 down: the hand
  // is at the edge's lowest row (the leaning one's too), not its first, at the outermost pixel's distance. Seen from
  // the front its centre lies inside the edge by half a hand and half the fattening; seen from the side by the whole
  // fattening, and half of it above the lowest row.
  const HangingArms arms(true, true);
  const LimbOptions o;
  const double half_hand = o.hand_inset_ratio * kHeight, fattening = o.edge_fattening_px;
  const auto front = find_hands(arms.mask, arms.neck, arms.waist, arms.head, {0, -1}, kHeight, 0.0, o);
  ASSERT_TRUE(front.has_value());
  EXPECT_NEAR((*front)[0].x, 126 + half_hand + 0.5 * fattening, 1e-9);
  EXPECT_NEAR((*front)[0].y, 105, 1e-9);
  EXPECT_NEAR((*front)[1].x, 193 - half_hand - 0.5 * fattening, 1e-9);
  EXPECT_NEAR((*front)[1].y, 110, 1e-9);
  const auto side = find_hands(arms.mask, arms.neck, arms.waist, arms.head, {0, -1}, kHeight, 1.0, o);
  ASSERT_TRUE(side.has_value());
  EXPECT_NEAR((*side)[1].x, 193 - half_hand - fattening, 1e-9);
  EXPECT_NEAR((*side)[1].y, 110 - o.hand_side_lift_share * fattening, 1e-9);
}

TEST(LimbFinders, AHandNotOutsideTheTrunkLiesHalfWayToTheAxis) {
  // No arm on the +across side: the band's outermost pixel there is the trunk's edge (12 px < 0.17 H from the
  // axis), so the hand is over or behind the trunk, half way from the axis to where the edge would put it.
  const HangingArms arms(true, false);
  const LimbOptions o;
  const auto hands = find_hands(arms.mask, arms.neck, arms.waist, arms.head, {0, -1}, kHeight, 0.0, o);
  ASSERT_TRUE(hands.has_value());
  const double at_edge = 172 - o.hand_inset_ratio * kHeight - 0.5 * o.edge_fattening_px;
  EXPECT_NEAR((*hands)[1].x, 160 + 0.5 * (at_edge - 160), 1e-9);
  EXPECT_NEAR((*hands)[1].y, 113, 1e-9);  // the trunk edge's lowest row in the band
  EXPECT_NEAR((*hands)[0].x, 126 + o.hand_inset_ratio * kHeight + 0.5 * o.edge_fattening_px, 1e-9);  // an arm
}

TEST(LimbFinders, AnArmHeldOutDoesNotMoveItsShoulder) {
  FrontFigure f;
  f.right_arm_out = true;
  const cv::Mat mask = draw(f);
  const auto shoulders = find_shoulders(mask, f.neck, {0, -1}, kHeight, 0.0, LimbOptions{});
  ASSERT_TRUE(shoulders.has_value());
  EXPECT_NEAR((*shoulders)[0].x, f.neck.x - f.shoulder_half, 1.5);  // takes the other side's width
  EXPECT_NEAR((*shoulders)[1].x, f.neck.x + f.shoulder_half, 1.5);
  // The held-out hand, at shoulder height above the hands' band, is the arm's end moved in onto the hand's
  // centre (the drawn hand's outer pixel lies 5 px out, the inset is 0.025 H and half the fattening, 6.75 px);
  // the other hand is unaffected.
  const auto hands = find_hands(mask, f.neck, f.waist, f.head, {0, -1}, kHeight, 0.0, LimbOptions{});
  ASSERT_TRUE(hands.has_value());
  const cv::Point2d held_hand = f.neck - cv::Point2d(f.shoulder_half + 55, 0);
  EXPECT_NEAR((*hands)[0].x, held_hand.x + 1.75, 1.0) << (*hands)[0];
  EXPECT_NEAR((*hands)[0].y, held_hand.y, 1.5) << (*hands)[0];
  expect_hanging_hand((*hands)[1], f.hand_left);
}

TEST(LimbFinders, AHandRaisedBesideTheHeadIsItsArmsHighestPoint) {
  FrontFigure f;
  f.right_arm_raised = true;
  const std::optional<Limbs> limbs = find_limbs(draw(f), inputs_of(f), LimbOptions{});
  ASSERT_TRUE(limbs.has_value());
  // The hand's centre: the arm's highest pixel (the ellipse's top, 5 px above it) moved down the arm (toward the
  // piece's centroid, here nearly straight down) by 0.025 H and half the edge's fattening (a front view's).
  const LimbOptions o;
  const cv::Point2d top = kRaisedHand - cv::Point2d(0, kHandSemi.height);
  const double inset_px = o.hand_inset_ratio * kHeight + 0.5 * o.edge_fattening_px;
  EXPECT_LT(cv::norm(limbs->hands[1] - (top + cv::Point2d(0, inset_px))), 1.0) << limbs->hands[1];
  expect_hanging_hand(limbs->hands[0], f.hand_left);  // the other hand still hangs in its band
}

TEST(LimbFinders, ARaisedArmStretchingTheHeightDoesNotLowerTheHandsBand) {
  // The raised hand stretches the silhouette's extent along its axis (height_px) by 30 %; the hands' band is
  // measured in the height the neck's over the floor gives (the neck at 0.818 of it), as if that were height_px.
  FrontFigure f;
  f.right_arm_raised = true;
  const cv::Mat mask = draw(f);
  const cv::Rect box = cv::boundingRect(mask);
  LimbInputs in = inputs_of(f);
  in.height_px = (box.y + box.height - 1 - f.neck.y) / 0.818;
  const std::optional<Limbs> body = find_limbs(mask, in, LimbOptions{});
  in.height_px = 1.3 * kHeight;
  const std::optional<Limbs> stretched = find_limbs(mask, in, LimbOptions{});
  ASSERT_TRUE(body && stretched);
  EXPECT_LT(cv::norm(stretched->hands[0] - body->hands[0]), 1e-9) << stretched->hands[0] << body->hands[0];
  EXPECT_LT(cv::norm(stretched->hands[1] - body->hands[1]), 1e-9) << stretched->hands[1] << body->hands[1];
}

TEST(LimbFinders, AHeadOffTheTrunksLineIsNotARaisedHand) {
  // The head leans well off the neck-waist line: its pixels beside that line are the head's, not an arm's (the
  // line from the neck through the head point stays in the head), so both hands stay in their band.
  FrontFigure f;
  f.head = {170, 40};
  f.head_tilt_deg = 25.0;
  const std::optional<Limbs> limbs = find_limbs(draw(f), inputs_of(f), LimbOptions{});
  ASSERT_TRUE(limbs.has_value());
  expect_hanging_hand(limbs->hands[0], f.hand_left);
  expect_hanging_hand(limbs->hands[1], f.hand_right);
}

TEST(LimbFinders, SeenFromTheSideTheShouldersMoveInByTheEdgesFattening) {
  // The same silhouette read as a side view: its edges at the neck are the chest and the back, fattened by the
  // SAD window, so each shoulder moves in by edge_fattening_px; half a side view, by half of it.
  const FrontFigure f;
  const cv::Mat mask = draw(f);
  const auto front = find_shoulders(mask, f.neck, {0, -1}, kHeight, 0.0, LimbOptions{});
  const auto side = find_shoulders(mask, f.neck, {0, -1}, kHeight, 1.0, LimbOptions{});
  const auto half = find_shoulders(mask, f.neck, {0, -1}, kHeight, 0.5, LimbOptions{});
  ASSERT_TRUE(front && side && half);
  const double fattening_px = LimbOptions{}.edge_fattening_px;
  EXPECT_NEAR((*side)[0].x - (*front)[0].x, fattening_px, 1e-9);
  EXPECT_NEAR((*front)[1].x - (*side)[1].x, fattening_px, 1e-9);
  EXPECT_NEAR((*half)[0].x - (*front)[0].x, 0.5 * fattening_px, 1e-9);
}

TEST(LimbFinders, KneesOfTouchingLegsLieInsideTheirOwnEdges) {
  cv::Mat mask = cv::Mat::zeros(kSize, CV_8UC1);
  cv::rectangle(mask, cv::Rect(140, 100, 41, 80), cv::Scalar(255), cv::FILLED);  // one 41 px run (> 0.11 H)
  const auto left = find_knee(mask, {150, 100}, {150, 178}, 179, {0, -1}, kHeight, LimbOptions{});
  const auto right = find_knee(mask, {170, 100}, {170, 178}, 179, {0, -1}, kHeight, LimbOptions{});
  ASSERT_TRUE(left && right);
  // Inside each edge by the knee's half width and the silhouette's fattening.
  const double inset_px = LimbOptions{}.knee_inset_ratio * kHeight + LimbOptions{}.edge_fattening_px;
  EXPECT_NEAR(left->x, 140 + inset_px, 1.0);
  EXPECT_NEAR(right->x, 180 - inset_px, 1.0);
  EXPECT_NEAR(left->y, 179 - 0.29 * kHeight, 1.0);
}

TEST(LimbFinders, NothingWithoutASilhouette) {
  const cv::Mat empty = cv::Mat::zeros(kSize, CV_8UC1);
  const FrontFigure f;
  EXPECT_FALSE(find_limbs(empty, inputs_of(f), LimbOptions{}).has_value());
  EXPECT_FALSE(find_knee(empty, f.hip_left, f.foot_left, 178, {0, -1}, kHeight, LimbOptions{}).has_value());
  EXPECT_FALSE(find_shoulders(empty, f.neck, {0, -1}, kHeight, 0.0, LimbOptions{}).has_value());
  EXPECT_FALSE(find_hands(empty, f.neck, f.waist, f.head, {0, -1}, kHeight, 0.0, LimbOptions{}).has_value());
}

}  // namespace
}  // namespace smc::pose
