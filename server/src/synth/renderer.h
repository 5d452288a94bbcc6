// Ray-casting renderer of the synthetic stereo walker (DESIGN section 6, synth/): one ray per pixel of each
// camera's distorted image (the rays come from undistorting every pixel once, so the calibration is exact),
// intersected with the room, the moving prop and the person's primitives, shaded with Lambertian light and
// band-limited procedural textures. The static room is rendered once per camera and cached with its depth;
// per frame only rays that reach the bounding sphere of the person or the prop are traced again, and inside
// it each primitive's own bounding sphere culls it first. With Lighting::floor_shadows, floor pixels whose
// ray toward the light passes near the person are darkened by the fraction of a fixed pattern of rays over the
// light's disc that the person blocks (ambient light only where all are blocked), so the shadow lies on the
// floor consistently in both cameras and moves with the body. Rows are rendered with cv::parallel_for_; every
// pixel is a pure function of its inputs, so the output does not depend on the thread count.
// Thread-safety: immutable after construction; render() may be called from several threads.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <vector>

#include "synth/appearance.h"
#include "synth/body_model.h"
#include "synth/scene.h"
#include "synth/stereo_rig.h"

namespace smc::synth {

struct SurfaceHit {
  double t = kNoHit;       // distance along the (unit) ray
  std::uint8_t label = 0;  // BodyPart value, kPropLabel, or 0 for none
  int primitive = -1;      // index into PosedBody::primitives when a body part was hit
};

class Renderer {
 public:
  Renderer(const StereoRig& rig, const Room& room, RoomAppearance room_appearance, BodyAppearance body_appearance,
           Lighting lighting = {});

  // Linear RGB radiance (CV_32FC3) and labels (CV_8U: BodyPart, kPropLabel or 0) of camera 0 (left) or 1.
  void render(int camera, const PosedBody& body, const SceneState& scene, cv::Mat& radiance, cv::Mat& labels) const;

  // The first surface of the person or the prop along a ray (the room is ignored), closer than t_max.
  SurfaceHit first_hit(const Ray& ray, const PosedBody& body, const SceneState& scene, double t_max = kNoHit) const;

  const RigCamera& camera(int index) const { return eyes_.at(static_cast<std::size_t>(index)).camera; }

  // Fraction (0..1) of the light's disc that the person hides from a floor point; 0 without floor shadows.
  double shadow_fraction(const cv::Vec3d& floor_point, const PosedBody& body) const;

 private:
  struct Eye {
    RigCamera camera;
    cv::Mat rays;          // CV_32FC3 unit world directions
    cv::Mat background;    // CV_32FC3 radiance of the empty room at light gain 1
    cv::Mat background_t;  // CV_32F distance to the room surface
    cv::Mat on_floor;      // CV_8U: 1 where the room surface is the floor
  };
  void render_background(Eye& eye) const;
  cv::Vec3d shade_body(const Ray& ray, const SurfaceHit& hit, const PosedBody& body, double focal_px) const;
  cv::Vec3d shade_prop(const Ray& ray, double t, const Box& prop, double focal_px) const;

  Room room_;
  RoomAppearance room_appearance_;
  BodyAppearance body_appearance_;
  Lighting lighting_;
  std::vector<cv::Vec3d> shadow_rays_;  // unit directions over the light's disc (floor_shadows only)
  double shadow_keep_ = 1.0;            // radiance kept where the floor is fully shadowed (ambient share)
  std::array<Eye, 2> eyes_;
};

}  // namespace smc::synth
