#include "metrics/path_speed.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "metrics/motion.h"

namespace smc::metrics {
namespace {

constexpr double kFrameS = 1.0 / 30;
constexpr double kWindowS = 1.5;
constexpr int kAccelLag = 5;

PathSpeedEstimator estimator() { return PathSpeedEstimator(kWindowS, 0.5, 10.0, kAccelLag); }

TEST(PathSpeedEstimator, NothingUntilTheHistorySpansMostOfTheWindow) {
  PathSpeedEstimator path = estimator();
  const cv::Point3d velocity(1.1, 0.0, -0.6);
  for (int i = 0; i < 60; ++i) {
    const double t = i * kFrameS;
    const Kinematics k = path.update(cv::Point3d(0.2, 1.0, 3.5) + velocity * t, t);
    // 0.75 of 1.5 s is 1.125 s: frame 34 is the first whose history is that long.
    EXPECT_EQ(std::isnan(k.speed_mps), t < 0.75 * kWindowS - 1e-9) << i;
    if (std::isfinite(k.speed_mps)) {
      EXPECT_NEAR(k.speed_mps, cv::norm(velocity), 1e-9) << i;
    }
  }
}

TEST(PathSpeedEstimator, FollowsAWalkAroundATurn) {
  // 1.3 m/s on a circle of 1.5 m: over 1.5 s the walker turns 75 degrees, and the straight line from the
  // window's first to its last position is 7 % shorter than the walk; the fitted path is within 3 %.
  PathSpeedEstimator path = estimator();
  constexpr double kSpeed = 1.3, kRadius = 1.5;
  const auto at = [&](double t) {
    const double angle = kSpeed / kRadius * t;
    return cv::Point3d(kRadius * std::cos(angle), 1.0, 4.0 + kRadius * std::sin(angle));
  };
  Kinematics k;
  for (int i = 0; i <= 90; ++i) k = path.update(at(i * kFrameS), i * kFrameS);
  EXPECT_NEAR(k.speed_mps, kSpeed, 0.03 * kSpeed);
  const double chord_mps = cv::norm(at(90 * kFrameS) - at(90 * kFrameS - kWindowS)) / kWindowS;
  EXPECT_LT(chord_mps, 0.95 * kSpeed);
}

TEST(PathSpeedEstimator, AveragesOutTheSwingOfEachStep) {
  // A side view: the centroid swings 5 cm forward and back at each step (two steps a second) on a 1.3 m/s walk.
  // Eq. 3.14 over 5 frames reads that swing as speed; the path over the window does not.
  PathSpeedEstimator path = estimator();
  SpeedEstimator five_frames(5, 0.5);
  constexpr double kSpeed = 1.3, kSwingM = 0.05, kStepHz = 2.0;
  double worst_path = 0.0, worst_five_frames = 0.0;
  for (int i = 0; i < 150; ++i) {
    const double t = i * kFrameS;
    const cv::Point3d com(kSpeed * t + kSwingM * std::sin(2 * std::numbers::pi * kStepHz * t), 1.0, 4.0);
    const Kinematics k = path.update(com, t), raw = five_frames.update(com, t);
    if (std::isfinite(k.speed_mps)) worst_path = std::max(worst_path, std::abs(k.speed_mps - kSpeed));
    if (std::isfinite(raw.speed_mps)) worst_five_frames = std::max(worst_five_frames, std::abs(raw.speed_mps - kSpeed));
  }
  EXPECT_LT(worst_path, 0.05);
  EXPECT_GT(worst_five_frames, 0.3);
}

TEST(PathSpeedEstimator, ConstantAccelerationIsRecovered) {
  // Along a straight line the path's mean speed is the speed at the window's middle, so eq. 3.15 gives a.
  PathSpeedEstimator path = estimator();
  constexpr double kAccel = 0.4;
  Kinematics k;
  for (int i = 0; i < 80; ++i) {
    const double t = i * kFrameS;
    k = path.update({0.5 + 0.5 * kAccel * t * t, 1.0, 3.5}, t);
  }
  const double t = 79 * kFrameS;
  EXPECT_NEAR(k.speed_mps, kAccel * (t - kWindowS / 2), 1e-6);
  EXPECT_NEAR(k.accel_mps2, kAccel, 1e-6);
}

TEST(PathSpeedEstimator, AGapOrARestartedTrackStartsAgain) {
  PathSpeedEstimator path = estimator();
  Kinematics k;
  for (int i = 0; i < 60; ++i) k = path.update({i * 0.04, 1, 3}, i * kFrameS);
  ASSERT_NEAR(k.speed_mps, 1.2, 1e-9);
  // Lost for a second: the old track says nothing about the new one.
  k = path.update({3.0, 1, 3}, 3.0);
  EXPECT_TRUE(std::isnan(k.speed_mps));
  // Seen again 3.4 m away on the next frame (a re-entry, 100 m/s): no speed either.
  for (int i = 1; i < 40; ++i) k = path.update({3.0 + i * 0.04, 1, 3}, 3.0 + i * kFrameS);
  ASSERT_TRUE(std::isfinite(k.speed_mps));
  k = path.update({-0.4, 1, 3}, 3.0 + 40 * kFrameS);
  EXPECT_TRUE(std::isnan(k.speed_mps));
  EXPECT_TRUE(std::isnan(k.accel_mps2));
}

}  // namespace
}  // namespace smc::metrics
