#include "synth/scene.h"

#include <algorithm>

namespace smc::synth {
namespace {

// Box filter of a step edge: the covered fraction of a footprint-wide pixel at a signed distance.
double covered(double signed_distance_m, double footprint_m) {
  return std::clamp(0.5 + signed_distance_m / std::max(footprint_m, 1e-6), 0.0, 1.0);
}

cv::Vec3d with_pictures(cv::Vec3d albedo, const std::vector<WallPicture>& pictures, const cv::Point2d& plane,
                        std::uint32_t key, double footprint_m) {
  for (std::size_t i = 0; i < pictures.size(); ++i) {
    const cv::Rect2d& a = pictures[i].area;
    const double inside_x = std::min(plane.x - a.x, a.x + a.width - plane.x);
    const double inside_y = std::min(plane.y - a.y, a.y + a.height - plane.y);
    const double coverage = covered(inside_x, footprint_m) * covered(inside_y, footprint_m);
    if (coverage <= 0.0) continue;
    const cv::Vec3d local(plane.x, plane.y, 0.0);
    const cv::Vec3d picture =
        material_albedo(pictures[i].material, local, key + 0x1000u * static_cast<std::uint32_t>(i + 1), footprint_m);
    albedo = albedo * (1.0 - coverage) + picture * coverage;
  }
  return albedo;
}

}  // namespace

RoomHit intersect_room(const Room& room, const Ray& ray) {
  const cv::Vec3d& o = ray.origin;
  const cv::Vec3d& d = ray.direction;
  RoomHit hit;
  const auto consider = [&hit](double t, Surface surface) {
    if (t > 0.0 && t < hit.t) {
      hit.t = t;
      hit.surface = surface;
    }
  };
  if (d[0] > 0.0) consider((room.right_x_m - o[0]) / d[0], Surface::kRightWall);
  if (d[0] < 0.0) consider((room.left_x_m - o[0]) / d[0], Surface::kLeftWall);
  if (d[1] > 0.0) consider((room.floor_y_m - o[1]) / d[1], Surface::kFloor);
  if (d[1] < 0.0) consider((room.ceiling_y_m - o[1]) / d[1], Surface::kCeiling);
  if (d[2] > 0.0) consider((room.back_z_m - o[2]) / d[2], Surface::kBackWall);
  if (d[2] < 0.0) consider((room.front_z_m - o[2]) / d[2], Surface::kFrontWall);
  hit.point = o + d * hit.t;
  const double height = room.floor_y_m - hit.point[1];
  switch (hit.surface) {
    case Surface::kFloor:
      hit.normal = {0, -1, 0};
      hit.plane_m = {hit.point[0], hit.point[2]};
      break;
    case Surface::kCeiling:
      hit.normal = {0, 1, 0};
      hit.plane_m = {hit.point[0], hit.point[2]};
      break;
    case Surface::kBackWall:
      hit.normal = {0, 0, -1};
      hit.plane_m = {hit.point[0], height};
      break;
    case Surface::kFrontWall:
      hit.normal = {0, 0, 1};
      hit.plane_m = {hit.point[0], height};
      break;
    case Surface::kLeftWall:
      hit.normal = {1, 0, 0};
      hit.plane_m = {hit.point[2], height};
      break;
    case Surface::kRightWall:
      hit.normal = {-1, 0, 0};
      hit.plane_m = {hit.point[2], height};
      break;
  }
  return hit;
}

cv::Vec3d room_albedo(const RoomAppearance& a, const RoomHit& hit, double footprint_m) {
  const cv::Point2d& p = hit.plane_m;
  const std::uint32_t key = a.key + static_cast<std::uint32_t>(hit.surface) * 0x3c6ef372u;
  if (hit.surface == Surface::kFloor) {
    const cv::Vec3d albedo = material_albedo(a.floor, cv::Vec3d(p.x, 0.0, p.y), key, footprint_m);
    const double grout = std::max(filtered_lines(p.x, a.tile_m, a.grout_m, footprint_m),
                                  filtered_lines(p.y, a.tile_m, a.grout_m, footprint_m));
    return albedo * (1.0 - a.grout_darkening * grout);
  }
  if (hit.surface == Surface::kCeiling) return material_albedo(a.ceiling, cv::Vec3d(p.x, p.y, 0.0), key, footprint_m);
  const bool back = hit.surface == Surface::kBackWall || hit.surface == Surface::kFrontWall;
  cv::Vec3d albedo = material_albedo(back ? a.back_wall : a.side_wall, cv::Vec3d(p.x, p.y, 0.0), key, footprint_m);
  const std::vector<WallPicture>* pictures = hit.surface == Surface::kBackWall    ? &a.back_pictures
                                             : hit.surface == Surface::kLeftWall  ? &a.left_pictures
                                             : hit.surface == Surface::kRightWall ? &a.right_pictures
                                                                                  : nullptr;
  if (pictures != nullptr) albedo = with_pictures(albedo, *pictures, p, key, footprint_m);
  const double board = covered(a.skirting_m - p.y, footprint_m);
  return albedo * (1.0 - board) + albedo * (0.45 * board);
}

}  // namespace smc::synth
