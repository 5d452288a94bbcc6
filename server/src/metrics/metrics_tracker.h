// Performance measurements of report 3.5 for one person: principal axes of the whole, upper and lower
// body, axis-aligned and principal-axis-aligned 2D boxes of each, a 3D box, cyclic motion (eq. 3.10),
// speed over a 5-frame window (eq. 3.11-3.14, in m/s from the timestamps) and acceleration (eq. 3.15, m/s^2),
// both raw (from the measured centre of mass, as the report) and filtered: the walking speed along the path of
// the tracked, Kalman-filtered centre of mass (pose/joint_tracker.h) over the last filtered_speed_window_s
// (metrics/path_speed.h), when tracking runs.
// Thread-safety: not thread-safe (keeps the centre-of-mass history).
#pragma once

#include <string>
#include <vector>

#include "core/result.h"
#include "metrics/boxes.h"
#include "metrics/motion.h"
#include "metrics/path_speed.h"
#include "segment/segmenter.h"
#include "stereo/depth_lookup.h"

namespace smc::metrics {

struct MetricsOptions {
  int speed_window_frames = 5;  // report 3.5: frame i against frame i-5
  double max_gap_s = 0.5;       // a longer gap in the centre-of-mass track restarts speed and acceleration
  // A faster step of the filtered centre of mass is the tracker restarting at a new position (a re-entry, a
  // lost track), not motion: the filtered speed and acceleration start again. Well above a sprint.
  double max_filtered_step_speed_mps = 10.0;
  // The filtered speed's window: two to three steps at a walk, so each step's swing of the centroid averages out.
  double filtered_speed_window_s = 1.5;

  std::vector<std::string> validate() const;
};

class MetricsTracker {
 public:
  explicit MetricsTracker(const MetricsOptions& options);
  // skeleton: this frame's model (its waist gives the centre of mass in 3D). Call once per frame with a person;
  // depth should be restricted to the person's mask (the 3D box samples it).
  core::Metrics update(const segment::Silhouette& person, const core::Skeleton& skeleton, stereo::DepthLookup& depth,
                       double time_s);
  void reset();

 private:
  MetricsOptions options_;
  SpeedEstimator kinematics_;
  PathSpeedEstimator filtered_kinematics_;
  Box3dEstimator box_3d_;
};

}  // namespace smc::metrics
