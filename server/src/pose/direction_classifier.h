// Movement direction of report 3.4 from the 3D track of the centre of mass: stationary when it moves less
// than a threshold, else the axis (x or z) of the larger displacement over a short window, with its sign.
// Thread-safety: not thread-safe (keeps the track).
#pragma once

#include <opencv2/core.hpp>

#include <deque>
#include <string>
#include <vector>

#include "core/direction.h"

namespace smc::pose {

struct DirectionOptions {
  double window_s = 0.5;               // displacement measured over this much of the track
  double stationary_speed_mps = 0.25;  // below this horizontal speed the person is stationary

  std::vector<std::string> validate() const;
};

class DirectionClassifier {
 public:
  explicit DirectionClassifier(const DirectionOptions& options);
  core::Direction update(const cv::Point3d& com_m, double time_s);
  core::Direction current() const { return current_; }
  void reset();

 private:
  DirectionOptions options_;
  std::deque<std::pair<double, cv::Point3d>> track_;
  core::Direction current_ = core::Direction::kStationary;
};

}  // namespace smc::pose
