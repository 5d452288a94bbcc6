// Pairs the frames of two separate cameras (the `uvc-pair:A,B` source) by nearest capture timestamp: a frame
// is paired with the other camera's frame closest in time, once no later frame could be closer; frames with no
// partner within max_error_s are dropped and counted. The pairing error |t_left - t_right| of every pair is
// reported (mean, max), so a user sees how well two unsynchronised cameras line up.
// Thread-safety: not thread-safe (the pair source guards it with its mutex).
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <utility>
#include <vector>

namespace smc::capture {

enum class Side { kLeft, kRight };

struct PairingStats {
  std::uint64_t pairs = 0;
  std::uint64_t dropped_left = 0, dropped_right = 0;  // frames that found no partner
  double mean_error_s = 0.0, max_error_s = 0.0;       // over the pairs made
};

template <typename Frame>
struct TimedFrame {
  double time_s = 0.0;
  Frame frame;
};

template <typename Frame>
struct FramePair {
  TimedFrame<Frame> left, right;
  double error_s() const {
    return right.time_s > left.time_s ? right.time_s - left.time_s : left.time_s - right.time_s;
  }
};

template <typename Frame>
class TimestampPairer {
 public:
  // max_error_s: typically half a frame period; max_pending: frames kept per side while waiting.
  explicit TimestampPairer(double max_error_s, std::size_t max_pending = 8)
      : max_error_s_(max_error_s), max_pending_(max_pending) {}

  // Adds a frame (times must not decrease per side) and returns the pairs it completes, oldest first.
  std::vector<FramePair<Frame>> add(Side side, double time_s, Frame frame) {
    std::deque<TimedFrame<Frame>>& queue = side == Side::kLeft ? left_ : right_;
    queue.push_back({time_s, std::move(frame)});
    if (queue.size() > max_pending_) drop_front(side);
    std::vector<FramePair<Frame>> pairs;
    while (std::optional<FramePair<Frame>> pair = next_pair()) pairs.push_back(std::move(*pair));
    return pairs;
  }

  const PairingStats& stats() const { return stats_; }

 private:
  static double distance(double a, double b) { return a > b ? a - b : b - a; }

  void drop_front(Side side) {
    if (side == Side::kLeft) {
      left_.pop_front();
      ++stats_.dropped_left;
    } else {
      right_.pop_front();
      ++stats_.dropped_right;
    }
  }

  std::optional<FramePair<Frame>> next_pair() {
    while (!left_.empty() && !right_.empty()) {
      const double a = left_.front().time_s, b = right_.front().time_s;
      // A later frame on the other side is closer: the front frame's best partner is gone or later.
      if (right_.size() > 1 && distance(right_[1].time_s, a) < distance(b, a)) {
        drop_front(Side::kRight);
        continue;
      }
      if (left_.size() > 1 && distance(left_[1].time_s, b) < distance(a, b)) {
        drop_front(Side::kLeft);
        continue;
      }
      // The next frame of the side that lags may still come closer: wait for it.
      if (b < a && right_.size() == 1 && a - b <= max_error_s_) return std::nullopt;
      if (a < b && left_.size() == 1 && b - a <= max_error_s_) return std::nullopt;
      if (distance(a, b) > max_error_s_) {
        drop_front(a < b ? Side::kLeft : Side::kRight);
        continue;
      }
      FramePair<Frame> pair{std::move(left_.front()), std::move(right_.front())};
      left_.pop_front();
      right_.pop_front();
      record(pair.error_s());
      return pair;
    }
    return std::nullopt;
  }

  void record(double error_s) {
    ++stats_.pairs;
    stats_.mean_error_s += (error_s - stats_.mean_error_s) / static_cast<double>(stats_.pairs);
    if (error_s > stats_.max_error_s) stats_.max_error_s = error_s;
  }

  const double max_error_s_;
  const std::size_t max_pending_;
  std::deque<TimedFrame<Frame>> left_, right_;
  PairingStats stats_;
};

}  // namespace smc::capture
