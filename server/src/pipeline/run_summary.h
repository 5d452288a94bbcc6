// Statistics over a run of frames (a processed recording, later a recorded session): frames, time per model
// level, distance walked by the centre of mass (core/walked_distance.h), mean and max speed (the report's 5-frame
// value), mean and max walking speed (the filtered speed along the tracked path), mean acceleration magnitude, and how
// often the depth look-up needed its ROI fallback (report 4.3). Thread-safety: not thread-safe.
#pragma once

#include <nlohmann/json.hpp>

#include <array>

#include "core/result.h"
#include "core/walked_distance.h"

namespace smc::pipeline {

class RunSummary {
 public:
  explicit RunSummary(int distance_step_frames = 5) : distance_(distance_step_frames) {}

  void add(const core::FrameResult& frame);

  std::int64_t frames() const { return frames_; }
  std::int64_t frames_with_person() const { return frames_with_person_; }
  double duration_s() const { return frames_ > 0 ? last_time_s_ - first_time_s_ : 0.0; }
  // Distance walked (core/walked_distance.h; distance_step_frames: its raw chords' step, the speed window).
  double distance_m() const { return distance_.metres(); }
  double mean_speed_mps() const { return speed_count_ > 0 ? speed_sum_ / speed_count_ : 0.0; }
  double max_speed_mps() const { return max_speed_mps_; }
  double mean_walking_speed_mps() const {
    return walking_speed_count_ > 0 ? walking_speed_sum_ / walking_speed_count_ : 0.0;
  }
  double max_walking_speed_mps() const { return max_walking_speed_mps_; }
  double mean_abs_accel_mps2() const { return accel_count_ > 0 ? accel_sum_ / accel_count_ : 0.0; }
  const std::array<std::int64_t, core::kMaxModelLevel + 1>& level_counts() const { return level_counts_; }
  const core::DepthLookupStats& depth_stats() const { return depth_; }
  // Fraction of depth look-ups whose pixel had no disparity of its own (report 4.3: 12 %).
  double depth_fallback_rate() const;

  nlohmann::json to_json() const;

 private:
  core::WalkedDistance distance_;
  std::int64_t frames_ = 0;
  std::int64_t frames_with_person_ = 0;
  double first_time_s_ = 0.0, last_time_s_ = 0.0;
  double speed_sum_ = 0.0, max_speed_mps_ = 0.0, accel_sum_ = 0.0;
  std::int64_t speed_count_ = 0, accel_count_ = 0;
  double walking_speed_sum_ = 0.0, max_walking_speed_mps_ = 0.0;
  std::int64_t walking_speed_count_ = 0;
  std::array<std::int64_t, core::kMaxModelLevel + 1> level_counts_{};
  core::DepthLookupStats depth_;
};

}  // namespace smc::pipeline
