#include "synth/path.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace smc::synth {
namespace {

double norm_of(const cv::Point2d& p) { return std::sqrt(p.dot(p)); }
cv::Point2d rotate(const cv::Point2d& p, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {p.x * c - p.y * s, p.x * s + p.y * c};
}

}  // namespace

Path::Path(const std::vector<cv::Point2d>& waypoints, double corner_radius_m) {
  SMC_CHECK(waypoints.size() >= 2, waypoints.size());
  SMC_CHECK(corner_radius_m >= 0.0, corner_radius_m);
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    SMC_CHECK(norm_of(waypoints[i] - waypoints[i - 1]) > 1e-6, "repeated waypoint " << i);
  }
  cv::Point2d cursor = waypoints.front();
  const auto add_line = [this, &cursor](const cv::Point2d& to) {
    const double length = norm_of(to - cursor);
    if (length > 1e-9) {
      Piece line;
      line.start_s = length_m_;
      line.length = length;
      line.start = cursor;
      line.direction = (to - cursor) * (1.0 / length);
      pieces_.push_back(line);
      length_m_ += length;
    }
    cursor = to;
  };
  for (std::size_t i = 1; i + 1 < waypoints.size(); ++i) {
    const cv::Point2d in = waypoints[i] - waypoints[i - 1], out = waypoints[i + 1] - waypoints[i];
    const cv::Point2d a = in * (1.0 / norm_of(in)), b = out * (1.0 / norm_of(out));
    const double turn = std::atan2(a.x * b.y - a.y * b.x, a.dot(b));
    if (std::abs(turn) < 1e-6 || corner_radius_m == 0.0) {
      add_line(waypoints[i]);
      continue;
    }
    const double half_tan = std::tan(0.5 * std::abs(turn));
    // Neighbouring corners share a segment, so each may use at most half of it.
    const double tangent_m = std::min(corner_radius_m * half_tan, 0.5 * std::min(norm_of(in), norm_of(out)));
    const double radius_m = tangent_m / half_tan;
    const cv::Point2d arc_start = waypoints[i] - a * tangent_m;
    add_line(arc_start);
    const cv::Point2d left_normal(-a.y, a.x);
    Piece arc;
    arc.arc = true;
    arc.start_s = length_m_;
    arc.length = radius_m * std::abs(turn);
    arc.start = arc_start;
    arc.direction = a;
    arc.centre = arc_start + left_normal * (turn > 0.0 ? radius_m : -radius_m);
    arc.radius_vector = arc_start - arc.centre;
    arc.turn_per_m = (turn > 0.0 ? 1.0 : -1.0) / radius_m;
    pieces_.push_back(arc);
    length_m_ += arc.length;
    cursor = waypoints[i] + b * tangent_m;
  }
  add_line(waypoints.back());
  SMC_CHECK(!pieces_.empty() && length_m_ > 0.0);
}

const Path::Piece& Path::piece_at(double s_m) const {
  for (const Piece& piece : pieces_) {
    if (s_m < piece.start_s + piece.length) return piece;
  }
  return pieces_.back();
}

cv::Point2d Path::position(double s_m) const {
  if (s_m <= 0.0) return pieces_.front().start + pieces_.front().direction * s_m;
  const Piece& piece = piece_at(s_m);
  const double along = s_m - piece.start_s;
  if (!piece.arc) return piece.start + piece.direction * along;
  if (along > piece.length) {  // past the end of a final arc: continue along its end tangent
    return piece.centre + rotate(piece.radius_vector, piece.turn_per_m * piece.length) +
           rotate(piece.direction, piece.turn_per_m * piece.length) * (along - piece.length);
  }
  return piece.centre + rotate(piece.radius_vector, piece.turn_per_m * along);
}

cv::Point2d Path::tangent(double s_m) const {
  if (s_m <= 0.0) return pieces_.front().direction;
  const Piece& piece = piece_at(s_m);
  if (!piece.arc) return piece.direction;
  const double along = std::min(s_m - piece.start_s, piece.length);
  return rotate(piece.direction, piece.turn_per_m * along);
}

}  // namespace smc::synth
