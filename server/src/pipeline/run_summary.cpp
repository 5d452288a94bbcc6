#include "pipeline/run_summary.h"

#include <cmath>

namespace smc::pipeline {

void RunSummary::add(const core::FrameResult& frame) {
  if (frames_ == 0) first_time_s_ = frame.time_s;
  last_time_s_ = frame.time_s;
  ++frames_;
  depth_.lookups += frame.depth_stats.lookups;
  depth_.direct += frame.depth_stats.direct;
  depth_.roi_average += frame.depth_stats.roi_average;
  depth_.body_depth += frame.depth_stats.body_depth;
  depth_.failed += frame.depth_stats.failed;
  depth_.body_part += frame.depth_stats.body_part;
  if (frame.people.empty()) {
    ++level_counts_[0];
    distance_.gap();
    return;
  }
  ++frames_with_person_;
  const core::PersonResult& person = frame.people.front();
  ++level_counts_[static_cast<std::size_t>(std::clamp(person.skeleton.model_level, 0, core::kMaxModelLevel))];
  const core::Metrics& m = person.metrics;
  if (std::isfinite(m.speed_mps)) {
    speed_sum_ += m.speed_mps;
    ++speed_count_;
    max_speed_mps_ = std::max(max_speed_mps_, m.speed_mps);
  }
  if (std::isfinite(m.speed_filtered_mps)) {
    walking_speed_sum_ += m.speed_filtered_mps;
    ++walking_speed_count_;
    max_walking_speed_mps_ = std::max(max_walking_speed_mps_, m.speed_filtered_mps);
  }
  if (std::isfinite(m.accel_mps2)) {
    accel_sum_ += std::abs(m.accel_mps2);
    ++accel_count_;
  }
  if (m.has_com) {
    distance_.add({frame.index, frame.time_s, m.com_m.x, m.com_m.y, m.com_m.z, m.speed_filtered_mps});
  }
}

double RunSummary::depth_fallback_rate() const {
  if (depth_.lookups == 0) return 0.0;
  return static_cast<double>(depth_.lookups - depth_.direct) / depth_.lookups;
}

nlohmann::json RunSummary::to_json() const {
  nlohmann::json levels = nlohmann::json::object();
  for (std::size_t level = 0; level < level_counts_.size(); ++level)
    levels[std::to_string(level)] = level_counts_[level];
  return {{"frames", frames_},
          {"frames_with_person", frames_with_person_},
          {"duration_s", duration_s()},
          {"levels", levels},
          {"distance_m", distance_.metres()},
          {"mean_speed_mps", mean_speed_mps()},
          {"max_speed_mps", max_speed_mps_},
          {"mean_walking_speed_mps", mean_walking_speed_mps()},
          {"max_walking_speed_mps", max_walking_speed_mps_},
          {"mean_abs_accel_mps2", mean_abs_accel_mps2()},
          {"depth_lookups",
           {{"total", depth_.lookups},
            {"direct", depth_.direct},
            {"roi_average", depth_.roi_average},
            {"body_depth", depth_.body_depth},
            {"failed", depth_.failed},
            {"body_part", depth_.body_part},
            {"fallback_rate", depth_fallback_rate()}}}};
}

}  // namespace smc::pipeline
