#include "net/latency_stats.h"

#include <algorithm>
#include <vector>

namespace smc::net {

void LatencyStats::add(double ms) {
  const std::lock_guard lock(mutex_);
  samples_.push_back(ms);
  if (samples_.size() > capacity_) samples_.pop_front();
}

Percentiles LatencyStats::percentiles() const {
  std::vector<double> sorted;
  {
    const std::lock_guard lock(mutex_);
    sorted.assign(samples_.begin(), samples_.end());
  }
  Percentiles result;
  result.samples = sorted.size();
  if (sorted.empty()) return result;
  std::sort(sorted.begin(), sorted.end());
  const auto at = [&](double fraction) {
    const auto rank = static_cast<std::size_t>(fraction * static_cast<double>(sorted.size() - 1) + 0.5);
    return sorted[std::min(rank, sorted.size() - 1)];
  };
  result.p50_ms = at(0.50);
  result.p90_ms = at(0.90);
  result.p99_ms = at(0.99);
  result.max_ms = sorted.back();
  return result;
}

}  // namespace smc::net
