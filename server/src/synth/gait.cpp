#include "synth/gait.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/check.h"

namespace smc::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Normative sagittal angles at 5 % steps of the gait cycle, from heel strike (Winter 1991, Perry 1992).
constexpr std::array<double, 20> kHipDeg = {30,   30,    28.5, 24.5, 20, 15, 10, 5,  0,    -5,
                                            -9.5, -10.5, -6,   1,    10, 19, 26, 31, 32.5, 31.5};
constexpr std::array<double, 20> kKneeDeg = {5,    11, 15, 16, 14.5, 11.5, 8.5, 6,  5,  6.5,
                                             11.5, 22, 37, 52, 61,   60,   50,  33, 15, 6};
constexpr std::array<double, 20> kAnkleDeg = {0, -5, -3, 1, 4, 6, 8, 9, 10, 9, 4, -6, -16, -14, -6, -1, 1, 1, 1, 0};

// The thigh's angle from the vertical is the hip angle less the pelvis's anterior tilt.
constexpr double kPelvicTiltDeg = 5.0;
// Reference cadence of the product issue, and the leg length (0.491 H at H = 1.75 m) it belongs to.
constexpr double kReferenceCadence = 1.8;
constexpr double kReferenceSpeedMps = 1.3;
constexpr double kReferenceLegM = 0.859;
constexpr int kSupportSamples = 128;
constexpr double kMinAmplitude = 0.4, kMaxAmplitude = 1.8;

double frac(double x) { return x - std::floor(x); }

// Periodic Catmull-Rom through the table: smooth (C1) curves through the normative samples.
double periodic_curve(const std::array<double, 20>& table, double phase) {
  const double x = frac(phase) * static_cast<double>(table.size());
  const int i = static_cast<int>(std::floor(x));
  const double t = x - i;
  const auto at = [&table](int k) {
    const int n = static_cast<int>(table.size());
    return table[static_cast<std::size_t>(((k % n) + n) % n)];
  };
  const double p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
  return 0.5 * ((2.0 * p1) + (-p0 + p2) * t + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t * t +
                (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * t * t * t);
}

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

LegAngles leg_at(double phase, double amplitude) {
  const double p = frac(phase);
  LegAngles leg;
  leg.thigh_rad = amplitude * (hip_flexion_deg(p) - kPelvicTiltDeg) * kDeg;
  leg.knee_rad = std::clamp(0.75 + 0.25 * amplitude, 0.8, 1.15) * knee_flexion_deg(p) * kDeg;
  const double shank_rad = leg.thigh_rad - leg.knee_rad;
  const double free_pitch = shank_rad + ankle_dorsiflexion_deg(p) * kDeg;
  // Between loading response and heel rise the foot is flat on the floor, whatever the ankle curve says.
  const double flat = smoothstep(0.03, 0.09, p) * (1.0 - smoothstep(0.36, 0.44, p));
  leg.foot_pitch_rad = (1.0 - flat) * free_pitch;
  return leg;
}

// The phase reached after evenly spaced fractions of a step, from the advance at evenly spaced phases.
std::vector<double> invert_advance(const std::vector<double>& advance_m, double step_m) {
  std::vector<double> phase_of_step(kSupportSamples + 1, 0.0);
  for (int j = 0; j <= kSupportSamples; ++j) {
    const double within_m = step_m * j / kSupportSamples;
    const auto upper = std::upper_bound(advance_m.begin(), advance_m.end(), within_m);
    const auto i = static_cast<std::size_t>(
        std::clamp<std::ptrdiff_t>(upper - advance_m.begin(), 1, static_cast<std::ptrdiff_t>(kSupportSamples)) - 1);
    const double t = std::clamp((within_m - advance_m[i]) / (advance_m[i + 1] - advance_m[i]), 0.0, 1.0);
    phase_of_step[static_cast<std::size_t>(j)] = 0.5 * (static_cast<double>(i) + t) / kSupportSamples;
  }
  return phase_of_step;
}

// Smooths the table's (periodic) deviation from uniform pace, so that the joints do not change pace abruptly
// at heel strike (at the cost of a few millimetres of heel slide), keeping whole steps on heel strikes.
std::vector<double> smooth_phase_table(const std::vector<double>& phase_of_step) {
  const auto uniform = [](int j) { return 0.5 * j / kSupportSamples; };
  const auto deviation = [&](int j) {
    const int k = (j % kSupportSamples + kSupportSamples) % kSupportSamples;
    return phase_of_step[static_cast<std::size_t>(k)] - uniform(k);
  };
  constexpr int kHalfWindow = 8;
  std::vector<double> smoothed(kSupportSamples, 0.0);
  for (int j = 0; j < kSupportSamples; ++j) {
    for (int k = -kHalfWindow; k <= kHalfWindow; ++k) smoothed[static_cast<std::size_t>(j)] += deviation(j + k);
    smoothed[static_cast<std::size_t>(j)] /= 2 * kHalfWindow + 1;
  }
  std::vector<double> result(kSupportSamples + 1, 0.5);
  for (int j = 0; j < kSupportSamples; ++j) {
    result[static_cast<std::size_t>(j)] = uniform(j) + smoothed[static_cast<std::size_t>(j)] - smoothed[0];
  }
  return result;
}

}  // namespace

double hip_flexion_deg(double phase) { return periodic_curve(kHipDeg, phase); }
double knee_flexion_deg(double phase) { return periodic_curve(kKneeDeg, phase); }
double ankle_dorsiflexion_deg(double phase) { return periodic_curve(kAnkleDeg, phase); }

