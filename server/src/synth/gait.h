// The walking gait of the synthetic person (DESIGN section 6, synth/): normative sagittal joint angle curves
// over the gait cycle (after Winter's and Perry's data; phase 0 = heel strike of that leg): hip about -10..+30
// deg, knee with the loading-response hump (~18 deg) and the swing peak (~60 deg), ankle plantar- and
// dorsiflexion, the stance foot held flat between loading response and heel rise; arms swinging opposite to
// the legs with some elbow flexion; pelvis and counter-rotating trunk yaw. Cadence follows the speed (~1.8
// steps/s at 1.3 m/s, slower for longer legs) and the angle amplitude is calibrated so that one step of the
// legs covers speed / cadence. The phase is driven by the distance walked: within each step it advances
// exactly as the support foot pivots over the floor (heel, flat foot, ball of the foot), so at constant
// walking speed the stance foot does not slide. The vertical bob comes from the kinematics (pose_body lowers
// the body onto its lowest foot point). Thread-safety: immutable after construction, safe from any thread.
#pragma once

#include <vector>

#include "synth/body_model.h"

namespace smc::synth {

// Normative curves in degrees at a phase in cycles (any real number; periodic with period 1).
double hip_flexion_deg(double phase);
double knee_flexion_deg(double phase);
double ankle_dorsiflexion_deg(double phase);

class GaitModel {
 public:
  GaitModel(const BodyShape& shape, double speed_mps);

  double speed_mps() const { return speed_mps_; }
  double cadence_steps_per_s() const { return speed_mps_ / step_m_; }
  double stride_m() const { return 2.0 * step_m_; }  // one full cycle (two steps)
  double amplitude() const { return amplitude_; }    // scale of the sagittal angles

  // Joint angles at a gait phase (cycles; the left leg's heel strike at integer phases).
  BodyAngles angles(double phase) const;
  // Gait phase (cycles) after walking a distance from a left heel strike: one step per step length, and
  // within a step the phase at which the pelvis, carried by the non-slipping support foot, has got there.
  double phase_at_distance(double distance_m) const;
  double step_m() const { return step_m_; }

 private:
  BodyAngles angles_with(double phase, double amplitude) const;
  // The angle amplitude at which one step of the legs covers the target step length (bisection).
  double calibrate_amplitude(double target_step_m) const;
  // Pelvis advance over half a cycle (left heel strike to right heel strike) while the left foot pivots on
  // the floor without slipping; optionally the advance at each sample phase of that half cycle.
  double support_advance(double amplitude, std::vector<double>* advances) const;

  BodyShape shape_;
  double speed_mps_;
  double amplitude_ = 1.0;
  double step_m_ = 0.7;
  std::vector<double> phase_of_step_;  // phase reached at evenly spaced fractions of a step, [0, 0.5]
};

}  // namespace smc::synth
