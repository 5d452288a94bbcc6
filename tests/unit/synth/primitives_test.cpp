#include "synth/primitives.h"

#include <gtest/gtest.h>

namespace smc::synth {
namespace {

const Ray kForward{{0, 0, 0}, {0, 0, 1}};

TEST(Primitives, SphereEntryDistance) {
  EXPECT_NEAR(intersect_sphere(kForward, {{0, 0, 5}, 1.0}), 4.0, 1e-12);
  EXPECT_EQ(intersect_sphere(kForward, {{0, 3, 5}, 1.0}), kNoHit);
  EXPECT_EQ(intersect_sphere(kForward, {{0, 0, -5}, 1.0}), kNoHit);
  EXPECT_EQ(intersect_sphere(kForward, {{0, 0, 0.5}, 1.0}), 0.0);  // origin inside
}

TEST(Primitives, CapsuleSideAndCaps) {
  const Capsule across{{-1, 0, 5}, {1, 0, 5}, 0.25};
  EXPECT_NEAR(intersect_capsule(kForward, across), 4.75, 1e-9);
  const Capsule along{{0, 0, 5}, {0, 0, 7}, 0.5};  // axis parallel to the ray: the near cap
  EXPECT_NEAR(intersect_capsule(kForward, along), 4.5, 1e-9);
  const Capsule beside{{1, 0, 5}, {3, 0, 5}, 0.25};
  EXPECT_EQ(intersect_capsule(kForward, beside), kNoHit);
  const Capsule end_on{{0.4, 0, 4}, {3, 0, 4}, 0.5};  // hits the rounded end
  EXPECT_NEAR(intersect_capsule(kForward, end_on), 4.0 - 0.3, 1e-9);
  // The camera inside the infinite cylinder of a limb pointing at it, beyond the limb's end.
  const Capsule pointing{{0, 0, 3}, {0, 0, 6}, 0.2};
  EXPECT_NEAR(intersect_capsule({{0.05, 0, 0}, {0, 0, 1}}, pointing), 3.0 - std::sqrt(0.04 - 0.0025), 1e-9);
  const cv::Vec3d n = capsule_normal(across, {0, 0, 4.75});
  EXPECT_NEAR(n[2], -1.0, 1e-12);
}

TEST(Primitives, EllipsoidUsesItsAxesAndSemiAxes) {
  // Semi-axes 0.1 (x), 0.2 (y), 0.5 (z) rotated so that the long axis lies along world x.
  const cv::Matx33d axes(0, 0, 1, 0, 1, 0, -1, 0, 0);
  const Ellipsoid e{{0, 0, 4}, axes, {0.1, 0.2, 0.5}};
  EXPECT_NEAR(intersect_ellipsoid(kForward, e), 3.9, 1e-9);
  EXPECT_NEAR(intersect_ellipsoid({{0.45, 0, 0}, {0, 0, 1}}, e), 4.0 - 0.1 * std::sqrt(1 - 0.81), 1e-9);
  EXPECT_EQ(intersect_ellipsoid({{0.55, 0, 0}, {0, 0, 1}}, e), kNoHit);
  const cv::Vec3d lowest = ellipsoid_support_point(e, {0, 1, 0});
  EXPECT_NEAR(lowest[1], 0.2, 1e-12);
  const cv::Vec3d n = ellipsoid_normal(e, {0, 0, 3.9});
  EXPECT_NEAR(n[2], -1.0, 1e-12);
  EXPECT_NEAR(bounding_sphere(e).radius, 0.5, 1e-12);
}

TEST(Primitives, BoxSlabs) {
  const Box box{{0, 0, 6}, cv::Matx33d::eye(), {0.5, 0.5, 1.0}};
  EXPECT_NEAR(intersect_box(kForward, box), 5.0, 1e-12);
  EXPECT_EQ(intersect_box({{0.6, 0, 0}, {0, 0, 1}}, box), kNoHit);
  const cv::Vec3d n = box_normal(box, {0.1, 0.2, 5.0});
  EXPECT_NEAR(n[2], -1.0, 1e-12);
}

}  // namespace
}  // namespace smc::synth
