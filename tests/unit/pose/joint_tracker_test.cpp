#include "pose/joint_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "unit/segment/test_geometry.h"

namespace smc::pose {
namespace {

using core::Keypoint;
using core::TrackState;

constexpr double kFrameS = 1.0 / 30;

void set_measured(core::KeypointEstimate& joint, const cv::Point3d& p, const stereo::RectifiedGeometry& g) {
  joint.found = true;
  joint.position_m = p;
  joint.pixel = g.project(p);
  joint.depth = core::DepthSource::kDirect;
  joint.confidence = 1.0;
}

core::Skeleton measured_waist(const cv::Point3d& p, const stereo::RectifiedGeometry& g) {
  core::Skeleton s;
  s.model_level = 5;
  set_measured(s[Keypoint::kWaist], p, g);
  return s;
}

cv::Point3d walk(double t) { return {-1.0 + 1.2 * t, 0.1, 4.0}; }  // 1.2 m/s to the right

// Feeds the tracker a second of walk()'s waist; returns the next frame's index.
int walked_a_second(JointTracker& tracker, const stereo::RectifiedGeometry& g) {
  constexpr int kFrames = 30;
  for (int frame = 0; frame < kFrames; ++frame) {
    core::Skeleton s = measured_waist(walk(frame * kFrameS), g);
    tracker.update(s, frame * kFrameS);
  }
  return kFrames;
}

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
  int frame = walked_a_second(tracker, g);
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

// A measurement rejected for its depth keeps its pixel, which the image got right; one rejected 0.5 m up (a
// silhouette merged with the background above the head: 30 px at 4 m) is wrong in the image too, and takes the
// prediction's pixel.
TEST(JointTracker, ARejectedJointKeepsItsPixelOnlyWhereTheImageAgreesWithThePrediction) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  const TrackingOptions options;
  JointTracker tracker(options, g);
  int frame = walked_a_second(tracker, g);
  const cv::Point3d deeper = walk(frame * kFrameS) + cv::Point3d(0, 0, 0.6);
  core::Skeleton depth_outlier = measured_waist(deeper, g);
  tracker.update(depth_outlier, frame * kFrameS);
  ASSERT_EQ(depth_outlier[Keypoint::kWaist].track, TrackState::kRejected);
  EXPECT_EQ(depth_outlier[Keypoint::kWaist].pixel, g.project(deeper));
  ++frame;
  const cv::Point3d higher = walk(frame * kFrameS) + cv::Point3d(0, -0.5, 0);
  core::Skeleton image_outlier = measured_waist(higher, g);
  tracker.update(image_outlier, frame * kFrameS);
  const core::KeypointEstimate& w = image_outlier[Keypoint::kWaist];
  ASSERT_EQ(w.track, TrackState::kRejected);
  EXPECT_EQ(w.measured_pixel, g.project(higher));
  EXPECT_LT(cv::norm(w.pixel - g.project(walk(frame * kFrameS))), 1.0);
  EXPECT_EQ(w.pixel, g.project(w.position_m));
}

// A sharp turn back: walking right at 1.2 m/s, then braking at 8 m/s^2 and walking back (a turn of 0.3 m radius
// needs about 5 m/s^2 across the path). The constant-velocity prediction lags; the fading-memory step widens the
// covariance while the innovations keep falling on one side, so the filtered waist catches up sooner than with
// fixed covariances.
double lag_in_a_turn_m(const TrackingOptions& options) {
  constexpr double kBrakingMps2 = 8.0;
  const stereo::RectifiedGeometry g = test::make_geometry();
  JointTracker tracker(options, g);
  const auto turning = [](double t) {
    const double turning_s = std::max(0.0, t - 1.0);
    return walk(t) - cv::Point3d(0.5 * kBrakingMps2 * turning_s * turning_s, 0, 0);
  };
  double lag_m = 0;
  for (int frame = 0; frame < 45; ++frame) {
    core::Skeleton s = measured_waist(turning(frame * kFrameS), g);
    tracker.update(s, frame * kFrameS);
    if (frame >= 30) lag_m += cv::norm(s[Keypoint::kWaist].position_m - turning(frame * kFrameS)) / 15.0;
  }
  return lag_m;
}

TEST(JointTracker, CatchesUpWithATurnSoonerThanAFixedFilter) {
  TrackingOptions fixed;
  fixed.manoeuvre_drift = 100.0;  // never a manoeuvre
  const double fixed_lag_m = lag_in_a_turn_m(fixed);
  const double lag_m = lag_in_a_turn_m(TrackingOptions{});
  EXPECT_LT(lag_m, 0.7 * fixed_lag_m) << fixed_lag_m;
}

struct TrackedFrame {
  int frame;
  double filtered_error_m, measured_error_m;
};

// One joint tracked over eight draws of zero-mean Gaussian measurement noise (these deviations per axis): the true
// path and the measured one (before the noise) by frame; the first second of each draw, where the velocity is still
// being learnt, is left out.
std::vector<TrackedFrame> track_noisy(Keypoint joint, const std::function<cv::Point3d(int)>& truth,
                                      const std::function<cv::Point3d(int)>& measured, const cv::Point3d& noise_m,
                                      const TrackingOptions& options = {}) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<TrackedFrame> frames;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    JointTracker tracker(options, g);
    std::mt19937 rng(seed);
    for (int frame = 0; frame < 300; ++frame) {
      const cv::Point3d error(noise_m.x * noise(rng), noise_m.y * noise(rng), noise_m.z * noise(rng));
      core::Skeleton s;
      s.model_level = 6;
      set_measured(s[joint], measured(frame) + error, g);
      tracker.update(s, frame * kFrameS);
      if (frame < 30) continue;
      frames.push_back(
          {frame, cv::norm(s[joint].position_m - truth(frame)), cv::norm(s[joint].measured_m - truth(frame))});
    }
  }
  return frames;
}

