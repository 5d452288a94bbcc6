// Smooth ray-castable primitives of the synthetic person and its props (DESIGN section 6, synth/): capsules
// for limbs and neck, ellipsoids for head, torso, pelvis, hands and feet, boxes for props, with analytic
// ray intersection, normals and bounding spheres for culling. All in world metres. Thread-safety: values
// and stateless functions.
#pragma once

#include <opencv2/core.hpp>

#include <cmath>
#include <limits>

namespace smc::synth {

inline constexpr double kNoHit = std::numeric_limits<double>::infinity();

inline cv::Vec3d normalized(const cv::Vec3d& v) {
  const double n = std::sqrt(v.dot(v));
  return n > 0.0 ? v * (1.0 / n) : v;
}

struct Ray {
  cv::Vec3d origin;
  cv::Vec3d direction;  // unit length
};

// A rigid frame: origin and orthonormal axes (the columns of `axes`) in world coordinates. Textures are
// evaluated in a primitive's own frame so that they move with the body.
struct Frame {
  cv::Vec3d origin;
  cv::Matx33d axes = cv::Matx33d::eye();

  cv::Vec3d to_local(const cv::Vec3d& p) const { return axes.t() * (p - origin); }
};

struct Sphere {
  cv::Vec3d centre;
  double radius = 0.0;
};

// Entry distance of the ray into the sphere, or kNoHit; a ray starting inside enters at 0.
double intersect_sphere(const Ray& ray, const Sphere& sphere);

struct Capsule {
  cv::Vec3d a, b;  // segment end points
  double radius = 0.0;
};

struct Ellipsoid {
  cv::Vec3d centre;
  cv::Matx33d axes = cv::Matx33d::eye();  // columns: unit semi-axis directions
  cv::Vec3d semi;                         // semi-axis lengths along the columns of axes
};

// An oriented box (props): centre, axes as columns, half extents along them.
struct Box {
  cv::Vec3d centre;
  cv::Matx33d axes = cv::Matx33d::eye();
  cv::Vec3d half;
};

Sphere bounding_sphere(const Capsule& capsule);
Sphere bounding_sphere(const Ellipsoid& ellipsoid);
Sphere bounding_sphere(const Box& box);

// First intersection distance along the ray (t > 0), or kNoHit.
double intersect_capsule(const Ray& ray, const Capsule& capsule);
double intersect_ellipsoid(const Ray& ray, const Ellipsoid& ellipsoid);
double intersect_box(const Ray& ray, const Box& box);

// Outward unit normals at a surface point.
cv::Vec3d capsule_normal(const Capsule& capsule, const cv::Vec3d& point);
cv::Vec3d ellipsoid_normal(const Ellipsoid& ellipsoid, const cv::Vec3d& point);
cv::Vec3d box_normal(const Box& box, const cv::Vec3d& point);

// The point of the ellipsoid furthest along `direction` (its support point), e.g. the lowest point of a foot.
cv::Vec3d ellipsoid_support_point(const Ellipsoid& ellipsoid, const cv::Vec3d& direction);

}  // namespace smc::synth
