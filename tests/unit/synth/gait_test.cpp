#include "synth/gait.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "synth/path.h"

namespace smc::synth {
namespace {

constexpr double kFloorY = 1.2;

struct CurveStats {
  double min = 1e9, max = -1e9, argmax = 0;
};

CurveStats stats_of(double (*curve)(double), double from, double to) {
  CurveStats s;
  for (int i = 0; i <= 1000; ++i) {
    const double phase = from + (to - from) * i / 1000.0;
    const double v = curve(phase);
    s.min = std::min(s.min, v);
    if (v > s.max) {
      s.max = v;
      s.argmax = phase;
    }
  }
  return s;
}

TEST(GaitCurves, HipKneeAndAnkleRangesAreNormative) {
  const CurveStats hip = stats_of(hip_flexion_deg, 0.0, 1.0);
  EXPECT_NEAR(hip.min, -10.0, 2.0);
  EXPECT_NEAR(hip.max, 32.0, 3.0);
  // Knee: the loading-response hump in stance and the ~60 deg peak in swing.
  const CurveStats stance_knee = stats_of(knee_flexion_deg, 0.0, 0.4);
  EXPECT_NEAR(stance_knee.max, 16.0, 4.0);
  EXPECT_NEAR(stance_knee.argmax, 0.15, 0.05);
  const CurveStats swing_knee = stats_of(knee_flexion_deg, 0.5, 1.0);
  EXPECT_NEAR(swing_knee.max, 61.0, 3.0);
  EXPECT_NEAR(swing_knee.argmax, 0.72, 0.04);
  EXPECT_LT(knee_flexion_deg(0.4), 7.0);  // between the humps the knee nearly straightens
  // Ankle: plantarflexion after heel strike, dorsiflexion in late stance, push-off plantarflexion.
  const CurveStats ankle = stats_of(ankle_dorsiflexion_deg, 0.0, 1.0);
  EXPECT_NEAR(ankle.max, 10.0, 2.0);
  EXPECT_NEAR(ankle.min, -16.0, 3.0);
  EXPECT_LT(ankle_dorsiflexion_deg(0.05), -3.0);
  // Periodic.
  EXPECT_NEAR(hip_flexion_deg(0.999999), hip_flexion_deg(0.0), 1e-3);
  EXPECT_NEAR(knee_flexion_deg(2.3), knee_flexion_deg(0.3), 1e-9);
}

TEST(Gait, CadenceAndStrideFollowTheSpeed) {
  const BodyShape shape = make_body_shape(1.75, 1.0);
  const GaitModel normal(shape, 1.3);
  EXPECT_NEAR(normal.cadence_steps_per_s(), 1.8, 0.05);
  EXPECT_NEAR(normal.stride_m(), 2 * 1.3 / normal.cadence_steps_per_s(), 1e-9);
  const GaitModel slow(shape, 0.7), fast(shape, 2.0);
  EXPECT_LT(slow.cadence_steps_per_s(), normal.cadence_steps_per_s());
  EXPECT_GT(fast.cadence_steps_per_s(), normal.cadence_steps_per_s());
  EXPECT_LT(slow.stride_m(), normal.stride_m());
  EXPECT_GT(fast.stride_m(), normal.stride_m());
  // The hip range at normal speed stays near the normative -10..+30 deg.
  EXPECT_NEAR(normal.amplitude(), 1.0, 0.15);
}

// Walks a straight line at constant speed and checks that the foot in mid-stance does not slide, that some
// foot always touches the floor and none goes through it, and that the pelvis bobs a few centimetres.
TEST(Gait, StanceFootBarelySlidesAtConstantSpeed) {
  for (const double speed : {0.8, 1.3, 1.8}) {
    const BodyShape shape = make_body_shape(1.72, 1.0);
    const GaitModel gait(shape, speed);
    const double dt = 1.0 / 120.0;
    double slide_sum = 0.0, slide_max = 0.0, waist_low = 1e9, waist_high = -1e9;
    int samples = 0;
    std::array<double, 2> previous_ankle_z{};
    for (int i = 0; i < 240; ++i) {
      const double distance = speed * i * dt;
      const double phase = gait.phase_at_distance(distance);
      const PosedBody body = pose_body(shape, gait.angles(phase), {{0.0, distance}, {0, 0, 1}, kFloorY});
      const double lowest = std::max(body.foot_contacts[0][1], body.foot_contacts[1][1]);
      ASSERT_NEAR(lowest, kFloorY, 1e-9);
      const double waist_y = body.joint(core::Keypoint::kWaist)[1];
      waist_low = std::min(waist_low, waist_y);
      waist_high = std::max(waist_high, waist_y);
      for (int side = 0; side < 2; ++side) {
        const double leg_phase = std::fmod(phase + 0.5 * side, 1.0);
        const double z = body.ankles[static_cast<std::size_t>(side)][2];
        if (i > 0 && leg_phase > 0.12 && leg_phase < 0.33) {  // the flat-foot part of stance
          const double slide = std::abs(z - previous_ankle_z[static_cast<std::size_t>(side)]) / dt;
          slide_sum += slide;
          slide_max = std::max(slide_max, slide);
          ++samples;
        }
        previous_ankle_z[static_cast<std::size_t>(side)] = z;
      }
    }
    ASSERT_GT(samples, 50);
    EXPECT_LT(slide_sum / samples, 0.05 * speed) << speed;
    EXPECT_LT(slide_max, 0.15 * speed) << speed;
    EXPECT_GT(waist_high - waist_low, 0.015) << speed;
    EXPECT_LT(waist_high - waist_low, 0.08) << speed;
  }
}

TEST(Gait, PhaseFollowsTheDistanceWalked) {
  const GaitModel gait(make_body_shape(1.8, 1.0), 1.3);
  EXPECT_NEAR(gait.phase_at_distance(0.0), 0.0, 1e-9);
  EXPECT_NEAR(gait.phase_at_distance(gait.step_m()), 0.5, 1e-9);
  EXPECT_NEAR(gait.phase_at_distance(gait.stride_m() * 3), 3.0, 1e-9);
  double previous = -1.0;
  for (int i = 0; i <= 500; ++i) {
    const double phase = gait.phase_at_distance(0.01 * i);
    EXPECT_GT(phase, previous);
    previous = phase;
  }
}

TEST(Gait, ArmsSwingOppositeToTheLegs) {
  const GaitModel gait(make_body_shape(1.75, 1.0), 1.3);
  // Near phase 0.9 the left thigh is most flexed: the right arm is forward, the left arm back.
  const BodyAngles a = gait.angles(0.9);
  EXPECT_GT(a.leg_left.thigh_rad, a.leg_right.thigh_rad);
  EXPECT_GT(a.arm_right.flexion_rad, a.arm_left.flexion_rad);
  EXPECT_GT(a.arm_right.elbow_rad, 0.2);
  EXPECT_GT(a.arm_left.elbow_rad, 0.2);
}

TEST(Path, CornersAreRoundedAndTheHeadingIsContinuous) {
  const Path path({{0, 0}, {2, 0}, {2, 2}}, 0.5);
  EXPECT_NEAR(path.length_m(), 1.5 + 1.5 + 0.25 * 3.14159265358979323846, 1e-9);
  cv::Point2d previous_position = path.position(0.0), previous_tangent = path.tangent(0.0);
  for (int i = 1; i <= 400; ++i) {
    const double s = path.length_m() * i / 400.0;
    const cv::Point2d p = path.position(s), t = path.tangent(s);
    EXPECT_NEAR(cv::norm(p - previous_position), path.length_m() / 400.0, 1e-3);
    EXPECT_LT(cv::norm(t - previous_tangent), 0.05);
    EXPECT_NEAR(cv::norm(t), 1.0, 1e-9);
    EXPECT_LE(p.x, 2.0 + 1e-9);
    previous_position = p;
    previous_tangent = t;
  }
  EXPECT_NEAR(path.position(path.length_m()).y, 2.0, 1e-9);
  // Beyond the ends the path continues straight.
  EXPECT_NEAR(path.position(-1.0).x, -1.0, 1e-9);
  EXPECT_NEAR(path.position(path.length_m() + 1.0).y, 3.0, 1e-9);
}

}  // namespace
}  // namespace smc::synth
