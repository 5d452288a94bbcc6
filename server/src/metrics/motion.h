// Movement measurements of report 3.5: cyclic motion as the silhouette's area below the centre of mass
// (eq. 3.10), and speed and acceleration of the 3D centre of mass. Speed is the Euclidean distance between
// frame i and frame i - N (eq. 3.11-3.13, N = 5 in the report) divided by the time between them (the report
// divides by 5 frames; timestamps give m/s whatever the frame rate); acceleration is (s_i - s_{i-N}) over
// the time between them (eq. 3.15, m/s^2). Both are NaN until enough history; a gap in the track (no centre
// of mass for longer than max_gap_s, or time going back) starts the history again, and so does a step
// faster than max_step_speed_mps (a track restarted elsewhere, e.g. a person re-entering the view, is not
// motion: a speed window across it would report metres per frame).
// Thread-safety: not thread-safe (keeps the history).
#pragma once

#include <opencv2/core.hpp>

#include <deque>
#include <limits>
#include <utility>

#include "core/result.h"

namespace smc::metrics {

// Eq. 3.10: non-zero pixels of mask inside lower_rect (the rows from the centre of mass's row down).
double cyclic_area_px(const cv::Mat& mask, const cv::Rect& lower_rect);

struct Kinematics {
  double speed_mps = core::kNaN;
  double accel_mps2 = core::kNaN;
};

// True when a centre-of-mass track whose newest sample is (last_s, last_m) must start again at (time_s, com_m):
// time went back, the gap exceeds max_gap_s, or the step is faster than max_step_speed_mps (a restarted track).
bool track_restarts(double last_s, const cv::Point3d& last_m, double time_s, const cv::Point3d& com_m, double max_gap_s,
                    double max_step_speed_mps);

// Eq. 3.15 over a series of speeds: the change over the last lag_frames frames, per second; NaN until the
// series holds lag_frames + 1 speeds.
class AccelerationOverLag {
 public:
  explicit AccelerationOverLag(int lag_frames) : lag_frames_(static_cast<std::size_t>(lag_frames)) {}
  double update(double speed_mps, double time_s);
  void reset() { speeds_.clear(); }

 private:
  std::size_t lag_frames_;
  std::deque<std::pair<double, double>> speeds_;  // (time_s, speed_mps), the last lag + 1
};

class SpeedEstimator {
 public:
  SpeedEstimator(int window_frames, double max_gap_s,
                 double max_step_speed_mps = std::numeric_limits<double>::infinity());
  Kinematics update(const cv::Point3d& com_m, double time_s);
  void reset();

 private:
  std::size_t window_frames_;
  double max_gap_s_;
  double max_step_speed_mps_;
  std::deque<std::pair<double, cv::Point3d>> positions_;  // (time_s, com_m), the last window + 1 frames
  AccelerationOverLag acceleration_;
};

}  // namespace smc::metrics
