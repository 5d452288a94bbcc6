// The person's own left and right (report 3.4, model levels 4 and 5, and 5.3) from the movement direction,
// for a pair of side candidates (feet or hips), index 0 at the smaller image x and index 1 at the larger:
// - back_to_front (toward the camera) and stationary (assumed facing the camera): the left is at larger x;
// - front_to_back (away, back to the camera): the left is at smaller x;
// - left_to_right (moving to +x): the person's left side faces away from the camera, so the candidate farther
//   from the camera (smaller disparity) is the left one;
// - right_to_left: the farther one is the right one ("the furthest foot away would be considered the right").
// When the depths cannot tell the two apart, the lateral cases fall back to the facing-the-camera rule.
// Thread-safety: stateless functions.
#pragma once

#include <opencv2/core.hpp>

#include "core/direction.h"
#include "stereo/depth_lookup.h"

namespace smc::pose {

inline constexpr int kUnknownSide = -1;

// Index (0 or 1) of the candidate farther from the camera: the smaller mask-aware ROI-average disparity
// within radius_px; kUnknownSide when either has no disparity or they differ by less than 1/16 pixel.
int farther_candidate(const stereo::DepthLookup& depth, const cv::Point2d& candidate0, const cv::Point2d& candidate1,
                      int radius_px);

// Index (0 or 1) of the person's left candidate; farther: result of farther_candidate (used when lateral).
int left_candidate(core::Direction direction, int farther);

}  // namespace smc::pose