double mean_filtered_error_m(const std::vector<TrackedFrame>& frames, const std::function<bool(int)>& counted) {
  double sum = 0;
  int count = 0;
  for (const TrackedFrame& f : frames) {
    if (!counted(f.frame)) continue;
    sum += f.filtered_error_m;
    ++count;
  }
  return sum / count;
}

// Zero-mean noise does not look like a manoeuvre: the fading memory stays off and the filter smooths, over several
// frames (stereo's depth noise 5-6 m away is larger than a walker's trunk moves from step to step).
TEST(JointTracker, SmoothsMeasurementNoiseWithoutTakingItForAManoeuvre) {
  const auto path = [](int frame) { return walk(frame * kFrameS); };
  const std::vector<TrackedFrame> frames = track_noisy(Keypoint::kWaist, path, path, {0.05, 0.05, 0.05});
  double filtered = 0, measured = 0;
  for (const TrackedFrame& f : frames) {
    filtered += f.filtered_error_m;
    measured += f.measured_error_m;
  }
  EXPECT_LT(filtered / measured, 0.4);  // 0.46 at accel_noise_body_mps2 3
}

// A walker's foot: it stands for 60 % of a 1.1 s stride, then swings 1.32 m forward in 0.44 s, up to 6 m/s, and
// lifts by 0.1 m.
cv::Point3d striding_foot(double t) {
  constexpr double kStrideS = 1.1, kSwingS = 0.44, kStrideM = 1.32;
  const double stride = std::floor(t / kStrideS);
  const double swing = std::clamp((t - stride * kStrideS - (kStrideS - kSwingS)) / kSwingS, 0.0, 1.0);
  const double forward = kStrideM * (stride + swing - std::sin(2 * CV_PI * swing) / (2 * CV_PI));
  return {-1.0 + forward, 0.9 - 0.05 * (1 - std::cos(2 * CV_PI * swing)), 4.0};
}

