// What the pipeline produces for one frame: per person the skeleton of its model level, the movement
// direction and the performance measurements of report 3.5. Plain value types shared by pose/, metrics/,
// the CSV writer, the evaluator and (later) the network layer. Thread-safety: values.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/direction.h"
#include "core/keypoints.h"

namespace smc::core {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Where a key point's depth came from (report 3.3, "Individual Coordinates").
enum class DepthSource : std::uint8_t {
  kNone,        // no depth: the key point has pixel coordinates only
  kDirect,      // the pixel itself had a valid disparity
  kRoiAverage,  // averaged over valid disparities in the region of interest around it
  kBodyDepth,   // no disparity near it: the person's depth at the centre of mass was used
};

// What a key point's position holds once tracking over time (report 2.2.1, pose/joint_tracker.h) has run.
enum class TrackState : std::uint8_t {
  kUntracked,  // no tracking: position_m is the measurement
  kFiltered,   // the measurement was accepted: position_m is the filtered value, measured_m the measurement
  kPredicted,  // nothing was measured (occluded): position_m and pixel are the track's prediction
  kRejected,   // the measurement failed the innovation gate (an outlier): position_m is the prediction
};

struct KeypointEstimate {
  bool found = false;
  cv::Point2d pixel;       // rectified left image, pixels
  cv::Point3d position_m;  // rectified left camera frame, metres; meaningful when depth != kNone
  DepthSource depth = DepthSource::kNone;
  double confidence = 0.0;  // 0..1
  TrackState track = TrackState::kUntracked;
  bool has_measured = false;  // measured_m holds this frame's measurement (its 3D before filtering)
  cv::Point3d measured_m;
  cv::Point2d measured_pixel;
  cv::Point3d velocity_mps;  // the track's velocity; meaningful when track != kUntracked
  // The tracker's innovation of this frame's measurement: Mahalanobis distance over the gate (0 on the
  // prediction, 1 on the gate, above 1 beyond it); NaN when no prediction was compared (pose/frame_quality.h).
  double innovation = kNaN;
};

struct Skeleton {
  int model_level = 0;  // 0: no model; 1..5 as report 3.4
  // Quality of the frame's data for model building, 0..1 (report chapter 6; pose/frame_quality.h); NaN when
  // not measured. `auto` lowers the model level when it is poor.
  double quality = kNaN;
  std::array<KeypointEstimate, kKeypointCount> points{};

  KeypointEstimate& operator[](Keypoint k) { return points[static_cast<std::size_t>(index_of(k))]; }
  const KeypointEstimate& operator[](Keypoint k) const { return points[static_cast<std::size_t>(index_of(k))]; }
};

// A principal axis of a region (report eq. 3.3-3.7): direction through the centroid.
struct PrincipalAxis {
  bool valid = false;
  cv::Point2d centroid;     // pixels
  double angle_rad = 0.0;   // angle of the axis of least inertia from the image x axis, in (-pi/2, pi/2]
  double elongation = 0.0;  // sqrt(major / minor second moment); 1 for a disc
};

// 2D boxes of report 3.5: axis aligned and principal-axis aligned.
struct RegionBoxes {
  bool valid = false;
  cv::Rect2d axis_aligned;   // pixels
  cv::RotatedRect oriented;  // aligned with the region's principal axis
};

struct Box3d {
  bool valid = false;
  cv::Point3d min_m;
  cv::Point3d max_m;
};

struct Metrics {
  bool has_com = false;
  cv::Point2d com_px;
  cv::Point3d com_m;
  double speed_mps = kNaN;       // eq. 3.11-3.14 over the speed window, per second from the timestamps
  double accel_mps2 = kNaN;      // eq. 3.15, per second
  double cyclic_area_px = kNaN;  // eq. 3.10: silhouette area below the centre of mass
  // From the tracked (Kalman-filtered) centre of mass: the walking speed along its path over the last
  // metrics.filtered_speed_window_s (metrics/path_speed.h), acceleration eq. 3.15 over those speeds. NaN
  // without a track or until the track spans most of the window.
  double speed_filtered_mps = kNaN;
  double accel_filtered_mps2 = kNaN;
  PrincipalAxis axis_whole, axis_upper, axis_lower;
  RegionBoxes box_whole, box_upper, box_lower;
  Box3d box_3d;
};

struct PersonResult {
  int id = 0;
  Direction direction = Direction::kStationary;
  Skeleton skeleton;
  Metrics metrics;
  double mask_area_px = 0.0;
  cv::Rect bbox_px;
};

// Counters of one frame's depth look-ups, so that the ROI fallback rate can be reported (report 4.3: 12 %).
// How the joints got their depth: lookups counts the per-pixel look-ups of report 3.3 (direct, ROI average
// or failed), body_depth the joints that took the person's depth for want of one, body_part the joints whose
// depth came from the interior of their body part (pose/joint_depth.h), which need no per-pixel look-up.
struct DepthLookupStats {
  int lookups = 0;
  int direct = 0;
  int roi_average = 0;
  int body_depth = 0;
  int failed = 0;
  int body_part = 0;
};

struct FrameResult {
  std::int64_t index = 0;
  double time_s = 0.0;
  std::vector<PersonResult> people;
  DepthLookupStats depth_stats;
};

}  // namespace smc::core
