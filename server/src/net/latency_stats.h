// A window of latency samples (milliseconds) with percentiles: the server's capture-to-send latency of frame
// messages. Thread-safety: safe from any thread.
#pragma once

#include <cstddef>
#include <deque>
#include <mutex>

namespace smc::net {

struct Percentiles {
  double p50_ms = 0, p90_ms = 0, p99_ms = 0, max_ms = 0;
  std::size_t samples = 0;
};

class LatencyStats {
 public:
  explicit LatencyStats(std::size_t capacity = 4096) : capacity_(capacity) {}
  void add(double ms);
  Percentiles percentiles() const;

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::deque<double> samples_;
};

}  // namespace smc::net
