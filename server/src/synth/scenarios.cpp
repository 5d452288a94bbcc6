#include "synth/scenarios.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/check.h"
#include "synth/stereo_rig.h"

namespace smc::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kHalfFovTan = 0.64940759319751;  // tan(33 deg)
constexpr double kBodyMarginM = 0.45;             // the waist keeps this far inside the edge, so that the stride fits

// near-wall: the back wall stands this far behind the start of the path; the path closes in on it.
constexpr double kNearWallStartGapM = 0.6, kNearWallEndGapM = 0.3;

constexpr std::array<ScenarioEntry, 11> kCatalogue = {{
    {"walk-left-right", "walks across the view from left to right at the given distance"},
    {"walk-right-left", "walks across the view from right to left at the given distance"},
    {"walk-toward", "walks straight toward the camera, from 1.7x to 0.8x the distance"},
    {"walk-away", "walks straight away from the camera, from 0.8x to 1.7x the distance"},
    {"walk-diagonal", "walks diagonally from near left to far right"},
    {"turn", "walks left to right, turns round in a half circle and walks back further away"},
    {"stand-wave", "stands facing the camera and waves the right arm"},
    {"clutter", "walks left to right while a box slides by in the background and the light jumps up"},
    {"tour", "the bundled sample: left to right, a diagonal, toward, away, right to left, as a loop (about 12 s)"},
    {"shadow", "walks left to right under a low lamp on the left that casts a strong soft-edged shadow on the floor"},
    {"near-wall", "walks left to right close in front of the back wall, from 0.6 m to 0.3 m away from it"},
}};

// Half the lateral range in which the whole body stays inside the image at depth z.
double lateral_limit_m(double z_m) { return z_m * kHalfFovTan - kBodyMarginM; }

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// stand-wave timeline (seconds): stand, raise the arm, wave, lower it, stand.
constexpr double kWaveRaiseStart = 1.0, kWaveRaised = 1.7, kWaveLowerStart = 4.9, kWaveLowered = 5.6;
constexpr double kStandWaveDuration = 6.0;
constexpr double kWaveHz = 1.6;

std::vector<cv::Point2d> waypoints_of(const std::string& name, double d, double loop_padding_m) {
  const double x = lateral_limit_m(d);
  if (name == "walk-left-right" || name == "clutter" || name == "shadow") return {{-x, d}, {x, d}};
  if (name == "near-wall") return {{-x, d}, {x, d + kNearWallStartGapM - kNearWallEndGapM}};
  if (name == "walk-right-left") return {{x, d}, {-x, d}};
  if (name == "walk-toward") return {{0.0, 1.7 * d}, {0.0, 0.8 * d}};
  if (name == "walk-away") return {{0.0, 0.8 * d}, {0.0, 1.7 * d}};
  if (name == "walk-diagonal") {
    return {{-0.8 * lateral_limit_m(0.8 * d), 0.8 * d}, {0.8 * lateral_limit_m(1.7 * d), 1.7 * d}};
  }
  if (name == "turn") {
    const double back_z = d + 1.0;
    return {{-x, d}, {x - 0.5, d}, {x - 0.5, back_z}, {-lateral_limit_m(back_z), back_z}};
  }
  if (name == "tour") {
    // A closed loop: after the last pass the walker leaves the view on the left, turns and re-enters where
    // the loop began, so that the bundled sample can play in a loop without a jump.
    const double near_z = 0.85 * d, far_z = 1.55 * d, back_z = 1.4 * d;
    const double outside_x = -lateral_limit_m(back_z) - 0.3 - loop_padding_m;
    return {{-x, d},
            {x, d},
            {-0.1 * d, far_z},
            {-0.1 * d, near_z},
            {0.15 * d, near_z},
            {0.15 * d, back_z},
            {outside_x, back_z},
            {outside_x, d},
            {-x, d}};
  }
  return {};
}

double corner_radius_of(const std::string& name) { return name == "turn" ? 0.5 : 0.45; }

}  // namespace

std::span<const ScenarioEntry> scenario_catalogue() { return kCatalogue; }

bool is_known_scenario(const std::string& name) {
  return std::any_of(kCatalogue.begin(), kCatalogue.end(), [&name](const ScenarioEntry& e) { return name == e.name; });
}

std::string known_scenario_names() {
  std::string names;
  for (const ScenarioEntry& e : kCatalogue) {
    if (!names.empty()) names += ", ";
    names += e.name;
  }
  return names;
}

