#include "metrics/metrics_tracker.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "core/check.h"
#include "segment/silhouette.h"
#include "unit/segment/test_geometry.h"

namespace smc::metrics {
namespace {

using core::Keypoint;

constexpr double kFrameS = 1.0 / 30;

cv::Mat walker_mask() {
  cv::Mat mask = cv::Mat::zeros(240, 320, CV_8UC1);
  cv::circle(mask, {160, 70}, 10, cv::Scalar(255), cv::FILLED);
  cv::rectangle(mask, cv::Rect(148, 80, 25, 60), cv::Scalar(255), cv::FILLED);
  cv::rectangle(mask, cv::Rect(144, 140, 8, 60), cv::Scalar(255), cv::FILLED);
  cv::rectangle(mask, cv::Rect(168, 140, 8, 60), cv::Scalar(255), cv::FILLED);
  return mask;
}

core::Skeleton skeleton_with_waist(const cv::Point2d& pixel, const cv::Point3d& position_m) {
  core::Skeleton s;
  s.model_level = 1;
  s[Keypoint::kWaist].found = true;
  s[Keypoint::kWaist].pixel = pixel;
  s[Keypoint::kWaist].position_m = position_m;
  s[Keypoint::kWaist].depth = core::DepthSource::kDirect;
  return s;
}

class MetricsFixture : public ::testing::Test {
 protected:
  MetricsFixture() : disparity_(test::constant_disparity(geometry_.image_size, 8.0)) {}

  core::Metrics update(MetricsTracker& tracker, const cv::Mat& mask, const core::Skeleton& skeleton, double t) {
    const segment::Silhouette person = segment::silhouette_from_mask(mask, 8.0, geometry_);
    stereo::DepthLookup depth(disparity_, geometry_, stereo::StereoOptions{}, person.mask);
    return tracker.update(person, skeleton, depth, t);
  }

  stereo::RectifiedGeometry geometry_ = test::make_geometry();
  cv::Mat disparity_;
};

TEST_F(MetricsFixture, CyclicAreaIsTheSilhouetteBelowTheCentreOfMass) {
  const cv::Mat mask = walker_mask();
  const cv::Moments m = cv::moments(mask, true);
  const double com_y = m.m01 / m.m00;
  int below = 0;
  for (int y = 0; y < mask.rows; ++y) {
    if (y >= com_y) below += cv::countNonZero(mask.row(y));
  }
  MetricsTracker tracker{MetricsOptions{}};
  const core::Metrics metrics = update(tracker, mask, skeleton_with_waist({m.m10 / m.m00, com_y}, {0, 0, 3.7}), 0);
  EXPECT_DOUBLE_EQ(metrics.cyclic_area_px, below);
}

TEST_F(MetricsFixture, AxesAndBoxesOfTheWholeUpperAndLowerBody) {
  const cv::Mat mask = walker_mask();
  MetricsTracker tracker{MetricsOptions{}};
  const core::Metrics metrics = update(tracker, mask, skeleton_with_waist({160, 130}, {0, 0, 3.7}), 0);
  for (const core::PrincipalAxis* axis : {&metrics.axis_whole, &metrics.axis_upper, &metrics.axis_lower}) {
    ASSERT_TRUE(axis->valid);
    EXPECT_NEAR(std::abs(axis->angle_rad), CV_PI / 2, 0.05);  // upright
  }
  ASSERT_TRUE(metrics.box_whole.valid && metrics.box_upper.valid && metrics.box_lower.valid);
  EXPECT_EQ(cv::Rect(metrics.box_whole.axis_aligned), cv::Rect(144, 60, 32, 140));
  // The upper and lower boxes meet at the row of the centre of mass and together make the whole.
  const cv::Rect upper(metrics.box_upper.axis_aligned), lower(metrics.box_lower.axis_aligned);
  EXPECT_EQ(upper.y, 60);
  EXPECT_EQ(upper.y + upper.height, lower.y);
  EXPECT_EQ(lower.y + lower.height, 200);
  EXPECT_EQ(lower.width, 32);
  EXPECT_NEAR(metrics.box_whole.oriented.size.width, 140, 1.0);  // along the upright axis
  EXPECT_NEAR(metrics.box_whole.oriented.size.height, 32, 1.0);
  ASSERT_TRUE(metrics.box_3d.valid);
  EXPECT_NEAR(metrics.box_3d.min_m.z, geometry_.depth_at_disparity(8.0), 1e-9);
}

TEST_F(MetricsFixture, SpeedAndAccelerationFromTheWaistTrack) {
  const cv::Mat mask = walker_mask();
  MetricsTracker tracker{MetricsOptions{}};
  const cv::Point3d velocity(1.4, 0, -0.3);
  core::Metrics metrics;
  for (int i = 0; i < 15; ++i) {
    const double t = 100.0 + i * kFrameS;
    const cv::Point3d com = cv::Point3d(-1, 0.1, 4) + velocity * (i * kFrameS);
    metrics = update(tracker, mask, skeleton_with_waist({160, 130}, com), t);
    ASSERT_TRUE(metrics.has_com);
    EXPECT_EQ(metrics.com_m, com);
    EXPECT_EQ(metrics.com_px, cv::Point2d(160, 130));
    EXPECT_EQ(std::isnan(metrics.speed_mps), i < 5) << i;
  }
  EXPECT_NEAR(metrics.speed_mps, cv::norm(velocity), 0.01 * cv::norm(velocity));
  EXPECT_NEAR(metrics.accel_mps2, 0.0, 1e-6);
}

TEST_F(MetricsFixture, ARestartedWaistTrackRestartsTheFilteredSpeed) {
  const cv::Mat mask = walker_mask();
  MetricsOptions options;
  options.filtered_speed_window_s = 0.2;  // six frames: a speed from the sixth frame of each track
  MetricsTracker tracker{options};
  core::Metrics metrics;
  for (int i = 0; i < 16; ++i) {
    // The walker leaves on the right and re-enters on the left at frame 10; the tracker restarts there.
    const double x = i < 10 ? 1.6 + i * 0.04 : -1.8 + (i - 10) * 0.04;
    core::Skeleton skeleton = skeleton_with_waist({160, 130}, {x, 0.1, 3.5});
    skeleton[Keypoint::kWaist].track = core::TrackState::kFiltered;
    metrics = update(tracker, mask, skeleton, i * kFrameS);
    EXPECT_EQ(std::isnan(metrics.speed_filtered_mps), i < 5 || (i >= 10 && i < 15)) << i;
    if (std::isfinite(metrics.speed_filtered_mps)) {
      EXPECT_NEAR(metrics.speed_filtered_mps, 1.2, 1e-6) << i;
    }
  }
}

// The walking speed's path fit takes the measurement the tracker accepted, not the Kalman filter's value (which
// lags, here as a standing track), and the prediction where the measurement was an outlier.
TEST_F(MetricsFixture, TheWalkingSpeedFollowsTheAcceptedMeasurementsAndNotTheFiltersLag) {
  const cv::Mat mask = walker_mask();
  MetricsOptions options;
  options.filtered_speed_window_s = 0.2;
  MetricsTracker tracker{options};
  core::Metrics metrics;
  for (int i = 0; i < 12; ++i) {
    const cv::Point3d measured(-1.0 + i * 0.04, 0.1, 3.5);                        // 1.2 m/s
    core::Skeleton skeleton = skeleton_with_waist({160, 130}, {-1.0, 0.1, 3.5});  // the filter has not moved
    core::KeypointEstimate& waist = skeleton[Keypoint::kWaist];
    waist.has_measured = true;
    waist.measured_m = measured;
    // An outlier on frame 8: far off, and the tracker kept its prediction, which is on the walk.
    waist.track = i == 8 ? core::TrackState::kRejected : core::TrackState::kFiltered;
    if (i == 8) {
      waist.measured_m = measured + cv::Point3d(0, 0, 2.0);
      waist.position_m = measured;
    }
    metrics = update(tracker, mask, skeleton, i * kFrameS);
    if (i >= 5) {
      ASSERT_TRUE(std::isfinite(metrics.speed_filtered_mps)) << i;
      EXPECT_NEAR(metrics.speed_filtered_mps, 1.2, 1e-6) << i;
    }
  }
}

TEST(MetricsOptions, RejectsAFilteredSpeedWindowOutOfRange) {
  MetricsOptions options;
  options.filtered_speed_window_s = 0.05;
  const std::vector<std::string> errors = options.validate();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors.front().find("filtered_speed_window_s"), std::string::npos);
}

TEST(MetricsOptions, RejectsANonPositiveStepSpeedLimit) {
  MetricsOptions options;
  options.max_filtered_step_speed_mps = 0;
  const std::vector<std::string> errors = options.validate();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors.front().find("max_filtered_step_speed_mps"), std::string::npos);
}