GaitModel::GaitModel(const BodyShape& shape, double speed_mps) : shape_(shape), speed_mps_(speed_mps) {
  SMC_CHECK(speed_mps > 0.0, speed_mps);
  // Cadence grows with the square root of speed (step length grows too), slower for longer legs.
  const double cadence =
      kReferenceCadence * std::sqrt(speed_mps / kReferenceSpeedMps) * std::sqrt(kReferenceLegM / shape.leg_length_m());
  amplitude_ = calibrate_amplitude(speed_mps / cadence);
  std::vector<double> advance_m;
  step_m_ = support_advance(amplitude_, &advance_m);
  phase_of_step_ = smooth_phase_table(invert_advance(advance_m, step_m_));
}

double GaitModel::calibrate_amplitude(double target_step_m) const {
  double low = kMinAmplitude, high = kMaxAmplitude;
  if (support_advance(high, nullptr) < target_step_m) return high;  // a very fast walk: more steps instead
  if (support_advance(low, nullptr) > target_step_m) return low;    // a very slow walk: fewer steps instead
  for (int iteration = 0; iteration < 20; ++iteration) {
    const double mid = 0.5 * (low + high);
    (support_advance(mid, nullptr) < target_step_m ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

BodyAngles GaitModel::angles(double phase) const { return angles_with(phase, amplitude_); }

BodyAngles GaitModel::angles_with(double phase, double amplitude) const {
  BodyAngles a;
  const double left = frac(phase), right = frac(phase + 0.5);
  a.leg_left = leg_at(left, amplitude);
  a.leg_right = leg_at(right, amplitude);
  // Each arm swings with the opposite leg's thigh; the swing grows with speed.
  const double swing = std::clamp(speed_mps_ / kReferenceSpeedMps, 0.3, 1.4);
  const auto arm = [swing](double opposite_leg_phase) {
    const double n = (hip_flexion_deg(opposite_leg_phase) - 11.0) / 21.0;  // -1 (back) .. 1 (forward)
    ArmAngles arm_angles;
    arm_angles.flexion_rad = (swing * 16.0 * n - 3.0) * kDeg;
    arm_angles.abduction_rad = 8.0 * kDeg;
    arm_angles.elbow_rad = (16.0 + swing * 9.0 * (n + 1.0)) * kDeg;
    return arm_angles;
  };
  a.arm_left = arm(right);
  a.arm_right = arm(left);
  const double hip_difference = (hip_flexion_deg(left) - hip_flexion_deg(right)) / 42.0;
  a.pelvis_yaw_rad = 4.0 * kDeg * amplitude * hip_difference;
  a.trunk_yaw_rad = -1.6 * a.pelvis_yaw_rad;  // the shoulders turn against the pelvis
  a.trunk_lean_rad = (2.0 + 1.5 * std::min(speed_mps_ / kReferenceSpeedMps, 1.5)) * kDeg;
  return a;
}

double GaitModel::phase_at_distance(double distance_m) const {
  const double steps = std::floor(distance_m / step_m_);
  const double x = (distance_m - steps * step_m_) / step_m_ * kSupportSamples;
  const auto i = std::clamp(static_cast<int>(std::floor(x)), 0, kSupportSamples - 1);
  const double t = x - i;
  const auto index = static_cast<std::size_t>(i);
  const double a = phase_of_step_[index], b = phase_of_step_[index + 1];
  return 0.5 * steps + a + (b - a) * t;
}

double GaitModel::support_advance(double amplitude, std::vector<double>* advances) const {
  // The left foot supports the body from its heel strike (phase 0) to the right heel strike (phase 0.5). It
  // pivots about the lower of two points of its sole, the heel and the ball, which stays put on the floor;
  // while the foot is flat it does not move at all. The pelvis advances by what the pivot moves back.
  const Placement placement{{0.0, 0.0}, {0.0, 0.0, 1.0}, 0.0};
  const cv::Vec3d& semi = shape_.foot_semi_m;
  const cv::Vec3d heel_local(0.0, -0.527 * semi[1], -0.85 * semi[2]);
  const cv::Vec3d ball_local(0.0, -0.8 * semi[1], 0.6 * semi[2]);
  double pivot_ground_m = 0.0, pelvis_m = 0.0;
  bool on_heel = true;
  if (advances != nullptr) advances->assign(kSupportSamples + 1, 0.0);
  for (int i = 0; i <= kSupportSamples; ++i) {
    const double phase = 0.5 * i / kSupportSamples;
    const PosedBody body = pose_body(shape_, angles_with(phase, amplitude), placement);
    const Ellipsoid& foot = body.primitive(BodyPart::kFootLeft).ellipsoid;
    const cv::Vec3d heel = foot.centre + foot.axes * heel_local;
    const cv::Vec3d ball = foot.centre + foot.axes * ball_local;
    // The waist is at z = 0 in this placement, so a point's z is its offset ahead of the pelvis.
    const double heel_ahead_m = heel[2], ball_ahead_m = ball[2];
    const bool heel_lower = heel[1] > ball[1];  // y grows downwards
    if (i == 0) {
      on_heel = heel_lower;
      pivot_ground_m = on_heel ? heel_ahead_m : ball_ahead_m;  // pelvis starts at 0
    }
    pelvis_m = pivot_ground_m - (on_heel ? heel_ahead_m : ball_ahead_m);
    if (on_heel && !heel_lower) {
      on_heel = false;  // the forefoot has come down: the ball takes over where it now is
      pivot_ground_m = pelvis_m + ball_ahead_m;
    }
    if (advances != nullptr) {
      // Kept strictly increasing so that it can be inverted.
      const double previous = i > 0 ? (*advances)[static_cast<std::size_t>(i - 1)] + 1e-6 : 0.0;
      (*advances)[static_cast<std::size_t>(i)] = std::max(pelvis_m, previous);
    }
  }
  return advances != nullptr ? advances->back() : pelvis_m;
}

}  // namespace smc::synth