Scenario::Scenario(const std::string& name, double distance_m, double speed_mps, double stride_m)
    : name_(name), speed_mps_(speed_mps) {
  if (!is_known_scenario(name)) {
    throw core::InputError("synth.scenario must be one of " + known_scenario_names() + ", got \"" + name + "\"");
  }
  SMC_CHECK(distance_m > 0.0 && speed_mps > 0.0, distance_m << " " << speed_mps);
  if (name == "stand-wave") {
    stand_position_xz_ = {0.0, distance_m};
    waves_ = true;
    duration_s_ = kStandWaveDuration;
    return;
  }
  path_.emplace(waypoints_of(name, distance_m, 0.0), corner_radius_of(name));
  if (name == "tour" && stride_m > 0.0) {
    // Lengthen the loop (moving its off-screen return leg outwards) to a whole number of strides, so that
    // the gait is in the same phase when the loop starts again.
    const double strides = std::ceil(path_->length_m() / stride_m - 1e-9);
    const double padding_m = 0.5 * (strides * stride_m - path_->length_m());
    path_.emplace(waypoints_of(name, distance_m, padding_m), corner_radius_of(name));
  }
  clutter_ = name == "clutter";
  if (name == "near-wall") back_wall_z_m_ = distance_m + kNearWallStartGapM;
  duration_s_ = path_->length_m() / speed_mps;
}

PersonState Scenario::person_at(double t_s, const GaitModel& gait) const {
  PersonState state;
  state.time_s = t_s;
  if (!path_) {
    state.walking = false;
    state.position_xz = stand_position_xz_;
    state.forward = {0.0, 0.0, -1.0};  // facing the camera
    if (waves_) {
      state.wave_weight =
          smoothstep(kWaveRaiseStart, kWaveRaised, t_s) * (1.0 - smoothstep(kWaveLowerStart, kWaveLowered, t_s));
      state.wave_time_s = std::max(0.0, t_s - kWaveRaiseStart);
    }
    return state;
  }
  // The phase follows the distance walked, so the support foot stays put at constant speed.
  const double s_m = speed_mps_ * t_s;
  state.gait_phase = gait.phase_at_distance(s_m);
  state.position_xz = path_->position(s_m);
  const cv::Point2d tangent = path_->tangent(s_m);
  state.forward = {tangent.x, 0.0, tangent.y};
  return state;
}

BodyAngles Scenario::angles_at(const PersonState& state, const GaitModel& gait) const {
  if (state.walking) return gait.angles(state.gait_phase);
  BodyAngles a = BodyAngles::standing();
  // Quiet standing still sways a little, which real double-difference segmentation has to live with.
  a.trunk_lean_rad = (1.0 + 0.4 * std::sin(2.0 * kPi * 0.25 * state.time_s)) * kDeg;
  if (state.wave_weight > 0.0) {
    const double w = state.wave_weight;
    const double oscillation = std::sin(2.0 * kPi * kWaveHz * state.wave_time_s);
    const ArmAngles down = a.arm_right;
    ArmAngles& arm = a.arm_right;
    arm.flexion_rad = down.flexion_rad + w * (15.0 * kDeg - down.flexion_rad);
    arm.abduction_rad = down.abduction_rad + w * (100.0 * kDeg - down.abduction_rad);
    arm.elbow_rad = down.elbow_rad + w * ((70.0 + 25.0 * oscillation * w) * kDeg - down.elbow_rad);
    arm.frontal_bend = w;
  }
  return a;
}

Room Scenario::room(double floor_y_m) const {
  Room room;
  room.floor_y_m = floor_y_m;
  room.ceiling_y_m = floor_y_m - 3.0;
  room.back_z_m = back_wall_z_m_;
  return room;
}

Lighting Scenario::lighting() const {
  Lighting light;
  if (name_ != "shadow") return light;
  // A lamp low on the left in front of the person (about 47 deg above the floor): the shadow falls to the
  // right and behind, about 0.9 body heights long, touching the feet; with less ambient light it is a dark
  // region of the floor, under a third of the lit floor's brightness.
  light.to_light = normalized(cv::Vec3d(-0.75, -1.0, -0.55));
  light.ambient = 0.25;
  light.diffuse = 0.85;
  light.floor_shadows = true;
  light.light_radius_rad = 4.0 * kDeg;
  return light;
}

SceneState Scenario::scene_at(double t_s) const {
  SceneState scene;
  if (!clutter_) return scene;
  // The light jumps up by a third half way through (a lamp switched on).
  scene.light_gain = t_s < 0.5 * duration_s_ ? 1.0 : 1.35;
  // A box on a trolley slides from right to left in front of the back wall; it passes behind the person only
  // after the light has changed, so both events can be seen on their own.
  const double progress = duration_s_ > 0.0 ? t_s / duration_s_ : 0.0;
  const double x = 3.2 - 3.4 * progress;
  const double yaw = 15.0 * kDeg;
  Box box;
  box.half = {0.30, 0.35, 0.22};
  box.centre = {x, kCameraHeightM - box.half[1], 7.2};
  box.axes = cv::Matx33d(std::cos(yaw), 0, std::sin(yaw), 0, 1, 0, -std::sin(yaw), 0, std::cos(yaw));
  scene.prop = box;
  return scene;
}

}  // namespace smc::synth
