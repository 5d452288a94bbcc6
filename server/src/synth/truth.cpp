#include "synth/truth.h"

#include <cmath>

namespace smc::synth {

cv::Point3d rectified_from_world(const cv::Vec3d& point_world, const RigCamera& left,
                                 const stereo::RectifiedGeometry& geometry) {
  const cv::Vec3d in_left = left.to_camera(point_world);
  return geometry.rect_from_left_camera(cv::Point3d(in_left[0], in_left[1], in_left[2]));
}

capture::GroundTruthRow make_ground_truth(const PosedBody& body, const SceneState& scene, const Renderer& renderer,
                                          const stereo::RectifiedGeometry& geometry, std::int64_t frame, double time_s,
                                          int person) {
  capture::GroundTruthRow row;
  row.frame = frame;
  row.time_s = time_s;
  row.person = person;
  const RigCamera& left = renderer.camera(0);
  const double max_u = geometry.image_size.width - 1.0, max_v = geometry.image_size.height - 1.0;
  for (int j = 0; j < core::kJointCount; ++j) {
    const auto joint = static_cast<core::Keypoint>(j);
    const cv::Vec3d& world = body.joint(joint);
    capture::GroundTruthJoint& out = row.joints[static_cast<std::size_t>(j)];
    out.position_m = rectified_from_world(world, left, geometry);
    out.pixel = out.position_m.z > 0.0 ? geometry.project(out.position_m) : cv::Point2d(-1.0, -1.0);
    const bool inside = out.position_m.z > 0.0 && out.pixel.x >= 0.0 && out.pixel.x <= max_u && out.pixel.y >= 0.0 &&
                        out.pixel.y <= max_v;
    if (!inside) continue;
    // The joint lies inside its own parts; whatever surface the ray meets first decides.
    const cv::Vec3d to_joint = world - left.centre_world;
    const double distance = std::sqrt(to_joint.dot(to_joint));
    const SurfaceHit hit = renderer.first_hit({left.centre_world, to_joint * (1.0 / distance)}, body, scene, distance);
    out.visible = hit.label == 0 ||
                  (hit.primitive >= 0 && is_own_surface(joint, body.primitives[static_cast<std::size_t>(hit.primitive)],
                                                        left.centre_world + to_joint * (hit.t / distance)));
  }
  return row;
}

}  // namespace smc::synth
