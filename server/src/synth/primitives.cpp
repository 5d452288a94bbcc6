#include "synth/primitives.h"

#include <algorithm>

namespace smc::synth {

double intersect_sphere(const Ray& ray, const Sphere& sphere) {
  const cv::Vec3d oc = ray.origin - sphere.centre;
  const double b = oc.dot(ray.direction);
  const double c = oc.dot(oc) - sphere.radius * sphere.radius;
  if (c <= 0.0) return 0.0;
  const double h = b * b - c;
  if (h < 0.0 || b > 0.0) return kNoHit;
  return -b - std::sqrt(h);
}

Sphere bounding_sphere(const Capsule& capsule) {
  const cv::Vec3d half = (capsule.b - capsule.a) * 0.5;
  return {capsule.a + half, std::sqrt(half.dot(half)) + capsule.radius};
}

Sphere bounding_sphere(const Ellipsoid& ellipsoid) {
  return {ellipsoid.centre, std::max({ellipsoid.semi[0], ellipsoid.semi[1], ellipsoid.semi[2]})};
}

Sphere bounding_sphere(const Box& box) { return {box.centre, std::sqrt(box.half.dot(box.half))}; }

double intersect_capsule(const Ray& ray, const Capsule& capsule) {
  // Inigo Quilez's capsule intersection: the infinite cylinder, clipped to the segment, else the end caps.
  const cv::Vec3d ba = capsule.b - capsule.a;
  const cv::Vec3d oa = ray.origin - capsule.a;
  const double baba = ba.dot(ba);
  const double bard = ba.dot(ray.direction);
  const double baoa = ba.dot(oa);
  const double rdoa = ray.direction.dot(oa);
  const double oaoa = oa.dot(oa);
  const double r2 = capsule.radius * capsule.radius;
  const double a = baba - bard * bard;
  const double b = baba * rdoa - baoa * bard;
  const double c = baba * oaoa - baoa * baoa - r2 * baba;
  double y = baoa;  // axial coordinate (times |ba|) that selects the cap to test
  if (a > 1e-12 * baba) {
    const double h = b * b - a * c;
    if (h < 0.0) return kNoHit;
    const double t = (-b - std::sqrt(h)) / a;
    // t <= 0: the origin is inside the infinite cylinder, so the ray can only enter through a cap.
    if (t > 0.0) {
      y = baoa + t * bard;
      if (y > 0.0 && y < baba) return t;
    }
  } else if (bard < 0.0) {
    y = baba + 1.0;  // parallel to the axis, travelling from b towards a
  }
  const cv::Vec3d oc = y <= 0.5 * baba ? oa : cv::Vec3d(ray.origin - capsule.b);
  const double bc = ray.direction.dot(oc);
  const double cc = oc.dot(oc) - r2;
  const double hc = bc * bc - cc;
  if (hc <= 0.0) return kNoHit;
  const double t = -bc - std::sqrt(hc);
  return t > 0.0 ? t : kNoHit;
}

double intersect_ellipsoid(const Ray& ray, const Ellipsoid& ellipsoid) {
  const cv::Vec3d o = ellipsoid.axes.t() * (ray.origin - ellipsoid.centre);
  const cv::Vec3d d = ellipsoid.axes.t() * ray.direction;
  const cv::Vec3d os(o[0] / ellipsoid.semi[0], o[1] / ellipsoid.semi[1], o[2] / ellipsoid.semi[2]);
  const cv::Vec3d ds(d[0] / ellipsoid.semi[0], d[1] / ellipsoid.semi[1], d[2] / ellipsoid.semi[2]);
  const double a = ds.dot(ds);
  const double b = os.dot(ds);
  const double c = os.dot(os) - 1.0;
  const double h = b * b - a * c;
  if (h < 0.0) return kNoHit;
  const double t = (-b - std::sqrt(h)) / a;
  return t > 0.0 ? t : kNoHit;
}

double intersect_box(const Ray& ray, const Box& box) {
  const cv::Vec3d o = box.axes.t() * (ray.origin - box.centre);
  const cv::Vec3d d = box.axes.t() * ray.direction;
  double t_near = -kNoHit, t_far = kNoHit;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (std::abs(o[i]) > box.half[i]) return kNoHit;
      continue;
    }
    double t0 = (-box.half[i] - o[i]) / d[i];
    double t1 = (box.half[i] - o[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
    if (t_near > t_far) return kNoHit;
  }
  return t_near > 0.0 ? t_near : kNoHit;
}

cv::Vec3d capsule_normal(const Capsule& capsule, const cv::Vec3d& point) {
  const cv::Vec3d ba = capsule.b - capsule.a;
  const double h = std::clamp((point - capsule.a).dot(ba) / ba.dot(ba), 0.0, 1.0);
  return normalized(point - (capsule.a + ba * h));
}

cv::Vec3d ellipsoid_normal(const Ellipsoid& ellipsoid, const cv::Vec3d& point) {
  const cv::Vec3d local = ellipsoid.axes.t() * (point - ellipsoid.centre);
  const cv::Vec3d gradient(local[0] / (ellipsoid.semi[0] * ellipsoid.semi[0]),
                           local[1] / (ellipsoid.semi[1] * ellipsoid.semi[1]),
                           local[2] / (ellipsoid.semi[2] * ellipsoid.semi[2]));
  return normalized(ellipsoid.axes * gradient);
}

cv::Vec3d box_normal(const Box& box, const cv::Vec3d& point) {
  const cv::Vec3d local = box.axes.t() * (point - box.centre);
  int best = 0;
  double best_ratio = -1.0;
  for (int i = 0; i < 3; ++i) {
    const double ratio = std::abs(local[i]) / box.half[i];
    if (ratio > best_ratio) {
      best_ratio = ratio;
      best = i;
    }
  }
  cv::Vec3d n(0, 0, 0);
  n[best] = local[best] >= 0.0 ? 1.0 : -1.0;
  return box.axes * n;
}

cv::Vec3d ellipsoid_support_point(const Ellipsoid& ellipsoid, const cv::Vec3d& direction) {
  // Maximise direction . (c + A S s) over unit s: s is along S A^T direction.
  const cv::Vec3d local = ellipsoid.axes.t() * direction;
  const cv::Vec3d scaled(local[0] * ellipsoid.semi[0], local[1] * ellipsoid.semi[1], local[2] * ellipsoid.semi[2]);
  const cv::Vec3d s = normalized(scaled);
  const cv::Vec3d point_local(s[0] * ellipsoid.semi[0], s[1] * ellipsoid.semi[1], s[2] * ellipsoid.semi[2]);
  return ellipsoid.centre + ellipsoid.axes * point_local;
}

}  // namespace smc::synth
