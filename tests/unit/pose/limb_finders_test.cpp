// Level-6 limb finders on hand-drawn silhouettes: a front view with the body's proportions (height 150 px:
// shoulders 0.105 H beside the neck inside a 0.04 H round end, legs from the hips to the feet with the knees
// half way, arms hanging beside the hips with the hands at their ends), an arm held out sideways, an arm raised
// beside the head, a head leaning off the trunk's line, and legs that touch in one wide run.
#include "pose/limb_finders.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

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
  // Arms hanging from the shoulders to the hands (4 px), hands as 8x10 ellipses; the right arm may be held out.
  cv::line(mask, at(sl), at(f.hand_left), on, 4);
  cv::ellipse(mask, at(f.hand_left), cv::Size(4, 5), 0, 0, 360, on, cv::FILLED);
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
  return {f.waist, f.neck, f.head, {f.hip_left, f.hip_right}, {f.foot_left, f.foot_right}, kHeight, false};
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
  // Hands within a couple of pixels of their centres, left at image right (the figure faces the camera).
  EXPECT_LT(cv::norm(limbs->hands[0] - f.hand_left), 3.0);
  EXPECT_LT(cv::norm(limbs->hands[1] - f.hand_right), 3.0);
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

TEST(LimbFinders, SideViewHandsSwingOppositeToTheFeet) {
  // Walking to image right, seen from the side: the right foot forward (image right), so the left arm is
  // forward and the left hand is the one at image right.
  FrontFigure f;
  f.hip_left = f.hip_right = f.waist;
  f.foot_right = {178, 176};
  f.foot_left = {142, 176};
  LimbInputs in = inputs_of(f);
  in.side_view = true;
  const std::optional<Limbs> limbs = find_limbs(draw(f), in, LimbOptions{});
  ASSERT_TRUE(limbs.has_value());
  EXPECT_GT(limbs->hands[0].x, f.neck.x);
  EXPECT_LT(limbs->hands[1].x, f.neck.x);
}

TEST(LimbFinders, AnArmHeldOutDoesNotMoveItsShoulder) {
  FrontFigure f;
  f.right_arm_out = true;
  const cv::Mat mask = draw(f);
  const auto shoulders = find_shoulders(mask, f.neck, {0, -1}, kHeight, 0.0, LimbOptions{});
  ASSERT_TRUE(shoulders.has_value());
  EXPECT_NEAR((*shoulders)[0].x, f.neck.x - f.shoulder_half, 1.5);  // takes the other side's width
  EXPECT_NEAR((*shoulders)[1].x, f.neck.x + f.shoulder_half, 1.5);
  // The held-out hand is the farthest pixel on its side only when it lies in the hands' band: here it is at
  // shoulder height, so the band finds the end of the arm's drop instead; the other hand is unaffected.
  const auto hands = find_hands(mask, f.neck, f.waist, f.head, {0, -1}, kHeight, LimbOptions{});
  ASSERT_TRUE(hands.has_value());
  EXPECT_LT(cv::norm((*hands)[1] - f.hand_left), 3.0);
}

TEST(LimbFinders, AHandRaisedBesideTheHeadIsItsArmsHighestPoint) {
  FrontFigure f;
  f.right_arm_raised = true;
  const std::optional<Limbs> limbs = find_limbs(draw(f), inputs_of(f), LimbOptions{});
  ASSERT_TRUE(limbs.has_value());
  // The hand's centre: the arm's highest pixel (the ellipse's top, 5 px above it) moved down by 0.025 H.
  EXPECT_LT(cv::norm(limbs->hands[1] - kRaisedHand), 2.0) << limbs->hands[1];
  EXPECT_LT(cv::norm(limbs->hands[0] - f.hand_left), 3.0);  // the other hand still hangs in its band
}

TEST(LimbFinders, AHeadOffTheTrunksLineIsNotARaisedHand) {
  // The head leans well off the neck-waist line: its pixels beside that line are the head's, not an arm's (the
  // line from the neck through the head point stays in the head), so both hands stay in their band.
  FrontFigure f;
  f.head = {170, 40};
  f.head_tilt_deg = 25.0;
  const std::optional<Limbs> limbs = find_limbs(draw(f), inputs_of(f), LimbOptions{});
  ASSERT_TRUE(limbs.has_value());
  EXPECT_LT(cv::norm(limbs->hands[0] - f.hand_left), 3.0);
  EXPECT_LT(cv::norm(limbs->hands[1] - f.hand_right), 3.0);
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
  EXPECT_FALSE(find_hands(empty, f.neck, f.waist, f.head, {0, -1}, kHeight, LimbOptions{}).has_value());
}

}  // namespace
}  // namespace smc::pose
