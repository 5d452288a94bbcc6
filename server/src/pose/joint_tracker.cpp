#include "pose/joint_tracker.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/check.h"
#include "core/validation.h"

namespace smc::pose {
namespace {

using core::Keypoint;
using core::TrackState;

constexpr int kState = 6, kMeasure = 3;
constexpr double kClearlyBetterFit = 0.25;     // a pair's crossed fit against its straight one (d2 sums)
constexpr double kInitialSpeedSigmaMps = 1.5;  // velocity uncertainty of a new track (walking pace)

bool is_limb(Keypoint k) {
  switch (k) {
    case Keypoint::kKneeLeft:
    case Keypoint::kKneeRight:
    case Keypoint::kFootLeft:
    case Keypoint::kFootRight:
    case Keypoint::kHandLeft:
    case Keypoint::kHandRight:
      return true;
    default:
      return false;
  }
}

cv::Point3d position_of(const cv::Mat& state) {
  return {state.at<double>(0), state.at<double>(1), state.at<double>(2)};
}

cv::Point3d velocity_of(const cv::Mat& state) {
  return {state.at<double>(3), state.at<double>(4), state.at<double>(5)};
}

bool is_measured(const core::KeypointEstimate& joint) { return joint.found && joint.depth != core::DepthSource::kNone; }

cv::Mat as_measurement(const cv::Point3d& p) { return (cv::Mat_<double>(3, 1) << p.x, p.y, p.z); }

// A measurement against the predicted state: its residual and the residual's covariance S = H P H' + R.
struct Innovation {
  cv::Mat residual;
  cv::Mat covariance;
};

Innovation innovation_of(const cv::KalmanFilter& f, const cv::Point3d& position_m) {
  return {as_measurement(position_m) - f.measurementMatrix * f.statePre,
          f.measurementMatrix * f.errorCovPre * f.measurementMatrix.t() + f.measurementNoiseCov};
}

// Squared Mahalanobis distance of an innovation.
double mahalanobis_d2(const Innovation& i) {
  const cv::Mat d2 = i.residual.t() * i.covariance.inv(cv::DECOMP_CHOLESKY) * i.residual;
  return d2.at<double>(0);
}

// cv::KalmanFilter::correct's covariance update P - K H P drifts from symmetry by rounding, and each fading step
// (follow_manoeuvre) multiplies that drift: after enough of them P was no longer positive definite and a track ran
// off (a filtered head 25 m away). The Joseph form (I - K H) P (I - K H)' + K R K', made exactly symmetric, keeps
// it a covariance.
void correct_stably(cv::KalmanFilter& f, const cv::Point3d& position_m) {
  f.correct(as_measurement(position_m));
  const cv::Mat i_kh = cv::Mat::eye(kState, kState, CV_64F) - f.gain * f.measurementMatrix;
  const cv::Mat joseph = i_kh * f.errorCovPre * i_kh.t() + f.gain * f.measurementNoiseCov * f.gain.t();
  f.errorCovPost = 0.5 * (joseph + joseph.t());
}

}  // namespace

std::vector<std::string> TrackingOptions::validate() const {
  core::Validator v("tracking");
  v.in_range("accel_noise_body_mps2", accel_noise_body_mps2, 0.01, 100.0);
  v.in_range("accel_noise_limb_mps2", accel_noise_limb_mps2, 0.01, 500.0);
  v.in_range("measurement_noise_xy_m", measurement_noise_xy_m, 0.001, 1.0);
  v.in_range("measurement_noise_z_m", measurement_noise_z_m, 0.001, 2.0);
  v.in_range("gate_sigmas", gate_sigmas, 1.0, 100.0);
  v.in_range("max_rejections", max_rejections, 0, 100);
  v.in_range("max_coast_frames", max_coast_frames, 0, 100);
  v.in_range("max_gap_s", max_gap_s, 0.01, 10.0);
  v.in_range("drift_smoothing", drift_smoothing, 0.01, 1.0);
  v.in_range("manoeuvre_drift", manoeuvre_drift, 0.0, 100.0);
  v.in_range("manoeuvre_fading", manoeuvre_fading, 1.0, 100.0);
  return v.take();
}

JointTracker::JointTracker(const TrackingOptions& options, const stereo::RectifiedGeometry& geometry)
    : options_(options), geometry_(geometry) {
  const std::vector<std::string> errors = options.validate();
  SMC_CHECK(errors.empty(), errors.front());
  const double sxy2 = options.measurement_noise_xy_m * options.measurement_noise_xy_m;
  const double sz2 = options.measurement_noise_z_m * options.measurement_noise_z_m;
  measurement_noise_ = (cv::Mat_<double>(3, 3) << sxy2, 0, 0, 0, sxy2, 0, 0, 0, sz2);
}

void JointTracker::reset() {
  for (Track& track : tracks_) track.alive = false;
  has_time_ = false;
}

void JointTracker::start(Track& track, const cv::Point3d& position_m) const {
  track.filter.init(kState, kMeasure, 0, CV_64F);
  track.filter.measurementMatrix = cv::Mat::eye(kMeasure, kState, CV_64F);
  measurement_noise_.copyTo(track.filter.measurementNoiseCov);
  track.filter.statePost = (cv::Mat_<double>(kState, 1) << position_m.x, position_m.y, position_m.z, 0, 0, 0);
  track.filter.errorCovPost = cv::Mat::zeros(kState, kState, CV_64F);
  measurement_noise_.copyTo(track.filter.errorCovPost(cv::Rect(0, 0, 3, 3)));
  const double v2 = kInitialSpeedSigmaMps * kInitialSpeedSigmaMps;
  for (int i = 3; i < kState; ++i) track.filter.errorCovPost.at<double>(i, i) = v2;
  track.alive = true;
  track.rejections = 0;
  track.coasted = 0;
  track.drift = {};
}

void JointTracker::predict(Track& track, double dt_s, double accel_noise_mps2) const {
  cv::KalmanFilter& f = track.filter;
  f.transitionMatrix = cv::Mat::eye(kState, kState, CV_64F);
  // Discrete white-noise acceleration: per axis q^2 [dt^4/4, dt^3/2; dt^3/2, dt^2].
  const double q2 = accel_noise_mps2 * accel_noise_mps2;
  const double pp = q2 * std::pow(dt_s, 4) / 4.0, pv = q2 * std::pow(dt_s, 3) / 2.0, vv = q2 * dt_s * dt_s;
  f.processNoiseCov = cv::Mat::zeros(kState, kState, CV_64F);
  for (int i = 0; i < 3; ++i) {
    f.transitionMatrix.at<double>(i, i + 3) = dt_s;
    f.processNoiseCov.at<double>(i, i) = pp;
    f.processNoiseCov.at<double>(i, i + 3) = pv;
    f.processNoiseCov.at<double>(i + 3, i) = pv;
    f.processNoiseCov.at<double>(i + 3, i + 3) = vv;
  }
  f.predict();
  // predict() leaves statePost/errorCovPost at the old values; a frame without correction must carry the
  // prediction forward.
  f.statePre.copyTo(f.statePost);
  f.errorCovPre.copyTo(f.errorCovPost);
}

double JointTracker::innovation_d2(const Track& track, const cv::Point3d& position_m) const {
  return mahalanobis_d2(innovation_of(track.filter, position_m));
}

void JointTracker::update_joint(Track& track, core::KeypointEstimate& joint, bool gated) const {
  const bool measured = is_measured(joint);
  if (measured) {
    joint.has_measured = true;
    joint.measured_m = joint.position_m;
    joint.measured_pixel = joint.pixel;
  }
  if (!track.alive) {
    if (!measured) return;
    start(track, joint.position_m);
    joint.track = TrackState::kFiltered;
    joint.velocity_mps = {};
    return;
  }
  if (measured) {
    if (gated) follow_manoeuvre(track, joint.position_m);
    const double d2 = innovation_d2(track, joint.position_m);
    const double gate2 = options_.gate_sigmas * options_.gate_sigmas;
    joint.innovation = std::sqrt(d2 / gate2);
    if (d2 <= gate2 || !gated) {
      correct_stably(track.filter, joint.position_m);
      track.rejections = 0;
      track.coasted = 0;
      joint.position_m = position_of(track.filter.statePost);
      joint.velocity_mps = velocity_of(track.filter.statePost);
      // The filtered point's pixel: the image position is smoothed too (a frame's silhouette jitters by a
      // couple of pixels); the measured pixel stays in measured_pixel.
      joint.pixel = geometry_.project(joint.position_m);
      joint.track = TrackState::kFiltered;
      joint.confidence *= 1.0 - 0.5 * std::min(1.0, d2 / gate2);  // a measurement near the gate is less certain
      return;
    }
    if (++track.rejections > options_.max_rejections) {
      // The measurement keeps disagreeing: the track is what is wrong (a missed turn, a swapped side).
      start(track, joint.position_m);
      joint.track = TrackState::kFiltered;
      joint.velocity_mps = {};
      joint.confidence *= 0.5;
      return;
    }
    joint.track = TrackState::kRejected;
  } else {
    if (!gated || ++track.coasted > options_.max_coast_frames) {
      track.alive = false;
      return;
    }
    joint.track = TrackState::kPredicted;
    joint.found = true;
    joint.depth = core::DepthSource::kBodyDepth;
  }
  // An outlier or an unmeasured joint: the prediction, less certain the longer it has coasted.
  joint.position_m = position_of(track.filter.statePost);
  joint.velocity_mps = velocity_of(track.filter.statePost);
  // A rejected measurement keeps its pixel when it lies near the prediction's (a depth outlier); one far from it in
  // the image as well is wrong there too, and takes the prediction's.
  if (!measured || off_the_prediction_in_the_image(track, joint)) joint.pixel = geometry_.project(joint.position_m);
  const int frames = std::max(track.coasted, track.rejections);
  joint.confidence = std::min(measured ? joint.confidence : 1.0, 0.6) / (1.0 + frames);
}

bool JointTracker::off_the_prediction_in_the_image(const Track& track, const core::KeypointEstimate& joint) const {
  const cv::Point3d predicted = position_of(track.filter.statePost);
  if (!(predicted.z > 0)) return false;
  const cv::Mat& p = track.filter.errorCovPost;
  const double sigma_m =
      std::sqrt(std::max(p.at<double>(0, 0), p.at<double>(1, 1)) + measurement_noise_.at<double>(0, 0));
  const double sigma_px = sigma_m * geometry_.focal_px / predicted.z;
  return cv::norm(joint.measured_pixel - geometry_.project(predicted)) > options_.gate_sigmas * sigma_px;
}

void JointTracker::follow_manoeuvre(Track& track, const cv::Point3d& position_m) const {
  cv::KalmanFilter& f = track.filter;
  // An outlier beyond the gate is rejected, not followed: it does not count as lag.
  const Innovation innovation = innovation_of(f, position_m);
  if (mahalanobis_d2(innovation) <= options_.gate_sigmas * options_.gate_sigmas) {
    cv::Vec3d normalized;
    for (int i = 0; i < kMeasure; ++i) {
      normalized[i] = innovation.residual.at<double>(i) / std::sqrt(innovation.covariance.at<double>(i, i));
    }
    track.drift = options_.drift_smoothing * normalized + (1.0 - options_.drift_smoothing) * track.drift;
  }
  if (cv::norm(track.drift) > options_.manoeuvre_drift) f.errorCovPre *= options_.manoeuvre_fading;
}

bool JointTracker::sides_swapped(const Track& left, const Track& right, const core::KeypointEstimate& left_joint,
                                 const core::KeypointEstimate& right_joint) const {
  if (!left.alive || !right.alive || !is_measured(left_joint) || !is_measured(right_joint)) return false;
  const double gate2 = options_.gate_sigmas * options_.gate_sigmas;
  const double straight_left = innovation_d2(left, left_joint.position_m);
  const double straight_right = innovation_d2(right, right_joint.position_m);
  const double crossed_left = innovation_d2(left, right_joint.position_m);
  const double crossed_right = innovation_d2(right, left_joint.position_m);
  // The crossed fit must be far the better one, and the straight one poor: hips seen from the side lie close
  // together and fit either way.
  const double straight = straight_left + straight_right, crossed = crossed_left + crossed_right;
  return straight > gate2 && std::max(crossed_left, crossed_right) <= gate2 && crossed < kClearlyBetterFit * straight;
}

void JointTracker::update(core::Skeleton& skeleton, double time_s) {
  if (!options_.enabled) return;
  const double dt_s = has_time_ ? time_s - last_time_s_ : 0.0;
  if (has_time_ && (dt_s <= 0 || dt_s > options_.max_gap_s)) reset();
  has_time_ = true;
  last_time_s_ = time_s;
  for (int i = 0; i < core::kJointCount; ++i) {
    Track& track = tracks_[static_cast<std::size_t>(i)];
    const auto k = static_cast<Keypoint>(i);
    if (track.alive) predict(track, dt_s, is_limb(k) ? options_.accel_noise_limb_mps2 : options_.accel_noise_body_mps2);
  }
  // The side keepers (pose/left_right.h) decide the labels; where they have swapped a pair, each track follows its
  // joint to the other side instead of rejecting the measurement, or lagging half-way across, for frames.
  for (int i = 0; i < core::kJointCount; ++i) {
    const auto k = static_cast<Keypoint>(i);
    const Keypoint other = core::mirrored(k);
    if (core::index_of(other) <= i || (is_limb(k) && !options_.gate_limbs)) continue;
    Track& track = tracks_[static_cast<std::size_t>(i)];
    Track& other_track = tracks_[static_cast<std::size_t>(core::index_of(other))];
    if (sides_swapped(track, other_track, skeleton[k], skeleton[other])) std::swap(track, other_track);
  }
  for (int i = 0; i < core::kJointCount; ++i) {
    const auto k = static_cast<Keypoint>(i);
    update_joint(tracks_[static_cast<std::size_t>(i)], skeleton[k], !is_limb(k) || options_.gate_limbs);
  }
}

}  // namespace smc::pose
