#include "metrics/path_speed.h"

#include <array>
#include <cmath>
#include <optional>

namespace smc::metrics {
namespace {

// A speed needs a history over most of the window (still about two steps) and enough points to fit 3 terms.
constexpr double kMinSpanFraction = 0.75;
constexpr std::size_t kMinSamples = 6;
constexpr int kPathSegments = 16;  // Simpson's rule over the fitted path; the speed along it varies slowly

// p(t) = a t^2 + b t + c per coordinate, by least squares, t relative to t_ref; the speed needs only a and b.
struct QuadraticPath {
  cv::Vec3d a, b;
  cv::Vec3d velocity(double t) const { return 2.0 * t * a + b; }
};

std::optional<QuadraticPath> fit_path(const std::deque<std::pair<double, cv::Point3d>>& positions, double t_ref) {
  cv::Matx33d normal = cv::Matx33d::zeros();
  std::array<cv::Vec3d, 3> rhs{};  // rhs[k] = sum of t^(2-k) * p
  for (const auto& [time_s, p] : positions) {
    const double t = time_s - t_ref;
    const cv::Vec3d basis(t * t, t, 1.0);
    const cv::Vec3d point(p.x, p.y, p.z);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) normal(i, j) += basis[i] * basis[j];
      rhs[static_cast<std::size_t>(i)] += basis[i] * point;
    }
  }
  QuadraticPath path;
  for (int axis = 0; axis < 3; ++axis) {
    const cv::Vec3d column(rhs[0][axis], rhs[1][axis], rhs[2][axis]);
    cv::Vec3d coefficients;
    if (!cv::solve(normal, column, coefficients, cv::DECOMP_CHOLESKY)) return std::nullopt;
    path.a[axis] = coefficients[0];
    path.b[axis] = coefficients[1];
  }
  return path;
}

}  // namespace

PathSpeedEstimator::PathSpeedEstimator(double window_s, double max_gap_s, double max_step_speed_mps,
                                       int accel_lag_frames)
    : window_s_(window_s),
      max_gap_s_(max_gap_s),
      max_step_speed_mps_(max_step_speed_mps),
      acceleration_(accel_lag_frames) {}

void PathSpeedEstimator::reset() {
  positions_.clear();
  acceleration_.reset();
}

double PathSpeedEstimator::path_speed_mps() const {
  const double first_s = positions_.front().first, last_s = positions_.back().first;
  const double span_s = last_s - first_s;
  if (positions_.size() < kMinSamples || span_s < kMinSpanFraction * window_s_) return core::kNaN;
  const std::optional<QuadraticPath> path = fit_path(positions_, last_s);
  if (!path) return core::kNaN;
  // Path length over [first - last, 0] by Simpson's rule on the speed along the fitted path.
  const double h = span_s / kPathSegments;
  double sum = 0.0;
  for (int i = 0; i <= kPathSegments; ++i) {
    const double weight = (i == 0 || i == kPathSegments) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    sum += weight * cv::norm(path->velocity(-span_s + i * h));
  }
  return (sum * h / 3.0) / span_s;
}

Kinematics PathSpeedEstimator::update(const cv::Point3d& com_m, double time_s) {
  if (!positions_.empty() && track_restarts(positions_.back().first, positions_.back().second, time_s, com_m,
                                            max_gap_s_, max_step_speed_mps_)) {
    reset();
  }
  positions_.emplace_back(time_s, com_m);
  // A tiny tolerance keeps the sample exactly window_s old (frame i - N at N / fps = window_s).
  while (time_s - positions_.front().first > window_s_ + 1e-9) positions_.pop_front();

  Kinematics k;
  k.speed_mps = path_speed_mps();
  if (std::isfinite(k.speed_mps)) k.accel_mps2 = acceleration_.update(k.speed_mps, time_s);
  return k;
}

}  // namespace smc::metrics
