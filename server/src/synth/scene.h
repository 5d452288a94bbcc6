// The static room of the synthetic recordings and what changes in it over time (DESIGN section 6, synth/):
// a box-shaped room seen from inside (floor at the rig's floor height, ceiling 3 m above it, back wall 9 m in
// front of the camera, side walls 4 m to either side), an optional moving prop (the clutter scenario's box
// on the floor) and the global light level (the clutter scenario's sudden illumination change).
// World frame: the level frame of the left camera (x right, y down, z forward). Thread-safety: values and
// stateless functions.
#pragma once

#include <opencv2/core.hpp>

#include <optional>

#include "synth/appearance.h"
#include "synth/primitives.h"

namespace smc::synth {

enum class Surface : std::uint8_t { kFloor, kCeiling, kBackWall, kLeftWall, kRightWall, kFrontWall };

struct Room {
  double floor_y_m = 1.2;
  double ceiling_y_m = 1.2 - 3.0;
  double left_x_m = -4.0, right_x_m = 4.0;
  double back_z_m = 9.0, front_z_m = -1.5;
};

struct RoomHit {
  double t = kNoHit;
  Surface surface = Surface::kFloor;
  cv::Vec3d point, normal;
  cv::Point2d plane_m;  // coordinates in the surface's plane: (x, z) on floor and ceiling, (horizontal, height
                        // above the floor) on walls
};

// The ray starts inside the room, so it always leaves it through exactly one surface.
RoomHit intersect_room(const Room& room, const Ray& ray);

// Albedo of a room surface point, band-limited by the footprint.
cv::Vec3d room_albedo(const RoomAppearance& appearance, const RoomHit& hit, double footprint_m);

struct SceneState {
  double light_gain = 1.0;  // multiplies all light (ambient and directional)
  std::optional<Box> prop;  // the moving prop, when the scenario has one
};

}  // namespace smc::synth
