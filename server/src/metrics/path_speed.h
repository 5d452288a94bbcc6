// Walking speed of the tracked centre of mass over its recent path, for the filtered speed of report 3.5.
// Eq. 3.11-3.14 over 5 frames follows every swing of the silhouette's centroid: in a side view the legs and
// arms move it +-5 cm against the pelvis at each step, which is +-0.3 m/s over 5 frames at a steady walk. A
// coach reads walking speed, so this speed is the length of the path walked over the last window_s seconds
// (about two steps, so the step swings average out) divided by its duration. The path is a quadratic in time
// fitted to each coordinate by least squares: noise cancels along it, and unlike a straight line from the
// window's first to its last position it follows a turn, whose chord is shorter than the walk.
// Acceleration is eq. 3.15 over these speeds (the change over accel_lag_frames frames, per second).
// Both are NaN until the history spans most of the window; a gap, time going back or a step faster than
// max_step_speed_mps (a restarted track) starts the history again, as for SpeedEstimator.
// Thread-safety: not thread-safe (keeps the history).
#pragma once

#include <opencv2/core.hpp>

#include <deque>
#include <utility>

#include "metrics/motion.h"

namespace smc::metrics {

class PathSpeedEstimator {
 public:
  PathSpeedEstimator(double window_s, double max_gap_s, double max_step_speed_mps, int accel_lag_frames);
  Kinematics update(const cv::Point3d& com_m, double time_s);
  void reset();

 private:
  double path_speed_mps() const;

  double window_s_;
  double max_gap_s_;
  double max_step_speed_mps_;
  std::deque<std::pair<double, cv::Point3d>> positions_;  // (time_s, com_m) within the last window_s
  AccelerationOverLag acceleration_;
};

}  // namespace smc::metrics
