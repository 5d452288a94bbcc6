// The scenarios of the synthetic walker (DESIGN sections 2 and 6): timed waypoint paths walked at the given
// speed, or standing and waving, plus the clutter scenario's moving prop and illumination change, and the two
// segmentation failure cases of report 5.1: a low lamp casting the person's strong shadow on the floor
// (shadow) and a pass close in front of the back wall (near-wall), each with its own room and light. Paths are
// laid out in the level left camera frame (x right, z forward) and scale with the person's distance d:
// lateral passes keep the whole body, stride included, inside the image (|x| <= d tan 33 deg - 0.45 m), passes toward
// or away from the camera stay between 0.8 d and 1.7 d (2.8 m .. 6 m at the default 3.5 m). Thread-safety: immutable
// after construction.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "synth/body_model.h"
#include "synth/gait.h"
#include "synth/path.h"
#include "synth/scene.h"

namespace smc::synth {

struct ScenarioEntry {
  const char* name;
  const char* description;
};

// All scenarios, in the order `synth --list` shows them.
std::span<const ScenarioEntry> scenario_catalogue();
bool is_known_scenario(const std::string& name);
std::string known_scenario_names();  // "walk-left-right, walk-right-left, ..."

struct PersonState {
  cv::Point2d position_xz;     // waist over the floor, metres
  cv::Vec3d forward{0, 0, 1};  // heading, unit and horizontal
  bool walking = true;
  double gait_phase = 0.0;   // cycles
  double wave_weight = 0.0;  // 0: arm down, 1: raised for waving
  double wave_time_s = 0.0;  // time since the wave began, for the oscillation
  double time_s = 0.0;
};

class Scenario {
 public:
  // Throws core::InputError for an unknown name (the message lists the known ones). With the gait's stride,
  // the closed tour is made a whole number of strides long, so that it loops seamlessly.
  Scenario(const std::string& name, double distance_m, double speed_mps, double stride_m = 0.0);

  const std::string& name() const { return name_; }
  double duration_s() const { return duration_s_; }
  // t_s within [0, duration_s()]; the gait supplies phase and the progression offset of the pelvis.
  PersonState person_at(double t_s, const GaitModel& gait) const;
  SceneState scene_at(double t_s) const;
  // The room (near-wall brings the back wall up behind the path) and the light (shadow: a low lamp whose
  // light the person blocks from the floor) the scenario is rendered in.
  Room room(double floor_y_m) const;
  Lighting lighting() const;
  // The joint angles of a state: the gait's when walking, standing (and waving) otherwise.
  BodyAngles angles_at(const PersonState& state, const GaitModel& gait) const;

 private:
  std::string name_;
  double speed_mps_ = 1.3;
  std::optional<Path> path_;  // walking scenarios
  cv::Point2d stand_position_xz_;
  bool waves_ = false;
  bool clutter_ = false;
  double back_wall_z_m_ = Room{}.back_z_m;
  double duration_s_ = 0.0;
};

}  // namespace smc::synth
