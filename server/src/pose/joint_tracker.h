// Tracking over time (report 2.2.1, "Kalman Filter"): one OpenCV cv::KalmanFilter per joint in 3D with a
// constant-velocity model (state x, y, z, vx, vy, vz; white acceleration noise), driven by the frame timestamps.
// Each frame a joint's 3D measurement is tested against the prediction by its innovation (Mahalanobis distance
// under S = H P H' + R): within the gate it corrects the track and the joint's position becomes the filtered value,
// its pixel that value's projection (TrackState::kFiltered); beyond the gate it is an outlier and the joint takes
// the prediction in 3D (kRejected). Its pixel stays the measured one where that lies within the gate of the
// prediction's projection, since a depth outlier is the usual cause, else it is that projection too (a silhouette
// merged with the background above the head put the head 30 px up). After max_rejections outliers in a row the
// track restarts at the measurement, since then the track, not the measurement, is wrong. A joint not measured
// (occluded, e.g. a foot behind the other leg) is predicted for up to max_coast_frames (kPredicted), its pixel the
// projection of the prediction. The measurement is kept in measured_m / measured_pixel. Confidence is scaled down
// with the innovation and with the frames coasted; the innovation itself (over the gate) is kept in the joint for
// the frame's quality (pose/frame_quality.h). Measurement noise is anisotropic: stereo depth (z) is far noisier
// than the image-plane coordinates. The gated joints fade their memory in a manoeuvre (the innovations keep falling
// on one side: the predicted covariance is scaled up while they do), and a left/right pair whose labels the side
// keeper swapped swaps its tracks. The covariance is corrected in Joseph form, which fading cannot drive indefinite.
// Thread-safety: not thread-safe (keeps the tracks).
#pragma once

#include <opencv2/video/tracking.hpp>

#include <array>
#include <string>
#include <vector>

#include "core/result.h"
#include "stereo/rectification.h"

namespace smc::pose {

struct TrackingOptions {
  bool enabled = true;
  // White acceleration noise of head, neck, waist, hips and shoulders. A walker's trunk bobs and surges by 1-4 m/s^2
  // each step, but stereo's depth noise at 5-6 m is larger than that motion: at 0.7 the filter averages over about
  // a step (largest trunk 3D error pooled 51.2 -> 49.3 mm on seeds 201-203, with manoeuvre_fading 4 and
  // manoeuvre_drift 0.9; 3.0 before), and the fading memory catches the turns.
  double accel_noise_body_mps2 = 0.7;
  // Of knees, feet and hands: a swinging foot reaches 4-6 m/s in 0.2 s, but a foot point that lands on the other
  // foot for a frame must not pull the track with it, and a measurement far from the prediction is emitted less
  // confident. At 15 (25 before) frames with a joint over 20 px pooled 5.0 -> 4.5 % on seeds 201-203 and the
  // left/right swap rate 4.5 -> 4.2 % (tour 13.6 -> 11.1); the feet's pixel error 5.58 -> 5.61, and below 10 the
  // feet lag their swing.
  double accel_noise_limb_mps2 = 15.0;
  // Standard deviation of a joint's x and y measurement: the finders' image-plane errors on the synthetic seeds
  // are 3-7 px at 3.5-4 m, 45-110 mm (at 0.02 m the filter followed every frame's jitter: head 3.95 px on seeds
  // 301-308, 3.73 at 0.07; frames with a joint over 20 px 9.4 -> 7.6 %).
  double measurement_noise_xy_m = 0.07;
  double measurement_noise_z_m = 0.08;  // of its depth
  double gate_sigmas = 4.0;             // innovation beyond this Mahalanobis distance is an outlier
  int max_rejections = 3;               // outliers in a row after which the track restarts at the measurement
  int max_coast_frames = 5;             // frames a joint is predicted without a measurement
  // Knees, feet and hands do not move at constant velocity (a foot stands, then swings): when false they are
  // filtered, but neither gated nor predicted.
  bool gate_limbs = false;
  double max_gap_s = 0.5;         // a longer gap between frames restarts every track
  double drift_smoothing = 0.3;   // weight of the newest frame in a track's mean normalised innovation
  double manoeuvre_drift = 0.9;   // a mean normalised innovation this long is a manoeuvre (a turn, a start)
  double manoeuvre_fading = 4.0;  // the predicted covariance is scaled by this in a manoeuvre

  std::vector<std::string> validate() const;
};

class JointTracker {
 public:
  // geometry projects predicted joints into the image; it must outlive the tracker.
  JointTracker(const TrackingOptions& options, const stereo::RectifiedGeometry& geometry);

  // Filters the skeleton's joints (not the bone ends of levels 1-3) in place.
  void update(core::Skeleton& skeleton, double time_s);
  void reset();

 private:
  struct Track {
    bool alive = false;
    cv::KalmanFilter filter;
    int rejections = 0;
    int coasted = 0;
    cv::Vec3d drift;  // smoothed innovation over its predicted standard deviation, per axis
  };

  void start(Track& track, const cv::Point3d& position_m) const;
  void predict(Track& track, double dt_s, double accel_noise_mps2) const;
  // Squared Mahalanobis distance of the measurement's innovation against the predicted state.
  double innovation_d2(const Track& track, const cv::Point3d& position_m) const;
  // Corrects the predicted track with the joint's measurement, or carries the prediction.
  void update_joint(Track& track, core::KeypointEstimate& joint, bool gated) const;
  // A prediction that keeps missing the measurements on one side is lagging a change of velocity: the predicted
  // covariance is widened so that the correction catches up (a fading-memory filter, only while it lags).
  void follow_manoeuvre(Track& track, const cv::Point3d& position_m) const;
  // Whether the joint's measured pixel lies beyond the gate of the prediction's projection: gate_sigmas times the
  // predicted position's and the measurement's standard deviation across the view, in pixels at the predicted depth.
  bool off_the_prediction_in_the_image(const Track& track, const core::KeypointEstimate& joint) const;
  // Whether the measured pair fits the other side's predictions (both within the gate) and not its own.
  bool sides_swapped(const Track& left, const Track& right, const core::KeypointEstimate& left_joint,
                     const core::KeypointEstimate& right_joint) const;

  TrackingOptions options_;
  const stereo::RectifiedGeometry& geometry_;
  cv::Mat measurement_noise_;  // R, 3x3
  std::array<Track, core::kJointCount> tracks_;
  bool has_time_ = false;
  double last_time_s_ = 0;
};

}  // namespace smc::pose