TEST_F(MetricsFixture, NoWaistDepthMeansNoCentreOfMassAndNoSpeed) {
  const cv::Mat mask = walker_mask();
  MetricsTracker tracker{MetricsOptions{}};
  core::Skeleton skeleton = skeleton_with_waist({160, 130}, {0, 0, 0});
  skeleton[Keypoint::kWaist].depth = core::DepthSource::kNone;
  core::Metrics metrics;
  for (int i = 0; i < 8; ++i) metrics = update(tracker, mask, skeleton, i * kFrameS);
  EXPECT_FALSE(metrics.has_com);
  EXPECT_TRUE(std::isnan(metrics.speed_mps));
  EXPECT_TRUE(metrics.box_whole.valid);  // the 2D measurements do not need depth
  EXPECT_GT(metrics.cyclic_area_px, 0);
}

TEST_F(MetricsFixture, NobodyGivesEmptyMetrics) {
  MetricsTracker tracker{MetricsOptions{}};
  const core::Metrics metrics = update(tracker, cv::Mat::zeros(240, 320, CV_8UC1), core::Skeleton{}, 0);
  EXPECT_FALSE(metrics.has_com);
  EXPECT_FALSE(metrics.box_whole.valid);
  EXPECT_TRUE(std::isnan(metrics.cyclic_area_px));
}

TEST(MetricsOptions, ValidateNamesTheField) {
  MetricsOptions options;
  EXPECT_TRUE(options.validate().empty());
  options.speed_window_frames = 0;
  options.max_gap_s = 0;
  const std::vector<std::string> errors = options.validate();
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_NE(errors[0].find("metrics.speed_window_frames"), std::string::npos);
  EXPECT_NE(errors[1].find("metrics.max_gap_s"), std::string::npos);
  EXPECT_THROW(MetricsTracker tracker(options), core::CheckFailure);
}

}  // namespace
}  // namespace smc::metrics
