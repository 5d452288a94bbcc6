#include "synth/body_model.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "synth/noise.h"

namespace smc::synth {
namespace {

using K = core::Keypoint;
using P = BodyPart;

// Columns a, b, c as a rotation matrix.
cv::Matx33d from_columns(const cv::Vec3d& a, const cv::Vec3d& b, const cv::Vec3d& c) {
  return {a[0], b[0], c[0], a[1], b[1], c[1], a[2], b[2], c[2]};
}

BodyPrimitive make_capsule(P part, const cv::Vec3d& a, const cv::Vec3d& b, double radius, const cv::Vec3d& side) {
  BodyPrimitive p;
  p.part = part;
  p.is_capsule = true;
  p.capsule = {a, b, radius};
  const cv::Vec3d axis = normalized(b - a);
  // The texture frame follows the limb: its axis, and a side vector orthogonalised against it.
  const cv::Vec3d x = normalized(side - axis * side.dot(axis));
  p.texture_frame = {a, from_columns(x, axis.cross(x), axis)};
  p.bound = bounding_sphere(p.capsule);
  return p;
}

BodyPrimitive make_ellipsoid(P part, const cv::Vec3d& centre, const cv::Matx33d& axes, const cv::Vec3d& semi) {
  BodyPrimitive p;
  p.part = part;
  p.is_capsule = false;
  p.ellipsoid = {centre, axes, semi};
  p.texture_frame = {centre, axes};
  p.bound = bounding_sphere(p.ellipsoid);
  return p;
}

struct LegResult {
  cv::Vec3d knee, ankle, toe, foot_centre, shank_dir, thigh_dir, foot_dir, foot_up;
};

LegResult solve_leg(const BodyShape& s, const LegAngles& a, const cv::Vec3d& hip, const cv::Vec3d& f,
                    const cv::Vec3d& u) {
  LegResult leg;
  leg.thigh_dir = -u * std::cos(a.thigh_rad) + f * std::sin(a.thigh_rad);
  leg.knee = hip + leg.thigh_dir * s.thigh_m;
  const double shank_angle = a.thigh_rad - a.knee_rad;
  leg.shank_dir = -u * std::cos(shank_angle) + f * std::sin(shank_angle);
  leg.ankle = leg.knee + leg.shank_dir * s.shank_m;
  leg.foot_dir = f * std::cos(a.foot_pitch_rad) + u * std::sin(a.foot_pitch_rad);
  leg.foot_up = u * std::cos(a.foot_pitch_rad) - f * std::sin(a.foot_pitch_rad);
  // The ankle sits a quarter of the foot length in front of the heel, ankle_height above the sole.
  leg.foot_centre = leg.ankle + leg.foot_dir * (0.25 * s.foot_m) - leg.foot_up * (s.ankle_height_m - s.foot_semi_m[1]);
  leg.toe = leg.foot_centre + leg.foot_dir * (0.4 * s.foot_m);
  return leg;
}

struct ArmResult {
  cv::Vec3d elbow, wrist, hand_centre, upper_dir, fore_dir, fore_side, hinge;
};

ArmResult solve_arm(const BodyShape& s, const ArmAngles& a, const cv::Vec3d& shoulder, double side, const cv::Vec3d& f,
                    const cv::Vec3d& u, const cv::Vec3d& r) {
  const double cb = std::cos(a.abduction_rad), sb = std::sin(a.abduction_rad);
  const double ct = std::cos(a.flexion_rad), st = std::sin(a.flexion_rad);
  ArmResult arm;
  arm.upper_dir = -u * (cb * ct) + f * (cb * st) + r * (side * sb);
  const cv::Vec3d bend_sagittal = normalized(f - arm.upper_dir * f.dot(arm.upper_dir));
  const cv::Vec3d bend_frontal = normalized(u * (sb * ct) - f * (sb * st) + r * (side * cb));
  cv::Vec3d bend = bend_sagittal * (1.0 - a.frontal_bend) + bend_frontal * a.frontal_bend;
  bend = normalized(bend - arm.upper_dir * bend.dot(arm.upper_dir));
  const double ce = std::cos(a.elbow_rad), se = std::sin(a.elbow_rad);
  arm.fore_dir = arm.upper_dir * ce + bend * se;
  arm.fore_side = -arm.upper_dir * se + bend * ce;
  arm.hinge = normalized(arm.upper_dir.cross(bend));
  arm.elbow = shoulder + arm.upper_dir * s.upper_arm_m;
  arm.wrist = arm.elbow + arm.fore_dir * s.forearm_m;
  arm.hand_centre = arm.wrist + arm.fore_dir * (0.45 * s.hand_m);
  return arm;
}

void translate(PosedBody& body, const cv::Vec3d& offset) {
  for (BodyPrimitive& p : body.primitives) {
    p.capsule.a += offset;
    p.capsule.b += offset;
    p.ellipsoid.centre += offset;
    p.texture_frame.origin += offset;
    p.bound.centre += offset;
  }
  for (cv::Vec3d& j : body.joints) j += offset;
  for (auto* points : {&body.ankles, &body.toes, &body.foot_contacts}) {
    for (cv::Vec3d& point : *points) point += offset;
  }
  body.bound.centre += offset;
}

}  // namespace

std::uint32_t own_parts(core::Keypoint joint) {
  switch (joint) {
    case K::kHead:
      return part_bit(P::kHead);
    case K::kNeck:
      return part_bit(P::kNeck) | part_bit(P::kShoulders) | part_bit(P::kChest);
    case K::kWaist:
      return part_bit(P::kPelvis) | part_bit(P::kAbdomen) | part_bit(P::kThighLeft) | part_bit(P::kThighRight);
    case K::kHipLeft:
      return part_bit(P::kPelvis) | part_bit(P::kThighLeft);
    case K::kHipRight:
      return part_bit(P::kPelvis) | part_bit(P::kThighRight);
    case K::kKneeLeft:
      return part_bit(P::kThighLeft) | part_bit(P::kShankLeft);
    case K::kKneeRight:
      return part_bit(P::kThighRight) | part_bit(P::kShankRight);
    case K::kFootLeft:
      return part_bit(P::kFootLeft) | part_bit(P::kShankLeft);
    case K::kFootRight:
      return part_bit(P::kFootRight) | part_bit(P::kShankRight);
    case K::kShoulderLeft:
      return part_bit(P::kShoulders) | part_bit(P::kChest) | part_bit(P::kUpperArmLeft);
    case K::kShoulderRight:
      return part_bit(P::kShoulders) | part_bit(P::kChest) | part_bit(P::kUpperArmRight);
    case K::kHandLeft:
      return part_bit(P::kHandLeft) | part_bit(P::kForearmLeft);
    case K::kHandRight:
      return part_bit(P::kHandRight) | part_bit(P::kForearmRight);
    default:
      return 0u;
  }
}

int side_of(core::Keypoint joint) {
  switch (joint) {
    case K::kHipLeft:
    case K::kKneeLeft:
    case K::kFootLeft:
    case K::kShoulderLeft:
    case K::kHandLeft:
      return -1;
    case K::kHipRight:
    case K::kKneeRight:
    case K::kFootRight:
    case K::kShoulderRight:
    case K::kHandRight:
      return 1;
    default:
      return 0;
  }
}

bool is_own_surface(core::Keypoint joint, const BodyPrimitive& primitive, const cv::Vec3d& point_world) {
  if ((own_parts(joint) & part_bit(primitive.part)) == 0u) return false;
  const int side = side_of(joint);
  const bool shared = primitive.part == P::kShoulders || primitive.part == P::kChest || primitive.part == P::kPelvis ||
                      primitive.part == P::kAbdomen;
  if (side == 0 || !shared) return true;
  const cv::Vec3d local = primitive.texture_frame.to_local(point_world);
  // The shoulder girdle runs from the left to the right shoulder along its z axis; the trunk ellipsoids have
  // the person's right as their x axis.
  double right_of_midline_m = local[0];
  if (primitive.is_capsule) {
    const cv::Vec3d span = primitive.capsule.b - primitive.capsule.a;
    right_of_midline_m = local[2] - 0.5 * std::sqrt(span.dot(span));
  }
  return side * right_of_midline_m >= 0.0;
}

BodyShape make_body_shape(double height_m, double build) {
  SMC_CHECK(height_m > 0.5 && height_m < 2.5 && build > 0.5 && build < 2.0, height_m << " " << build);
  const double h = height_m, b = build, head_b = std::pow(build, 0.3);
  BodyShape s;
  s.height_m = h;
  s.build = b;
  s.hip_height_m = 0.530 * h;
  s.ankle_height_m = 0.039 * h;
  s.shoulder_height_m = 0.818 * h;
  s.head_centre_height_m = 0.935 * h;
  s.hip_half_width_m = 0.050 * h;
  s.shoulder_half_width_m = 0.105 * h;
  s.thigh_m = (0.530 - 0.285) * h;
  s.shank_m = (0.285 - 0.039) * h;
  s.upper_arm_m = 0.186 * h;
  s.forearm_m = 0.146 * h;
  s.hand_m = 0.108 * h;
  s.foot_m = 0.152 * h;
  s.thigh_radius_m = 0.046 * h * b;
  s.shank_radius_m = 0.031 * h * b;
  s.upper_arm_radius_m = 0.026 * h * b;
  s.forearm_radius_m = 0.021 * h * b;
  s.neck_radius_m = 0.029 * h * b;
  s.shoulder_radius_m = 0.040 * h * b;
  s.head_semi_m = cv::Vec3d(0.044 * head_b, 0.065, 0.056 * head_b) * h;
  s.chest_semi_m = cv::Vec3d(0.088 * b, 0.105, 0.062 * b) * h;
  s.abdomen_semi_m = cv::Vec3d(0.080 * b, 0.085, 0.056 * b) * h;
  s.pelvis_semi_m = cv::Vec3d(0.096 * b, 0.065, 0.062 * b) * h;
  s.hand_semi_m = cv::Vec3d(0.026 * b, 0.012 * b, 0.052) * h;  // width, thickness, length
  s.foot_semi_m = cv::Vec3d(0.029 * b, 0.022, 0.076) * h;      // lateral, up, forward
  return s;
}

BodyShape body_shape_from_seed(std::uint64_t seed) {
  const double height_m = uniform_in(hash_of(seed, 0x4845494748ULL), 1.60, 1.90);
  const double build = uniform_in(hash_of(seed, 0x4255494c44ULL), 0.90, 1.15);
  return make_body_shape(height_m, build);
}

BodyAngles BodyAngles::standing() {
  BodyAngles a;
  a.leg_left = a.leg_right = {0.0, 0.05, 0.0};
  a.arm_left = a.arm_right = {0.0, 0.14, 0.2, 0.0};
  return a;
}

const BodyPrimitive& PosedBody::primitive(BodyPart part) const {
  for (const BodyPrimitive& p : primitives) {
    if (p.part == part) return p;
  }
  SMC_CHECK(false, "no primitive for part " << static_cast<int>(part));
  return primitives.front();
}

PosedBody pose_body(const BodyShape& s, const BodyAngles& a, const Placement& placement) {
  const double h = s.height_m;
  const cv::Vec3d u = kUp;
  const cv::Vec3d f = normalized(cv::Vec3d(placement.forward[0], 0.0, placement.forward[2]));
  const cv::Vec3d r = f.cross(u);  // the person's right
  // Pelvis and trunk frames: yaw about the vertical, then the trunk's forward lean.
  const double cp = std::cos(a.pelvis_yaw_rad), sp = std::sin(a.pelvis_yaw_rad);
  const cv::Vec3d f_pelvis = f * cp + r * sp, r_pelvis = r * cp - f * sp;
  const double trunk_yaw = a.pelvis_yaw_rad + a.trunk_yaw_rad;
  const cv::Vec3d f_yaw = f * std::cos(trunk_yaw) + r * std::sin(trunk_yaw);
  const cv::Vec3d r_trunk = r * std::cos(trunk_yaw) - f * std::sin(trunk_yaw);
  const cv::Vec3d u_trunk = u * std::cos(a.trunk_lean_rad) + f_yaw * std::sin(a.trunk_lean_rad);
  const cv::Vec3d f_trunk = f_yaw * std::cos(a.trunk_lean_rad) - u * std::sin(a.trunk_lean_rad);

  // Everything is built with the waist at height 0 and lowered onto the floor at the end.
  const cv::Vec3d waist(placement.position_xz.x, 0.0, placement.position_xz.y);
  const cv::Vec3d hip_left = waist - r_pelvis * s.hip_half_width_m;
  const cv::Vec3d hip_right = waist + r_pelvis * s.hip_half_width_m;
  const LegResult leg_left = solve_leg(s, a.leg_left, hip_left, f, u);
  const LegResult leg_right = solve_leg(s, a.leg_right, hip_right, f, u);

  const cv::Vec3d shoulder_base = waist + u_trunk * (s.shoulder_height_m - s.hip_height_m);
  const cv::Vec3d shoulder_left = shoulder_base - r_trunk * s.shoulder_half_width_m;
  const cv::Vec3d shoulder_right = shoulder_base + r_trunk * s.shoulder_half_width_m;
  const ArmResult arm_left = solve_arm(s, a.arm_left, shoulder_left, -1.0, f_trunk, u_trunk, r_trunk);
  const ArmResult arm_right = solve_arm(s, a.arm_right, shoulder_right, 1.0, f_trunk, u_trunk, r_trunk);
  const cv::Vec3d head_centre = waist + u_trunk * (s.head_centre_height_m - s.hip_height_m) + f_trunk * (0.012 * h);

  const cv::Matx33d trunk_axes = from_columns(r_trunk, u_trunk, f_trunk);
  const cv::Matx33d pelvis_axes = from_columns(r_pelvis, u, f_pelvis);
  PosedBody body;
  body.primitives.reserve(kBodyPartCount - 1);
  body.primitives.push_back(make_ellipsoid(P::kHead, head_centre, trunk_axes, s.head_semi_m));
  body.primitives.push_back(
      make_capsule(P::kNeck, shoulder_base, shoulder_base + u_trunk * (0.06 * h), s.neck_radius_m, r_trunk));
  body.primitives.push_back(make_capsule(P::kShoulders, shoulder_left, shoulder_right, s.shoulder_radius_m, u_trunk));
  body.primitives.push_back(
      make_ellipsoid(P::kChest, waist + u_trunk * (0.20 * h) + f_trunk * (0.005 * h), trunk_axes, s.chest_semi_m));
  body.primitives.push_back(make_ellipsoid(P::kAbdomen, waist + u_trunk * (0.10 * h), trunk_axes, s.abdomen_semi_m));
  body.primitives.push_back(make_ellipsoid(P::kPelvis, waist + u * (0.02 * h), pelvis_axes, s.pelvis_semi_m));
  const std::array<const LegResult*, 2> legs = {&leg_left, &leg_right};
  const std::array<cv::Vec3d, 2> hips = {hip_left, hip_right};
  for (int side = 0; side < 2; ++side) {
    const LegResult& leg = *legs[static_cast<std::size_t>(side)];
    const auto offset = static_cast<std::uint8_t>(side);
    body.primitives.push_back(make_capsule(static_cast<P>(static_cast<std::uint8_t>(P::kThighLeft) + offset),
                                           hips[static_cast<std::size_t>(side)], leg.knee, s.thigh_radius_m, r));
    body.primitives.push_back(make_capsule(static_cast<P>(static_cast<std::uint8_t>(P::kShankLeft) + offset), leg.knee,
                                           leg.ankle, s.shank_radius_m, r));
    body.primitives.push_back(make_ellipsoid(static_cast<P>(static_cast<std::uint8_t>(P::kFootLeft) + offset),
                                             leg.foot_centre, from_columns(r, leg.foot_up, leg.foot_dir),
                                             s.foot_semi_m));
  }
  const std::array<const ArmResult*, 2> arms = {&arm_left, &arm_right};
  const std::array<cv::Vec3d, 2> shoulders = {shoulder_left, shoulder_right};
  for (int side = 0; side < 2; ++side) {
    const ArmResult& arm = *arms[static_cast<std::size_t>(side)];
    const auto offset = static_cast<std::uint8_t>(side);
    body.primitives.push_back(make_capsule(static_cast<P>(static_cast<std::uint8_t>(P::kUpperArmLeft) + offset),
                                           shoulders[static_cast<std::size_t>(side)], arm.elbow, s.upper_arm_radius_m,
                                           arm.hinge));
    body.primitives.push_back(make_capsule(static_cast<P>(static_cast<std::uint8_t>(P::kForearmLeft) + offset),
                                           arm.elbow, arm.wrist, s.forearm_radius_m, arm.hinge));
    body.primitives.push_back(make_ellipsoid(static_cast<P>(static_cast<std::uint8_t>(P::kHandLeft) + offset),
                                             arm.hand_centre, from_columns(arm.fore_side, arm.hinge, arm.fore_dir),
                                             s.hand_semi_m));
  }

  auto set_joint = [&body](K k, const cv::Vec3d& p) { body.joints[static_cast<std::size_t>(core::index_of(k))] = p; };
  set_joint(K::kHead, head_centre);
  set_joint(K::kNeck, shoulder_base);
  set_joint(K::kWaist, waist);
  set_joint(K::kHipLeft, hip_left);
  set_joint(K::kHipRight, hip_right);
  set_joint(K::kKneeLeft, leg_left.knee);
  set_joint(K::kKneeRight, leg_right.knee);
  set_joint(K::kFootLeft, (leg_left.ankle + leg_left.toe) * 0.5);
  set_joint(K::kFootRight, (leg_right.ankle + leg_right.toe) * 0.5);
  set_joint(K::kShoulderLeft, shoulder_left);
  set_joint(K::kShoulderRight, shoulder_right);
  set_joint(K::kHandLeft, arm_left.hand_centre);
  set_joint(K::kHandRight, arm_right.hand_centre);
  body.ankles = {leg_left.ankle, leg_right.ankle};
  body.toes = {leg_left.toe, leg_right.toe};
  const cv::Vec3d down = -u;
  body.foot_contacts = {ellipsoid_support_point(body.primitive(P::kFootLeft).ellipsoid, down),
                        ellipsoid_support_point(body.primitive(P::kFootRight).ellipsoid, down)};

  double radius = 0.0;
  for (const BodyPrimitive& p : body.primitives) {
    const cv::Vec3d d = p.bound.centre - waist;
    radius = std::max(radius, std::sqrt(d.dot(d)) + p.bound.radius);
  }
  body.bound = {waist, radius};
  // Lower the body until its lowest foot point touches the floor (y grows downwards).
  const double lowest_y = std::max(body.foot_contacts[0][1], body.foot_contacts[1][1]);
  translate(body, cv::Vec3d(0.0, placement.floor_y_m - lowest_y, 0.0));
  return body;
}

}  // namespace smc::synth
