#include "metrics/motion.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace smc::metrics {
namespace {

constexpr double kFrameS = 1.0 / 30;

TEST(SpeedEstimator, ConstantVelocityWithinOnePercentAndNoAcceleration) {
  SpeedEstimator estimator(5, 0.5);
  const cv::Point3d velocity(1.1, -0.05, 0.6);  // m/s
  const double speed = cv::norm(velocity);
  for (int i = 0; i < 40; ++i) {
    const double t = i * kFrameS;
    const Kinematics k = estimator.update(cv::Point3d(0.2, 1.0, 3.5) + velocity * t, t);
    if (i < 5) {
      EXPECT_TRUE(std::isnan(k.speed_mps)) << i;  // eq. 3.14 needs frame i - 5
    } else {
      EXPECT_NEAR(k.speed_mps, speed, 0.01 * speed) << i;
    }
    if (i < 10) {
      EXPECT_TRUE(std::isnan(k.accel_mps2)) << i;  // eq. 3.15 needs the speed of frame i - 5
    } else {
      EXPECT_NEAR(k.accel_mps2, 0.0, 1e-6) << i;
    }
  }
}

TEST(SpeedEstimator, ConstantAccelerationIsRecovered) {
  // x = a t^2 / 2: s_i is the mean velocity over the window, a (t_i + t_{i-5}) / 2, and eq. 3.15 returns a.
  SpeedEstimator estimator(5, 0.5);
  constexpr double kAccel = 0.8;
  Kinematics k;
  for (int i = 0; i < 60; ++i) {
    const double t = i * kFrameS;
    k = estimator.update({0.5 * kAccel * t * t, 1.0, 3.5}, t);
    if (i >= 10) {
      EXPECT_NEAR(k.accel_mps2, kAccel, 0.01 * kAccel) << i;
    }
  }
  const double t = 59 * kFrameS, t5 = 54 * kFrameS;
  EXPECT_NEAR(k.speed_mps, kAccel * (t + t5) / 2, 1e-9);
}

TEST(SpeedEstimator, UsesTheTimestampsNotTheFrameCount) {
  // At 15 frames/s the same walk gives the same speed in m/s (the report's "/ 5" assumed its frame rate).
  SpeedEstimator estimator(5, 0.5);
  Kinematics k;
  for (int i = 0; i < 8; ++i) k = estimator.update({1.3 * i / 15.0, 1, 3}, i / 15.0);
  EXPECT_NEAR(k.speed_mps, 1.3, 1e-9);
}

TEST(SpeedEstimator, AGapInTheTrackStartsAgain) {
  SpeedEstimator estimator(5, 0.5);
  for (int i = 0; i < 12; ++i) estimator.update({i * 0.04, 1, 3}, i * kFrameS);
  // The person was lost for a second and is seen again 2 m away: no speed from the old track.
  Kinematics k = estimator.update({2.5, 1, 3}, 1.5);
  EXPECT_TRUE(std::isnan(k.speed_mps));
  for (int i = 1; i <= 5; ++i) k = estimator.update({2.5 + i * 0.04, 1, 3}, 1.5 + i * kFrameS);
  EXPECT_NEAR(k.speed_mps, 1.2, 1e-9);
  EXPECT_TRUE(std::isnan(k.accel_mps2));
}

TEST(SpeedEstimator, AStepFasterThanTheLimitStartsAgain) {
  SpeedEstimator estimator(5, 0.5, 10.0);
  for (int i = 0; i < 12; ++i) estimator.update({1.6 + i * 0.04, 1, 3}, i * kFrameS);
  // The track restarts 3.4 m away one frame later (a re-entry): 100 m/s is not the person's speed.
  Kinematics k = estimator.update({-1.8, 1, 3}, 12 * kFrameS);
  EXPECT_TRUE(std::isnan(k.speed_mps));
  for (int i = 1; i <= 5; ++i) k = estimator.update({-1.8 + i * 0.04, 1, 3}, (12 + i) * kFrameS);
  EXPECT_NEAR(k.speed_mps, 1.2, 1e-9);
}

TEST(SpeedEstimator, AStepBelowTheLimitIsMotion) {
  SpeedEstimator estimator(5, 0.5, 10.0);
  Kinematics k;
  // 0.3 m a frame (9 m/s) is within the limit: the speed is measured, not restarted.
  for (int i = 0; i <= 5; ++i) k = estimator.update({i * 0.3, 1, 3}, i * kFrameS);
  EXPECT_NEAR(k.speed_mps, 9.0, 1e-9);
}

TEST(CyclicArea, CountsThePixelsBelowTheCentreOfMass) {
  // Eq. 3.10 on a hand-drawn mask: rows from the row of the centre of mass down.
  cv::Mat mask = cv::Mat::zeros(100, 100, CV_8UC1);
  cv::rectangle(mask, cv::Rect(40, 10, 20, 50), cv::Scalar(255), cv::FILLED);  // body, rows 10..59
  cv::rectangle(mask, cv::Rect(30, 60, 8, 30), cv::Scalar(255), cv::FILLED);   // legs, rows 60..89
  cv::rectangle(mask, cv::Rect(62, 60, 8, 30), cv::Scalar(255), cv::FILLED);
  const cv::Moments m = cv::moments(mask, true);
  const int split_row = static_cast<int>(std::ceil(m.m01 / m.m00));
  int expected = 0;
  for (int y = split_row; y < 100; ++y) expected += cv::countNonZero(mask.row(y));
  EXPECT_EQ(cyclic_area_px(mask, cv::Rect(0, split_row, 100, 100 - split_row)), expected);
  EXPECT_EQ(expected, 20 * (60 - split_row) + 2 * 8 * 30);
}

}  // namespace
}  // namespace smc::metrics
