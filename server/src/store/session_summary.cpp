#include "store/session_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace smc::store {
namespace {

// A gap longer than this between two frames (the person left, the source paused) is not counted as time
// at the earlier frame's model level.
constexpr double kMaxFrameGapS = 1.0;

}  // namespace

void PeakCounter::add(double value) {
  if (!std::isfinite(value)) {
    window_.clear();
    window_sum_ = 0;
    has_extreme_ = false;
    rising_ = true;
    return;
  }
  window_.push_back(value);
  window_sum_ += value;
  if (static_cast<int>(window_.size()) > smoothing_frames_) {
    window_sum_ -= window_.front();
    window_.pop_front();
  }
  if (static_cast<int>(window_.size()) < smoothing_frames_) return;
  const double smoothed = window_sum_ / static_cast<double>(window_.size());
  if (!has_extreme_) {
    extreme_ = smoothed;
    has_extreme_ = true;
    return;
  }
  const double threshold = hysteresis_ * std::max(std::abs(extreme_), 1.0);
  if (rising_) {
    if (smoothed > extreme_) {
      extreme_ = smoothed;
    } else if (extreme_ - smoothed > threshold) {
      ++peaks_;
      rising_ = false;
      extreme_ = smoothed;
    }
  } else if (smoothed < extreme_) {
    extreme_ = smoothed;
  } else if (smoothed - extreme_ > threshold) {
    rising_ = true;
    extreme_ = smoothed;
  }
}

void SessionSummaryBuilder::add_level_time(double dt_s) {
  if (dt_s > 0 && dt_s <= kMaxFrameGapS) {
    level_time_s_[static_cast<std::size_t>(last_level_)] += dt_s;
    last_dt_s_ = dt_s;
  }
}

void SessionSummaryBuilder::add(const SummaryFrame& frame) {
  if (frames_ == 0) {
    first_time_s_ = frame.time_s;
  } else {
    add_level_time(frame.time_s - last_time_s_);
  }
  last_time_s_ = frame.time_s;
  ++frames_;
  last_level_ = frame.has_person ? std::clamp(frame.model_level, 0, core::kMaxModelLevel) : 0;
  if (last_level_ >= core::kReportModelLevel) ++full_model_frames_;  // level 5, or 6 which contains it
  peaks_.add(frame.has_person ? frame.cyclic_area_px : std::numeric_limits<double>::quiet_NaN());
  if (!frame.has_person) {
    distance_.gap();
    return;
  }
  ++frames_with_person_;
  if (std::isfinite(frame.speed_mps)) {
    speed_sum_ += frame.speed_mps;
    ++speed_count_;
    max_speed_mps_ = std::max(max_speed_mps_, frame.speed_mps);
  }
  if (std::isfinite(frame.speed_filtered_mps)) {
    walking_speed_sum_ += frame.speed_filtered_mps;
    ++walking_speed_count_;
    max_walking_speed_mps_ = std::max(max_walking_speed_mps_, frame.speed_filtered_mps);
  }
  if (std::isfinite(frame.accel_mps2)) {
    accel_sum_ += std::abs(frame.accel_mps2);
    ++accel_count_;
  }
  if (frame.has_com) {
    distance_.add(
        {frame.frame_index, frame.time_s, frame.com_x_m, frame.com_y_m, frame.com_z_m, frame.speed_filtered_mps});
  }
}

nlohmann::json SessionSummaryBuilder::to_json() const {
  // The last frame lasts as long as the one before it.
  std::array<double, core::kMaxModelLevel + 1> level_time_s = level_time_s_;
  level_time_s[static_cast<std::size_t>(last_level_)] += frames_ > 0 ? last_dt_s_ : 0.0;
  nlohmann::json levels = nlohmann::json::object();
  for (std::size_t level = 0; level < level_time_s.size(); ++level) levels[std::to_string(level)] = level_time_s[level];
  const double frames = static_cast<double>(std::max<std::int64_t>(frames_, 1));
  return {{"duration_s", frames_ > 0 ? last_time_s_ - first_time_s_ + last_dt_s_ : 0.0},
          {"frames", frames_},
          {"frames_with_person", frames_with_person_},
          {"distance_m", distance_.metres()},
          {"mean_speed_mps", speed_count_ > 0 ? speed_sum_ / static_cast<double>(speed_count_) : 0.0},
          {"max_speed_mps", max_speed_mps_},
          {"mean_walking_speed_mps",
           walking_speed_count_ > 0 ? walking_speed_sum_ / static_cast<double>(walking_speed_count_) : 0.0},
          {"max_walking_speed_mps", max_walking_speed_mps_},
          {"mean_accel_mps2", accel_count_ > 0 ? accel_sum_ / static_cast<double>(accel_count_) : 0.0},
          {"steps", peaks_.peaks()},
          {"gait_cycles", peaks_.peaks() / 2},
          {"time_per_level_s", levels},
          {"full_model_fraction", frames_ > 0 ? static_cast<double>(full_model_frames_) / frames : 0.0}};
}

}  // namespace smc::store
