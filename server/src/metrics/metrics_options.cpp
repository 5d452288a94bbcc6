#include "core/validation.h"
#include "metrics/metrics_tracker.h"

namespace smc::metrics {

std::vector<std::string> MetricsOptions::validate() const {
  core::Validator v("metrics");
  v.in_range("speed_window_frames", speed_window_frames, 1, 300);
  v.in_range("max_gap_s", max_gap_s, 0.01, 60.0);
  v.in_range("max_filtered_step_speed_mps", max_filtered_step_speed_mps, 1.0, 1000.0);
  v.in_range("filtered_speed_window_s", filtered_speed_window_s, 0.2, 10.0);
  return v.take();
}

}  // namespace smc::metrics