// The foot finder's typical gross error: for a frame the foot point lands on the other foot (the legs cross, the far
// leg merges with the near one). The white acceleration noise of the limbs has to follow the swing, yet not follow
// such a jump: at accel_noise_limb_mps2 25 the filtered foot went 0.31 m off at the jumps (0.26 at 15), and below 10
// it lags the swing (0.105 m off elsewhere at 25, 0.104 at 15, 0.108 at 6).
TEST(JointTracker, FollowsAStridingFootButNotItsJumpsToTheOtherFoot) {
  const auto jumps = [](int frame) { return frame % 10 == 7; };
  const auto truth = [](int frame) { return striding_foot(frame * kFrameS); };
  const auto measured = [&](int frame) {
    const double t = frame * kFrameS;
    return jumps(frame) ? striding_foot(t + 0.55) - cv::Point3d(0.66, 0, 0) : striding_foot(t);
  };
  const std::vector<TrackedFrame> frames = track_noisy(Keypoint::kFootLeft, truth, measured, {0.05, 0.05, 0.12});
  EXPECT_LT(mean_filtered_error_m(frames, jumps), 0.28);
  EXPECT_LT(mean_filtered_error_m(frames, [&](int frame) { return !jumps(frame); }), 0.106);
}

// A long walk that keeps fading the covariance (a weave the constant-velocity model lags behind, and noisy depth):
// each fading step multiplies the rounding error of the textbook update P - K H P, and after a few hundred frames
// the covariance was no longer positive definite (seen on tour seed 203 with accel_noise_body_mps2 1 and
// manoeuvre_fading 5: a filtered head 25 m away). The update keeps it symmetric and positive definite.
TEST(JointTracker, StaysOnTheMeasurementsThroughLongFadingMemory) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  TrackingOptions options;
  options.accel_noise_body_mps2 = 1.0;
  options.manoeuvre_fading = 5.0;
  options.manoeuvre_drift = 0.0;  // every frame a manoeuvre
  JointTracker tracker(options, g);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  double worst_m = 0;
  for (int frame = 0; frame < 900; ++frame) {
    const double t = frame * kFrameS;
    const cv::Point3d truth(-1.0 + 0.6 * std::sin(0.8 * t), 0.1, 4.5 + 0.8 * std::sin(1.3 * t));
    core::Skeleton s = measured_waist(truth + cv::Point3d(noise(rng), noise(rng), 2 * noise(rng)), g);
    tracker.update(s, t);
    worst_m = std::max(worst_m, cv::norm(s[Keypoint::kWaist].position_m - truth));
  }
  EXPECT_LT(worst_m, 0.5);
}

core::Skeleton measured_hips(const cv::Point3d& left, const cv::Point3d& right, const stereo::RectifiedGeometry& g) {
  core::Skeleton s = measured_waist(0.5 * (left + right), g);
  set_measured(s[Keypoint::kHipLeft], left, g);
  set_measured(s[Keypoint::kHipRight], right, g);
  return s;
}

// Walking away from the camera after a start the side keeper took for facing it: when the labels of the hips
// swap, each track follows its label at once, instead of rejecting the measurement and then lagging across.
TEST(JointTracker, TracksFollowTheSideKeepersSwapOfAPair) {
  const stereo::RectifiedGeometry g = test::make_geometry();
  JointTracker tracker(TrackingOptions{}, g);
  const cv::Point3d half_width(0.15, 0, 0);
  int frame = 0;
  for (; frame < 10; ++frame) {
    const cv::Point3d waist = walk(frame * kFrameS);
    core::Skeleton s = measured_hips(waist + half_width, waist - half_width, g);
    tracker.update(s, frame * kFrameS);
  }
  for (; frame < 13; ++frame) {
    const cv::Point3d waist = walk(frame * kFrameS);
    core::Skeleton s = measured_hips(waist - half_width, waist + half_width, g);
    tracker.update(s, frame * kFrameS);
    for (const Keypoint k : {Keypoint::kHipLeft, Keypoint::kHipRight}) {
      EXPECT_EQ(s[k].track, TrackState::kFiltered) << frame;
      EXPECT_LT(cv::norm(s[k].position_m - s[k].measured_m), 0.03) << frame;
    }
  }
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
