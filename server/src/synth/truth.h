// Exact ground truth of a synthetic frame (DESIGN section 3, groundtruth.csv): each joint of the posed body
// moved from the world into the left camera frame, then into the rectified left camera frame of the
// calibration that was written (stereo::compute_rectified_geometry, rect_from_left_camera) and projected with
// the rectified geometry. A joint is visible when it projects inside the image and the first surface on the
// ray from the left camera to it belongs to the joint's own body parts. Thread-safety: stateless.
#pragma once

#include "capture/groundtruth.h"
#include "stereo/rectification.h"
#include "synth/body_model.h"
#include "synth/renderer.h"

namespace smc::synth {

capture::GroundTruthRow make_ground_truth(const PosedBody& body, const SceneState& scene, const Renderer& renderer,
                                          const stereo::RectifiedGeometry& geometry, std::int64_t frame, double time_s,
                                          int person = 0);

// A world point in the rectified left camera frame.
cv::Point3d rectified_from_world(const cv::Vec3d& point_world, const RigCamera& left,
                                 const stereo::RectifiedGeometry& geometry);

}  // namespace smc::synth
