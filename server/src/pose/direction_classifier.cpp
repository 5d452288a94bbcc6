#include "pose/direction_classifier.h"

#include <cmath>

#include "core/check.h"

namespace smc::pose {
namespace {

using core::Direction;

constexpr double kSpeedHysteresis = 0.2;    // leave stationary above 1.2x the threshold, return below 0.8x
constexpr double kAxisHysteresis = 1.3;     // the other axis must win by 30 % to change the class
constexpr double kMinWindowFraction = 0.5;  // classify once the track spans half the window

bool is_depthwise(Direction d) { return d == Direction::kFrontToBack || d == Direction::kBackToFront; }

}  // namespace

DirectionClassifier::DirectionClassifier(const DirectionOptions& options) : options_(options) {
  const std::vector<std::string> errors = options.validate();
  SMC_CHECK(errors.empty(), errors.front());
}

void DirectionClassifier::reset() {
  track_.clear();
  current_ = Direction::kStationary;
}

core::Direction DirectionClassifier::update(const cv::Point3d& com_m, double time_s) {
  if (!track_.empty() && time_s <= track_.back().first) track_.clear();  // time went back: a new sequence
  track_.emplace_back(time_s, com_m);
  while (track_.size() > 2 && track_[1].first <= time_s - options_.window_s) track_.pop_front();
  const double dt = time_s - track_.front().first;
  if (dt < kMinWindowFraction * options_.window_s) return current_;

  // Horizontal displacement over the window: x across the image, z in depth (y is height, not direction).
  const cv::Point3d delta = com_m - track_.front().second;
  const double speed = std::hypot(delta.x, delta.z) / dt;
  const double threshold = options_.stationary_speed_mps *
                           (current_ == Direction::kStationary ? 1.0 + kSpeedHysteresis : 1.0 - kSpeedHysteresis);
  if (speed < threshold) {
    current_ = Direction::kStationary;
    return current_;
  }
  // The larger of the two displacements decides (report 3.4); the current axis keeps a margin.
  const double ax = std::abs(delta.x), az = std::abs(delta.z);
  bool lateral = ax > az;
  if (core::is_lateral(current_) && az < kAxisHysteresis * ax) lateral = true;
  if (is_depthwise(current_) && ax < kAxisHysteresis * az) lateral = false;
  if (lateral) {
    current_ = delta.x > 0 ? Direction::kLeftToRight : Direction::kRightToLeft;
  } else {
    current_ = delta.z > 0 ? Direction::kFrontToBack : Direction::kBackToFront;
  }
  return current_;
}

}  // namespace smc::pose
