#include "pose/joint_tracker.h"

#include <gtest/gtest.h>

#include <random>

#include "unit/segment/test_geometry.h"

namespace smc::pose {
namespace {

using core::Keypoint;
using core::TrackState;

constexpr double kFrameS = 1.0 / 30;

core::Skeleton measured_waist(const cv::Point3d& p, const stereo::RectifiedGeometry& g) {
  core::Skeleton s;
  s.model_level = 5;
  core::KeypointEstimate& w = s[Keypoint::kWaist];
  w.found = true;
  w.position_m = p;
  w.pixel = g.project(p);
  w.depth = core::DepthSource::kDirect;
  w.confidence = 1.0;
  return s;
}

cv::Point3d walk(double t) { return {-1.0 + 1.2 * t, 0.1, 4.0}; }  // 1.2 m/s to the right

TEST(JointTracker, PredictsAConstantVelocityTrackThroughAGap) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  TrackingOptions options;
  JointTracker tracker(options, g);
  int frame = 0;
  for (; frame < 30; ++frame) {
    core::Skeleton s = measured_waist(walk(frame * kFrameS), g);
    tracker.update(s, frame * kFrameS);
    EXPECT_EQ(s[Keypoint::kWaist].track, TrackState::kFiltered);
  }
  // Occluded for max_coast_frames: predicted, close to the true track, with its pixel the projection.
  for (int gap = 0; gap < options.max_coast_frames; ++gap, ++frame) {
    core::Skeleton s;
    s.model_level = 3;
    tracker.update(s, frame * kFrameS);
    const core::KeypointEstimate& w = s[Keypoint::kWaist];
    ASSERT_TRUE(w.found);
    EXPECT_EQ(w.track, TrackState::kPredicted);
    EXPECT_FALSE(w.has_measured);
    EXPECT_LT(cv::norm(w.position_m - walk(frame * kFrameS)), 0.01) << gap;
    EXPECT_LT(cv::norm(w.pixel - g.project(walk(frame * kFrameS))), 1.0);
    EXPECT_LT(w.confidence, 0.6);
  }
  // Beyond the coasting limit the joint is no longer emitted.
  core::Skeleton s;
  tracker.update(s, frame * kFrameS);
  EXPECT_FALSE(s[Keypoint::kWaist].found);
}

TEST(JointTracker, RejectsAnOutlierAndRestartsWhenTheMeasurementPersists) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  TrackingOptions options;
  JointTracker tracker(options, g);
  int frame = 0;
  for (; frame < 30; ++frame) {
    core::Skeleton s = measured_waist(walk(frame * kFrameS), g);
    tracker.update(s, frame * kFrameS);
  }
  // One frame 0.6 m off in depth (a background disparity): rejected, the prediction emitted instead.
  const cv::Point3d outlier = walk(frame * kFrameS) + cv::Point3d(0, 0, 0.6);
  core::Skeleton s = measured_waist(outlier, g);
  tracker.update(s, frame * kFrameS);
  const core::KeypointEstimate& w = s[Keypoint::kWaist];
  EXPECT_EQ(w.track, TrackState::kRejected);
  EXPECT_TRUE(w.has_measured);
  EXPECT_EQ(w.measured_m, outlier);
  EXPECT_LT(cv::norm(w.position_m - walk(frame * kFrameS)), 0.02);
  ++frame;
  // The track is not disturbed by it: the next good measurement is accepted.
  core::Skeleton next = measured_waist(walk(frame * kFrameS), g);
  tracker.update(next, frame * kFrameS);
  EXPECT_EQ(next[Keypoint::kWaist].track, TrackState::kFiltered);
  ++frame;
  // A jump that persists (the person really is elsewhere) restarts the track after max_rejections frames.
  TrackState last = TrackState::kRejected;
  for (int i = 0; i <= options.max_rejections; ++i, ++frame) {
    core::Skeleton far = measured_waist(walk(frame * kFrameS) + cv::Point3d(1.0, 0, 0), g);
    tracker.update(far, frame * kFrameS);
    last = far[Keypoint::kWaist].track;
    if (i < options.max_rejections) {
      EXPECT_EQ(last, TrackState::kRejected) << i;
    }
  }
  EXPECT_EQ(last, TrackState::kFiltered);
}

TEST(JointTracker, SmoothsMeasurementNoise) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  JointTracker tracker(TrackingOptions{}, g);
  std::mt19937 rng(3);
  std::normal_distribution<double> depth_noise(0.0, 0.06);
  double raw_error = 0, filtered_error = 0;
  for (int frame = 0; frame < 120; ++frame) {
    const cv::Point3d truth = walk(frame * kFrameS);
    core::Skeleton s = measured_waist(truth + cv::Point3d(0, 0, depth_noise(rng)), g);
    tracker.update(s, frame * kFrameS);
    if (frame < 20) continue;  // settling
    raw_error += std::abs(s[Keypoint::kWaist].measured_m.z - truth.z);
    filtered_error += std::abs(s[Keypoint::kWaist].position_m.z - truth.z);
  }
  EXPECT_LT(filtered_error, 0.6 * raw_error);
}

TEST(JointTracker, DisabledLeavesTheSkeletonAlone) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  TrackingOptions options;
  options.enabled = false;
  JointTracker tracker(options, g);
  core::Skeleton s = measured_waist(walk(0), g);
  tracker.update(s, 0.0);
  EXPECT_EQ(s[Keypoint::kWaist].track, TrackState::kUntracked);
  EXPECT_FALSE(s[Keypoint::kWaist].has_measured);
}

TEST(TrackingOptions, ValidateNamesTheField) {
  TrackingOptions options;
  options.gate_sigmas = 0.5;
  const std::vector<std::string> errors = options.validate();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("tracking.gate_sigmas"), std::string::npos) << errors[0];
}

}  // namespace
}  // namespace smc::pose
