// A walking path on the floor (DESIGN section 6, synth/): a polyline of waypoints (x, z in metres, the level
// left camera frame: x right, z forward) whose corners are rounded by circular arcs, parametrised by arc
// length, so that the heading (the tangent) turns smoothly. Beyond either end the path continues straight.
// Thread-safety: immutable after construction.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace smc::synth {

class Path {
 public:
  // At least two distinct waypoints; corners get arcs of corner_radius_m (smaller where segments are short).
  Path(const std::vector<cv::Point2d>& waypoints, double corner_radius_m);

  double length_m() const { return length_m_; }
  cv::Point2d position(double s_m) const;
  cv::Point2d tangent(double s_m) const;  // unit

 private:
  struct Piece {
    double start_s = 0.0, length = 0.0;
    cv::Point2d start, direction;  // lines
    bool arc = false;
    cv::Point2d centre;  // arcs: centre, start radius vector, signed turn rate (rad per metre)
    cv::Point2d radius_vector;
    double turn_per_m = 0.0;
  };
  const Piece& piece_at(double s_m) const;

  std::vector<Piece> pieces_;
  double length_m_ = 0.0;
};

}  // namespace smc::synth
