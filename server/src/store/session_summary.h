// Summary statistics of a recorded session, computed by streaming over its stored frames in order (never
// holding the session in memory): duration, frames, distance walked by the centre of mass
// (core/walked_distance.h), mean and max speed (the report's 5-frame value, which swings
// with every step), mean and max walking speed (the filtered speed along the tracked path, what a coach reads),
// mean acceleration magnitude, steps and gait cycles counted from the cyclic-motion signal (report eq. 3.10:
// peaks of the smoothed area below the centre of mass; two steps make one gait cycle), time per model level and
// the fraction of frames with the full (level 5) model. Thread-safety: not thread-safe (a local accumulator).
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <deque>
#include <limits>

#include "core/keypoints.h"
#include "core/walked_distance.h"

namespace smc::store {

// One frame as the summary sees it: the first person's values, or no person.
struct SummaryFrame {
  std::int64_t frame_index = 0;
  double time_s = 0.0;
  bool has_person = false;
  int model_level = 0;
  bool has_com = false;
  double com_x_m = 0, com_y_m = 0, com_z_m = 0;
  double speed_mps = 0;       // NaN when unknown
  double accel_mps2 = 0;      // NaN when unknown
  double cyclic_area_px = 0;  // NaN when unknown
  // Walking speed along the tracked path; NaN when unknown (as in rows stored before schema version 3).
  double speed_filtered_mps = std::numeric_limits<double>::quiet_NaN();
};

// Counts peaks of a smoothed signal with hysteresis: a peak is counted when the signal falls by the relative
// drop below its running maximum, and the next one is looked for once it rose again by the same amount above
// its minimum. Gaps (NaN) restart the smoothing.
class PeakCounter {
 public:
  explicit PeakCounter(int smoothing_frames = 5, double relative_hysteresis = 0.08)
      : smoothing_frames_(smoothing_frames), hysteresis_(relative_hysteresis) {}
  void add(double value);
  std::int64_t peaks() const { return peaks_; }

 private:
  int smoothing_frames_;
  double hysteresis_;
  std::deque<double> window_;
  double window_sum_ = 0;
  bool rising_ = true;
  double extreme_ = 0;
  bool has_extreme_ = false;
  std::int64_t peaks_ = 0;
};

class SessionSummaryBuilder {
 public:
  explicit SessionSummaryBuilder(int distance_step_frames = 5) : distance_(distance_step_frames) {}

  // Frames must come in increasing frame_index order.
  void add(const SummaryFrame& frame);
  nlohmann::json to_json() const;

  std::int64_t frames() const { return frames_; }
  double distance_m() const { return distance_.metres(); }
  std::int64_t steps() const { return peaks_.peaks(); }

 private:
  void add_level_time(double dt_s);

  std::int64_t frames_ = 0, frames_with_person_ = 0, full_model_frames_ = 0;
  double first_time_s_ = 0, last_time_s_ = 0, last_dt_s_ = 0;
  int last_level_ = 0;
  std::array<double, core::kMaxModelLevel + 1> level_time_s_{};
  core::WalkedDistance distance_;
  double speed_sum_ = 0, max_speed_mps_ = 0, accel_sum_ = 0;
  std::int64_t speed_count_ = 0, accel_count_ = 0;
  double walking_speed_sum_ = 0, max_walking_speed_mps_ = 0;
  std::int64_t walking_speed_count_ = 0;
  PeakCounter peaks_;
};

}  // namespace smc::store
