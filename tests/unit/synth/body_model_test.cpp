#include "synth/body_model.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace smc::synth {
namespace {

using K = core::Keypoint;

constexpr double kFloorY = 1.2;

PosedBody standing_body(const BodyShape& shape, cv::Vec3d forward = {0, 0, 1}) {
  return pose_body(shape, BodyAngles::standing(), {{0.5, 3.0}, forward, kFloorY});
}

double height_above_floor(const cv::Vec3d& p) { return kFloorY - p[1]; }

TEST(BodyModel, HeightAndBuildComeFromTheSeedWithinRange) {
  double lowest = 10, highest = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const BodyShape s = body_shape_from_seed(seed);
    EXPECT_GE(s.height_m, 1.60);
    EXPECT_LE(s.height_m, 1.90);
    EXPECT_GE(s.build, 0.90);
    EXPECT_LE(s.build, 1.15);
    lowest = std::min(lowest, s.height_m);
    highest = std::max(highest, s.height_m);
  }
  EXPECT_GT(highest - lowest, 0.15);  // the seed really varies it
  EXPECT_EQ(body_shape_from_seed(7).height_m, body_shape_from_seed(7).height_m);
}

TEST(BodyModel, StandingJointsFollowTheAnthropometricRatios) {
  const BodyShape s = make_body_shape(1.80, 1.0);
  const PosedBody body = standing_body(s);
  const double h = s.height_m;
  EXPECT_NEAR(height_above_floor(body.joint(K::kHead)), 0.935 * h, 0.01 * h);
  EXPECT_NEAR(height_above_floor(body.joint(K::kNeck)), 0.818 * h, 0.01 * h);
  EXPECT_NEAR(height_above_floor(body.joint(K::kHipLeft)), 0.530 * h, 0.01 * h);
  EXPECT_NEAR(height_above_floor(body.joint(K::kKneeRight)), 0.285 * h, 0.01 * h);
  EXPECT_NEAR(height_above_floor(body.ankles[0]), 0.039 * h, 0.005 * h);
  const cv::Vec3d hips = body.joint(K::kHipRight) - body.joint(K::kHipLeft);
  EXPECT_NEAR(cv::norm(hips), 0.10 * h, 1e-9);
  const cv::Vec3d shoulders = body.joint(K::kShoulderRight) - body.joint(K::kShoulderLeft);
  EXPECT_NEAR(cv::norm(shoulders), 0.21 * h, 1e-9);
  // The head's top is at the full height.
  const Ellipsoid& head = body.primitive(BodyPart::kHead).ellipsoid;
  EXPECT_NEAR(height_above_floor(ellipsoid_support_point(head, kUp)), h, 0.01 * h);
  EXPECT_NEAR(s.upper_arm_m, 0.186 * h, 1e-12);
  EXPECT_NEAR(s.forearm_m, 0.146 * h, 1e-12);
  EXPECT_NEAR(s.hand_m, 0.108 * h, 1e-12);
  EXPECT_NEAR(s.foot_m, 0.152 * h, 1e-12);
}

TEST(BodyModel, JointDefinitionsOfDesignSection3) {
  const PosedBody body = standing_body(make_body_shape(1.7, 1.05));
  const cv::Vec3d neck = (body.joint(K::kShoulderLeft) + body.joint(K::kShoulderRight)) * 0.5;
  EXPECT_LT(cv::norm(body.joint(K::kNeck) - neck), 1e-9);
  const cv::Vec3d waist = (body.joint(K::kHipLeft) + body.joint(K::kHipRight)) * 0.5;
  EXPECT_LT(cv::norm(body.joint(K::kWaist) - waist), 1e-9);
  EXPECT_LT(cv::norm(body.joint(K::kFootLeft) - (body.ankles[0] + body.toes[0]) * 0.5), 1e-9);
  EXPECT_LT(cv::norm(body.joint(K::kHandRight) - body.primitive(BodyPart::kHandRight).ellipsoid.centre), 1e-9);
  EXPECT_LT(cv::norm(body.joint(K::kHead) - body.primitive(BodyPart::kHead).ellipsoid.centre), 1e-9);
}

TEST(BodyModel, LeftAndRightAreThePersonsOwn) {
  const BodyShape s = make_body_shape(1.75, 1.0);
  // Facing +x (walking left to right across the view) the right side faces the camera (smaller z).
  const PosedBody crossing = standing_body(s, {1, 0, 0});
  EXPECT_LT(crossing.joint(K::kHipRight)[2], crossing.joint(K::kHipLeft)[2]);
  EXPECT_LT(crossing.joint(K::kHandRight)[2], crossing.joint(K::kHandLeft)[2]);
  // Facing the camera (-z) the person's right is on the camera's left (smaller x).
  const PosedBody facing = standing_body(s, {0, 0, -1});
  EXPECT_LT(facing.joint(K::kShoulderRight)[0], facing.joint(K::kShoulderLeft)[0]);
  EXPECT_LT(facing.joint(K::kFootRight)[0], facing.joint(K::kFootLeft)[0]);
}

TEST(BodyModel, LowestFootPointTouchesTheFloor) {
  const BodyShape s = make_body_shape(1.65, 0.95);
  BodyAngles a = BodyAngles::standing();
  a.leg_left = {0.4, 0.3, 0.2};  // a lifted, bent leg
  const PosedBody body = pose_body(s, a, {{0, 3}, {0, 0, 1}, kFloorY});
  const double lowest = std::max(body.foot_contacts[0][1], body.foot_contacts[1][1]);
  EXPECT_NEAR(lowest, kFloorY, 1e-9);
  for (const BodyPrimitive& p : body.primitives) {
    if (!p.is_capsule) {
      EXPECT_LE(ellipsoid_support_point(p.ellipsoid, -kUp)[1], kFloorY + 1e-9);
    }
  }
}

TEST(BodyModel, EveryPartHasAPrimitiveInsideTheBoundingSphere) {
  const PosedBody body = standing_body(make_body_shape(1.9, 1.15));
  EXPECT_EQ(body.primitives.size(), static_cast<std::size_t>(kBodyPartCount - 1));
  for (int part = 1; part < kBodyPartCount; ++part) {
    const BodyPrimitive& p = body.primitive(static_cast<BodyPart>(part));
    EXPECT_LE(cv::norm(p.bound.centre - body.bound.centre) + p.bound.radius, body.bound.radius + 1e-9);
  }
}

TEST(BodyModel, OwnSurfaceOfSharedTrunkPartsIsTheJointsHalf) {
  const PosedBody body = standing_body(make_body_shape(1.75, 1.0));
  const BodyPrimitive& pelvis = body.primitive(BodyPart::kPelvis);
  const cv::Vec3d left_side = body.joint(K::kHipLeft), right_side = body.joint(K::kHipRight);
  EXPECT_TRUE(is_own_surface(K::kHipLeft, pelvis, left_side));
  EXPECT_FALSE(is_own_surface(K::kHipLeft, pelvis, right_side));
  EXPECT_TRUE(is_own_surface(K::kWaist, pelvis, right_side));
  EXPECT_FALSE(is_own_surface(K::kHead, pelvis, right_side));
  const BodyPrimitive& girdle = body.primitive(BodyPart::kShoulders);
  EXPECT_TRUE(is_own_surface(K::kShoulderRight, girdle, body.joint(K::kShoulderRight)));
  EXPECT_FALSE(is_own_surface(K::kShoulderRight, girdle, body.joint(K::kShoulderLeft)));
}

}  // namespace
}  // namespace smc::synth
