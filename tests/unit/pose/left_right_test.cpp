#include "pose/left_right.h"

#include <gtest/gtest.h>

#include "stereo/stereo_options.h"
#include "unit/segment/test_geometry.h"

namespace smc::pose {
namespace {

using core::Direction;

// Report 3.4 and 5.3: index 0 is the candidate at smaller image x, index 1 at larger x.
TEST(LeftCandidate, FacingTheCameraTheLeftIsAtLargerX) {
  EXPECT_EQ(left_candidate(Direction::kBackToFront, kUnknownSide), 1);
  EXPECT_EQ(left_candidate(Direction::kStationary, kUnknownSide), 1);
  EXPECT_EQ(left_candidate(Direction::kBackToFront, 0), 1);  // depth plays no part
}

TEST(LeftCandidate, WalkingAwayTheLeftIsAtSmallerX) {
  EXPECT_EQ(left_candidate(Direction::kFrontToBack, kUnknownSide), 0);
  EXPECT_EQ(left_candidate(Direction::kFrontToBack, 1), 0);
}

TEST(LeftCandidate, LeftToRightTheFartherIsTheLeft) {
  EXPECT_EQ(left_candidate(Direction::kLeftToRight, 0), 0);
  EXPECT_EQ(left_candidate(Direction::kLeftToRight, 1), 1);
}

TEST(LeftCandidate, RightToLeftTheFartherIsTheRight) {
  // "walking from right to left, the furthest foot away would be considered the right foot"
  EXPECT_EQ(left_candidate(Direction::kRightToLeft, 0), 1);
  EXPECT_EQ(left_candidate(Direction::kRightToLeft, 1), 0);
}

TEST(LeftCandidate, LateralWithoutDepthFallsBackToFacingTheCamera) {
  EXPECT_EQ(left_candidate(Direction::kLeftToRight, kUnknownSide), 1);
  EXPECT_EQ(left_candidate(Direction::kRightToLeft, kUnknownSide), 1);
}

TEST(FartherCandidate, SmallerDisparityIsFarther) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  cv::Mat d = test::constant_disparity(g.image_size, 8.0);
  d(cv::Rect(0, 0, 160, 240)).setTo(test::to_fixed(7.5));  // the image-left half is farther
  stereo::DepthLookup depth(d, g, stereo::StereoOptions{});
  EXPECT_EQ(farther_candidate(depth, {100, 100}, {220, 100}, 3), 0);
  EXPECT_EQ(farther_candidate(depth, {220, 100}, {100, 100}, 3), 1);
  EXPECT_EQ(farther_candidate(depth, {200, 100}, {220, 100}, 3), kUnknownSide);  // equal depth
  EXPECT_EQ(depth.stats().lookups, 0);  // comparisons are not counted as key point look-ups

