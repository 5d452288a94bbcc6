#include "metrics/motion.h"

#include <cmath>

namespace smc::metrics {

double cyclic_area_px(const cv::Mat& mask, const cv::Rect& lower_rect) {
  const cv::Rect roi = lower_rect & cv::Rect(0, 0, mask.cols, mask.rows);
  return roi.empty() ? 0.0 : static_cast<double>(cv::countNonZero(mask(roi)));
}

bool track_restarts(double last_s, const cv::Point3d& last_m, double time_s, const cv::Point3d& com_m, double max_gap_s,
                    double max_step_speed_mps) {
  const double since_s = time_s - last_s;
  return since_s <= 0 || since_s > max_gap_s || cv::norm(com_m - last_m) > max_step_speed_mps * since_s;
}

double AccelerationOverLag::update(double speed_mps, double time_s) {
  speeds_.emplace_back(time_s, speed_mps);
  if (speeds_.size() > lag_frames_ + 1) speeds_.pop_front();
  if (speeds_.size() < lag_frames_ + 1) return core::kNaN;
  return (speed_mps - speeds_.front().second) / (time_s - speeds_.front().first);  // eq. 3.15
}

SpeedEstimator::SpeedEstimator(int window_frames, double max_gap_s, double max_step_speed_mps)
    : window_frames_(static_cast<std::size_t>(window_frames)),
      max_gap_s_(max_gap_s),
      max_step_speed_mps_(max_step_speed_mps),
      acceleration_(window_frames) {}

void SpeedEstimator::reset() {
  positions_.clear();
  acceleration_.reset();
}

Kinematics SpeedEstimator::update(const cv::Point3d& com_m, double time_s) {
  if (!positions_.empty() && track_restarts(positions_.back().first, positions_.back().second, time_s, com_m,
                                            max_gap_s_, max_step_speed_mps_)) {
    reset();
  }
  positions_.emplace_back(time_s, com_m);
  if (positions_.size() > window_frames_ + 1) positions_.pop_front();

  Kinematics k;
  if (positions_.size() < window_frames_ + 1) return k;
  const auto& [then_s, then_m] = positions_.front();
  k.speed_mps = cv::norm(com_m - then_m) / (time_s - then_s);  // eq. 3.11-3.14
  k.accel_mps2 = acceleration_.update(k.speed_mps, time_s);
  return k;
}

}  // namespace smc::metrics