  const cv::Mat none = cv::Mat::zeros(g.image_size, CV_16SC1);
  stereo::DepthLookup empty(none, g, stereo::StereoOptions{});
  EXPECT_EQ(farther_candidate(empty, {100, 100}, {220, 100}, 3), kUnknownSide);
}

TEST(SideVote, StrengthGrowsWithTheEvidence) {
  // Lateral: the depth difference decides; none means no strength (a guess).
  EXPECT_EQ(side_vote(Direction::kLeftToRight, 0.5, 10, 100).left, 0);  // candidate 1 nearer: 0 farther = left
  EXPECT_EQ(side_vote(Direction::kRightToLeft, 0.5, 10, 100).left, 1);
  EXPECT_GT(side_vote(Direction::kLeftToRight, 0.8, 10, 100).strength,
            side_vote(Direction::kLeftToRight, 0.1, 10, 100).strength);
  EXPECT_EQ(side_vote(Direction::kLeftToRight, core::kNaN, 10, 100).strength, 0.0);
  // Facing: the image separation decides the strength.
  EXPECT_EQ(side_vote(Direction::kBackToFront, core::kNaN, 20, 100).left, 1);
  EXPECT_GT(side_vote(Direction::kBackToFront, core::kNaN, 20, 100).strength,
            side_vote(Direction::kBackToFront, core::kNaN, 2, 100).strength);
}

// Side view, walking right: the feet take turns in front (the stance foot stays, the swing foot passes it).
// Each candidate pair is sorted by x, so the index of a foot changes whenever they cross.
struct Stride {
  std::array<cv::Point2d, 2> feet;  // [0] the person's left, [1] the right
};

Stride stride_at(int frame) {
  // Period of 30 frames; each foot swings 40 px forward over half a period while the other stands.
  const int period = 30, half = period / 2;
  const int cycle = frame / period, phase = frame % period;
  const double left_base = 40.0 * 2 * cycle, right_base = 40.0 * (2 * cycle + 1) - 40.0;
  double left = left_base, right = right_base;
  if (phase < half) {
    left = left_base + 80.0 * phase / half;  // left swings from behind to in front
    right = right_base + 40.0;
  } else {
    left = left_base + 80.0;
    right = right_base + 40.0 + 80.0 * (phase - half) / half;
  }
  return {{cv::Point2d(100 + left, 200), cv::Point2d(100 + right, 200)}};
}

TEST(SideKeeper, KeepsTheSidesThroughCrossingsAgainstNoisyEvidence) {
  SideKeeper keeper;
  int swaps = 0, frames_apart = 0;
  for (int frame = 0; frame < 120; ++frame) {
    const Stride s = stride_at(frame);
    std::array<cv::Point2d, 2> candidates = s.feet;
    const int true_left = candidates[0].x <= candidates[1].x ? 0 : 1;
    if (true_left == 1) std::swap(candidates[0], candidates[1]);
    // The frame's evidence is wrong every fourth frame (the soles blend into the floor), with full strength.
    SideVote vote{true_left, 0.6};
    if (frame % 4 == 3) vote.left = 1 - true_left;
    if (frame == 0) vote = SideVote{true_left, 1.0};
    const int left = keeper.assign(candidates, vote, true, 120.0);
    // Where the feet are crossing either label is as good; apart, a swap is an error of a stride length.
    const bool apart = std::abs(candidates[1].x - candidates[0].x) > 0.2 * 120.0;
    if (apart && left != true_left) ++swaps;
    if (apart) ++frames_apart;
  }
  EXPECT_GT(frames_apart, 30);
  EXPECT_EQ(swaps, 0);  // the frame's rule alone is wrong in a quarter of them
}

TEST(SideKeeper, SwapsWhenTheEvidenceKeepsDisagreeing) {
  SideKeeper keeper;
  const std::array<cv::Point2d, 2> candidates = {cv::Point2d(100, 200), cv::Point2d(130, 200)};
  EXPECT_EQ(keeper.assign(candidates, SideVote{1, 1.0}, true, 120.0), 1);
  // A single contrary frame does not swap; a run of contrary evidence does.
  EXPECT_EQ(keeper.assign(candidates, SideVote{0, 0.6}, true, 120.0), 1);
  EXPECT_EQ(keeper.assign(candidates, SideVote{0, 0.6}, true, 120.0), 0);
}

TEST(SideKeeper, FacingTheCameraFollowsTheImageOrderSoon) {
  SideKeeper keeper;
  const std::array<cv::Point2d, 2> candidates = {cv::Point2d(100, 200), cv::Point2d(130, 200)};
  EXPECT_EQ(keeper.assign(candidates, SideVote{1, 0.9}, false, 120.0), 1);
  // Facing the camera a clear image order outweighs the identity carried over within two frames.
  keeper.assign(candidates, SideVote{0, 0.9}, false, 120.0);
  EXPECT_EQ(keeper.assign(candidates, SideVote{0, 0.9}, false, 120.0), 0);
}

TEST(SideKeeper, TheFirstMeasuredVoteOverridesTheStandingAssumption) {
  const std::array<cv::Point2d, 2> candidates = {cv::Point2d(100, 200), cv::Point2d(130, 200)};
  // Standing still, facing the camera is assumed (left at larger x), frame after frame.
  SideKeeper keeper;
  const SideVote standing = side_vote(Direction::kStationary, core::kNaN, 30.0, 120.0);
  ASSERT_TRUE(standing.assumed);
  for (int frame = 0; frame < 10; ++frame) EXPECT_EQ(keeper.assign(candidates, standing, false, 120.0), 1);
  // Then the person walks, with the back to the camera after all: one weak measured vote decides.
  EXPECT_EQ(keeper.assign(candidates, SideVote{0, 0.3}, true, 120.0), 0);
  // A measured identity is not given up for one contrary vote of that strength.
  SideKeeper measured;
  for (int frame = 0; frame < 10; ++frame) measured.assign(candidates, SideVote{1, 0.3}, false, 120.0);
  EXPECT_EQ(measured.assign(candidates, SideVote{0, 0.3}, true, 120.0), 1);
}

TEST(SideKeeper, FollowsEachFootThroughItsOwnMovement) {
  // Feet that trade image order without any vote (no depth, no direction) keep their labels by continuity.
  SideKeeper keeper;
  EXPECT_EQ(keeper.assign({cv::Point2d(100, 200), cv::Point2d(140, 200)}, SideVote{1, 1.0}, true, 120.0), 1);
  // The left foot swings (lifted) from x = 140 backward past the planted right foot at x = 100.
  for (int frame = 1; frame <= 10; ++frame) {
    std::array<cv::Point2d, 2> candidates = {cv::Point2d(140 - 7 * frame, 194), cv::Point2d(100, 200)};
    const int true_left = candidates[0].x <= candidates[1].x ? 0 : 1;
    if (true_left == 1) std::swap(candidates[0], candidates[1]);
    EXPECT_EQ(keeper.assign(candidates, SideVote{}, true, 120.0), true_left) << "frame " << frame;
  }
}

TEST(SideKeeper, GivesEachFootsSmoothedImageVelocityByItsLabel) {
  SideKeeper keeper;
  EXPECT_EQ(keeper.velocities()[0], cv::Point2d());  // nothing seen yet
  EXPECT_EQ(keeper.assign({cv::Point2d(100, 200), cv::Point2d(140, 200)}, SideVote{1, 1.0}, true, 120.0), 1);
  EXPECT_EQ(keeper.velocities()[1], cv::Point2d());  // one frame: no movement yet
  // The left foot (at x = 140) swings back by 8 px, the right stands: each frame's step weighs half.
  EXPECT_EQ(keeper.assign({cv::Point2d(100, 200), cv::Point2d(132, 200)}, SideVote{}, true, 120.0), 1);
  EXPECT_EQ(keeper.velocities()[0], cv::Point2d(-4, 0));
  EXPECT_EQ(keeper.velocities()[1], cv::Point2d());
  EXPECT_EQ(keeper.assign({cv::Point2d(100, 200), cv::Point2d(124, 200)}, SideVote{}, true, 120.0), 1);
  EXPECT_EQ(keeper.velocities()[0], cv::Point2d(-6, 0));
}

TEST(SideKeeper, ResetForgetsTheIdentity) {
  SideKeeper keeper;
  const std::array<cv::Point2d, 2> candidates = {cv::Point2d(100, 200), cv::Point2d(130, 200)};
  EXPECT_EQ(keeper.assign(candidates, SideVote{1, 1.0}, true, 120.0), 1);
  keeper.reset();
  EXPECT_EQ(keeper.evidence(), 0.0);
  EXPECT_EQ(keeper.assign(candidates, SideVote{0, 0.2}, true, 120.0), 0);
}

// A diagonal (walking right and away): the left foot 0.1 m to the left and 0.6 m ahead of the right one, as the
// cameras see it, with the depth difference of the shins compressed by stereo.
TEST(HeadingVote, StretchesTheCompressedDepthOnADiagonal) {
  const cv::Point2d heading(0.6, 0.8), left_axis(-heading.y, heading.x);
  const cv::Point2d true_difference = left_axis * 0.1 + heading * 0.6;  // left minus right, on the floor
  const cv::Point3d right(0.0, 1.0, 4.0);
  const cv::Point3d left = right + cv::Point3d(true_difference.x, 0.0, true_difference.y / kShinDepthStretch);
  // Unstretched, the stride leaks into the left axis and outweighs the step width.
  EXPECT_LT(cv::Point2d(left.x - right.x, left.z - right.z).dot(left_axis), 0.0);
  EXPECT_EQ(heading_vote({left, right}, heading).left, 0);
  EXPECT_EQ(heading_vote({right, left}, heading).left, 1);
}

TEST(SideKeeper, PredictsTheSwingingFootThroughACrossing) {
  // The left foot swings 12 px a frame past the planted right foot at x = 100. Right after the crossing the
  // swinging foot's point lags and the planted one's jumps back: nearest to the last frame's labels, the
  // planted foot would take the left label; where each foot's own movement takes it, it does not.
  SideKeeper keeper;
  EXPECT_EQ(keeper.assign({cv::Point2d(40, 200), cv::Point2d(100, 200)}, SideVote{0, 1.0}, true, 120.0), 0);
  for (const double x : {52.0, 64.0, 76.0, 88.0, 97.0}) {
    EXPECT_EQ(keeper.assign({cv::Point2d(x, 200), cv::Point2d(100, 200)}, SideVote{}, true, 120.0), 0) << x;
  }
  EXPECT_EQ(keeper.assign({cv::Point2d(95, 200), cv::Point2d(106, 200)}, SideVote{}, true, 120.0), 1);
  for (const double x : {118.0, 130.0, 142.0}) {
    EXPECT_EQ(keeper.assign({cv::Point2d(100, 200), cv::Point2d(x, 200)}, SideVote{}, true, 120.0), 1) << x;
  }
}

TEST(SideKeeper, AGlitchDoesNotSetAFootMoving) {
  // Both feet stand; in one frame the left foot's point jumps 40 px (a third of the height: a segmentation
  // glitch, beyond a foot's reach). Taken as movement it would predict the left foot onto the right one, the
  // matching would lose its certainty and one contrary vote would swap the sides.
  SideKeeper keeper;
  EXPECT_EQ(keeper.assign({cv::Point2d(40, 200), cv::Point2d(100, 200)}, SideVote{0, 1.0}, true, 120.0), 0);
  EXPECT_EQ(keeper.assign({cv::Point2d(40, 200), cv::Point2d(100, 200)}, SideVote{}, true, 120.0), 0);
  EXPECT_EQ(keeper.assign({cv::Point2d(80, 200), cv::Point2d(100, 200)}, SideVote{}, true, 120.0), 0);
  EXPECT_EQ(keeper.assign({cv::Point2d(42, 200), cv::Point2d(100, 200)}, SideVote{1, 0.5}, true, 120.0), 0);
}

TEST(SideKeeper, FollowsTheHeadingThroughATurn) {
  // A steady turn of 0.08 rad a frame (radius 0.5 m at 1.2 m/s); the heading given lags it by 7 frames, as the
  // HeadingTracker's chord over 15 frames does. The
  // left foot is 0.1 m to the left and 0.5 m behind the right one: along the lagging heading's left axis the
  // stride outweighs the step width, and each frame's vote on its own names the wrong foot.
  constexpr double kTurnRad = 0.08, kLagFrames = 7.0;
  SideKeeper keeper;
  int left = kUnknownSide;
  for (int frame = 0; frame < 12; ++frame) {
    const double given_rad = kTurnRad * frame, true_rad = given_rad + kTurnRad * kLagFrames;
    const cv::Point2d given(std::cos(given_rad), std::sin(given_rad)), walking(std::cos(true_rad), std::sin(true_rad));
    const cv::Point2d true_difference = cv::Point2d(-walking.y, walking.x) * 0.1 - walking * 0.5;
    const cv::Point3d right(0.0, 1.0, 4.0);
    const cv::Point3d left_foot = right + cv::Point3d(true_difference.x, 0.0, true_difference.y / kShinDepthStretch);
    const SideVote vote = heading_vote({left_foot, right}, given);
    ASSERT_EQ(vote.left, 1) << "frame " << frame;  // wrong on its own
    left = keeper.assign({cv::Point2d(100, 200), cv::Point2d(160, 200)}, vote, true, 120.0);
  }
  EXPECT_EQ(left, 0);
}

TEST(SideKeeper, FeetAFewPixelsApartAreNoSureIdentity) {
  // A person 60 px tall (far away) with the feet 6 px apart: carrying the identity over is uncertain there, and two
  // disagreeing votes of 0.45 outweigh it.
  SideKeeper keeper;
  const std::array<cv::Point2d, 2> feet = {cv::Point2d(100, 200), cv::Point2d(106, 200)};
  ASSERT_EQ(keeper.assign(feet, SideVote{0, 1.0}, true, 60.0), 0);
  ASSERT_EQ(keeper.assign(feet, SideVote{0, 1.0}, true, 60.0), 0);
  EXPECT_EQ(keeper.assign(feet, SideVote{1, 0.45}, true, 60.0), 0);
  EXPECT_EQ(keeper.assign(feet, SideVote{1, 0.45}, true, 60.0), 1);
}

TEST(SideKeeper, AHeadingThatChangesItsSourceIsNoTurn) {
  // The entering guess (walking to +x) is replaced by the measured heading, 0.93 rad away, in one frame. The feet
  // are 0.2 m apart along the measured heading's left axis: taken for a turn of that rate, the heading would be
  // turned on by two radians and the vote would name the wrong foot.
  const cv::Point3d right(0.0, 1.0, 4.0);
  const auto feet_along = [&right](const cv::Point2d& heading) {
    const cv::Point2d left_axis(-heading.y, heading.x);
    const cv::Point2d difference = left_axis * 0.2;
    return std::array<cv::Point3d, 2>{right + cv::Point3d(difference.x, 0.0, difference.y / kShinDepthStretch), right};
  };
  const cv::Point2d guessed(1.0, 0.0), measured(0.6, 0.8);
  SideKeeper keeper;
  const std::array<cv::Point2d, 2> image = {cv::Point2d(100, 200), cv::Point2d(160, 200)};
  ASSERT_EQ(keeper.assign(image, heading_vote(feet_along(guessed), guessed), true, 120.0), 0);
  const double before = keeper.evidence();
  EXPECT_EQ(keeper.assign(image, heading_vote(feet_along(measured), measured), true, 120.0), 0);
  EXPECT_GT(keeper.evidence(), before);  // the vote agreed
}

TEST(HeadingTracker, AStartingWalkGetsItsHeadingWithinAFewFrames) {
  // 0.045 m a frame (1.35 m/s at 30 fps) to -x: the heading exists after three steps (0.135 m).
  HeadingTracker tracker;
  for (int frame = 0; frame < 4; ++frame) tracker.observe({-0.045 * frame, 1.0, 3.5});
  ASSERT_TRUE(tracker.heading());
  EXPECT_LT(tracker.heading()->x, -0.99);
}

TEST(HeadingTracker, OneGlitchedCentreIsNoHeading) {
  // A standing person whose first centre is 0.15 m off (the segmentation's first frame): the chord covers
  // the minimum travel, the typical step does not.
  HeadingTracker tracker;
  tracker.observe({-0.15, 1.0, 3.5});
  for (int frame = 0; frame < 10; ++frame) {
    tracker.observe({0.005 * (frame % 2), 1.0, 3.5});
    EXPECT_FALSE(tracker.heading()) << "frame " << frame;
  }
}

TEST(HeadingTracker, WalkingAwayTellsTheSidesAfterTwoSteps) {
  // 0.045 m a frame away from the camera: after two steps the heading is not measured yet, but the side votes
  // know the person shows the back.
  HeadingTracker tracker;
  for (int frame = 0; frame < 3; ++frame) tracker.observe({0.005 * (frame % 2), 1.0, 3.0 + 0.045 * frame});
  EXPECT_FALSE(tracker.heading());
  ASSERT_TRUE(tracker.side_heading());
  EXPECT_DOUBLE_EQ(tracker.side_heading()->y, 1.0);
}

TEST(HeadingTracker, WalkingAwayWithAShortFirstStepTellsTheSidesAfterTwoSteps) {
  // The steps of walk-away's first frames (seed 201): the first is short, together they cover 0.056 m.
  HeadingTracker tracker;
  for (const double z : {2.7825, 2.8003, 2.8383}) tracker.observe({-0.015, 1.0, z});
  ASSERT_TRUE(tracker.measured_or_early_heading());
  EXPECT_DOUBLE_EQ(tracker.measured_or_early_heading()->y, 1.0);
}

TEST(HeadingTracker, ADiagonalStartIsNotTakenForAWalkAway) {
  // 0.028 m along the depth and 0.022 m across each step: not clearly along the depth.
  HeadingTracker tracker;
  for (int frame = 0; frame < 3; ++frame) tracker.observe({-1.1 + 0.022 * frame, 1.0, 2.77 + 0.028 * frame});
  EXPECT_FALSE(tracker.measured_or_early_heading());
}

TEST(HeadingTracker, AStandingSwayIsNoEarlyHeading) {
  // Two steady steps of 0.007 m, as much as a standing person moved on the synthetic seeds.
  HeadingTracker tracker;
  for (int frame = 0; frame < 3; ++frame) tracker.observe({0.0, 1.0, 3.47 + 0.007 * frame});
  EXPECT_FALSE(tracker.side_heading());
}

// The matchable area of a 320x240 view for a person at disparity 8: columns 12-315.
const cv::Rect kMatchable = stereo::matchable_area(cv::Size(320, 240), stereo::StereoOptions{}, 8.0);

TEST(HeadingTracker, TheHipsTakeTheEarlyHeadingButNotTheAssumedOne) {
  // Walking away: after two steps the hips know the person shows the back, as the feet do.
  HeadingTracker away;
  for (int frame = 0; frame < 3; ++frame) away.observe({0.0, 1.0, 3.0 + 0.045 * frame});
  EXPECT_FALSE(away.heading());
  ASSERT_TRUE(away.measured_or_early_heading());
  EXPECT_DOUBLE_EQ(away.measured_or_early_heading()->y, 1.0);
  // First seen at the left edge: the feet assume the person walks in, the hips do not.
  HeadingTracker entering;
  entering.assume_entering(cv::Rect(13, 70, 60, 140), kMatchable);
  entering.observe({-1.8, 0.2, 3.5});
  ASSERT_TRUE(entering.side_heading());
  EXPECT_FALSE(entering.measured_or_early_heading());
}

TEST(HeadingTracker, OneGlitchedDepthIsNoEarlyHeading) {
  // The first centre 0.15 m nearer (a depth outlier), then standing: one step moved, the next did not.
  HeadingTracker tracker;
  tracker.observe({0.0, 1.0, 3.35});
  for (int frame = 0; frame < 4; ++frame) {
    tracker.observe({0.0, 1.0, 3.5 + 0.004 * (frame % 2)});
    EXPECT_FALSE(tracker.side_heading()) << "frame " << frame;
  }
}

TEST(HeadingTracker, APersonFirstSeenAtTheLeftEdgeIsAssumedToWalkIn) {
  HeadingTracker tracker;
  tracker.assume_entering(cv::Rect(13, 70, 60, 140), kMatchable);
  tracker.observe({-1.8, 0.2, 3.5});
  EXPECT_FALSE(tracker.heading());  // nothing measured yet
  ASSERT_TRUE(tracker.side_heading());
  EXPECT_EQ(*tracker.side_heading(), cv::Point2d(1.0, 0.0));
}

TEST(HeadingTracker, APersonFirstSeenAtTheRightEdgeIsAssumedToWalkLeft) {
  HeadingTracker tracker;
  tracker.assume_entering(cv::Rect(240, 70, 68, 140), kMatchable);  // 8 px short of the edge: trimmed
  tracker.observe({1.8, 0.2, 3.5});
  ASSERT_TRUE(tracker.side_heading());
  EXPECT_EQ(*tracker.side_heading(), cv::Point2d(-1.0, 0.0));
}

TEST(HeadingTracker, APersonFirstSeenInsideTheViewHasNoAssumedHeading) {
  HeadingTracker tracker;
  tracker.assume_entering(cv::Rect(130, 70, 60, 140), kMatchable);
  tracker.observe({0.0, 0.2, 3.5});
  EXPECT_FALSE(tracker.side_heading());
}

TEST(HeadingTracker, TheMeasuredHeadingReplacesTheAssumedOne) {
  // Cut by the left edge, but walking out of the view to -x: once measured, the walk decides.
  HeadingTracker tracker;
  tracker.assume_entering(cv::Rect(12, 70, 60, 140), kMatchable);
  for (int frame = 0; frame < 4; ++frame) tracker.observe({-1.8 - 0.045 * frame, 0.2, 3.5});
  ASSERT_TRUE(tracker.side_heading());
  EXPECT_LT(tracker.side_heading()->x, -0.99);
}

TEST(HeadingTracker, TheAssumptionEndsWhenThePersonStandsAtTheEdge) {
  HeadingTracker tracker;
  tracker.assume_entering(cv::Rect(12, 70, 60, 140), kMatchable);
  int assumed_frames = 0;
  for (int frame = 0; frame < 30; ++frame) {
    tracker.observe({-1.8 + 0.004 * (frame % 2), 0.2, 3.5});
    if (tracker.side_heading()) ++assumed_frames;
  }
  EXPECT_GT(assumed_frames, 5);  // held for the first frames of the track
  EXPECT_FALSE(tracker.side_heading());
  EXPECT_LT(assumed_frames, 30);
}

TEST(HeadingTracker, APersonWhoWalkedInAndStopsGetsNoEnteringHeadingBack) {
  HeadingTracker tracker;
  tracker.assume_entering(cv::Rect(12, 70, 60, 140), kMatchable);
  cv::Point3d com(-1.8, 0.2, 3.5);
  for (int frame = 0; frame < 20; ++frame, com.x += 0.045) tracker.observe(com);  // walks in
  ASSERT_TRUE(tracker.heading());
  for (int frame = 0; frame < 30; ++frame) tracker.observe(com);  // stops in the view
  EXPECT_FALSE(tracker.heading());
  EXPECT_FALSE(tracker.side_heading());
}

TEST(HandsByDepth, OnlyAClearContradictionSwapsTheArmModelsHands) {
  // Walking to +x the person's left points away from the camera (+z).
  const cv::Point2d walking_right(1.0, 0.0);
  const cv::Point3d near(0.0, 0.5, 3.8), far(0.0, 0.5, 4.4);
  EXPECT_FALSE(hands_contradict_their_labels({far, near}, walking_right));  // the left hand is the far one
  EXPECT_TRUE(hands_contradict_their_labels({near, far}, walking_right));   // 0.6 m the wrong way round
  // 0.3 m the wrong way round is within a hand depth's noise: the arm model stands.
  EXPECT_FALSE(hands_contradict_their_labels({near, near + cv::Point3d(0.0, 0.0, 0.3)}, walking_right));
  // Walking toward the camera (-z) the person's left is at larger x.
  const cv::Point2d walking_toward(0.0, -1.0);
  const cv::Point3d at_smaller_x(-0.3, 0.5, 4.0), at_larger_x(0.3, 0.5, 4.0);
  EXPECT_TRUE(hands_contradict_their_labels({at_smaller_x, at_larger_x}, walking_toward));
  EXPECT_FALSE(hands_contradict_their_labels({at_larger_x, at_smaller_x}, walking_toward));
}

}  // namespace
}  // namespace smc::pose
