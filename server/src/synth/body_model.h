// The articulated synthetic person (DESIGN sections 3 and 6): anthropometric proportions after Drillis and
// Contini / Winter as fractions of the height H (hip joint 0.53H, knee 0.285H, ankle 0.039H, shoulder joint
// 0.818H, head centre 0.935H, hip joint separation 0.1H, shoulder joint separation 0.21H, upper arm 0.186H,
// forearm 0.146H, hand 0.108H, foot 0.152H), the sagittal joint angles of a pose, and forward kinematics
// that turns a pose into world-space primitives (capsules and ellipsoids, one per body part) and the 13
// joints of the ground truth (head: centre of the head ellipsoid; neck: midpoint of the shoulder joints; waist:
// midpoint of the hip joints; foot: midpoint of the ankle joint and the toe point, 0.4 foot lengths ahead of
// the foot's centre; hand: centre of the hand ellipsoid). The pelvis height is set so that the lowest point
// of the feet touches the floor.
// World frame: the level frame of the left camera (origin at its centre, x right, y down, z forward, floor at
// y = camera height). Thread-safety: values and stateless functions.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/keypoints.h"
#include "synth/primitives.h"

namespace smc::synth {

enum class BodyPart : std::uint8_t {
  kNone = 0,  // background in label images
  kHead,
  kNeck,
  kShoulders,
  kChest,
  kAbdomen,
  kPelvis,
  kThighLeft,
  kThighRight,
  kShankLeft,
  kShankRight,
  kFootLeft,
  kFootRight,
  kUpperArmLeft,
  kUpperArmRight,
  kForearmLeft,
  kForearmRight,
  kHandLeft,
  kHandRight,
};
inline constexpr int kBodyPartCount = 19;        // including kNone
inline constexpr std::uint8_t kPropLabel = 100;  // label of the moving prop of the clutter scenario

constexpr std::uint32_t part_bit(BodyPart part) { return 1u << static_cast<unsigned>(part); }
// The body parts a joint lies in: a joint is visible when the first surface on the ray to it is one of these.
// The trunk parts shared by both sides (shoulder girdle, chest, pelvis) count for a left or right joint only
// on that joint's half (see is_own_surface).
std::uint32_t own_parts(core::Keypoint joint);
// -1 for the person's left joints, +1 for the right ones, 0 for the midline (head, neck, waist).
int side_of(core::Keypoint joint);

struct BodyShape {
  double height_m = 1.75;
  double build = 1.0;  // girth factor: radii and widths scale with it, lengths do not
  // Lengths (metres), from the height.
  double hip_height_m = 0, ankle_height_m = 0, shoulder_height_m = 0, head_centre_height_m = 0;
  double hip_half_width_m = 0, shoulder_half_width_m = 0;
  double thigh_m = 0, shank_m = 0, upper_arm_m = 0, forearm_m = 0, hand_m = 0, foot_m = 0;
  // Girths (metres), from height and build.
  double thigh_radius_m = 0, shank_radius_m = 0, upper_arm_radius_m = 0, forearm_radius_m = 0;
  double neck_radius_m = 0, shoulder_radius_m = 0;
  cv::Vec3d head_semi_m, chest_semi_m, abdomen_semi_m, pelvis_semi_m, hand_semi_m, foot_semi_m;  // lateral, up, fwd

  double leg_length_m() const { return thigh_m + shank_m; }
};

BodyShape make_body_shape(double height_m, double build);
// Height uniform in [1.60, 1.90] m and build in [0.9, 1.15], from the seed.
BodyShape body_shape_from_seed(std::uint64_t seed);

struct LegAngles {
  double thigh_rad = 0.0;       // thigh from the vertical, forward positive (hip flexion)
  double knee_rad = 0.0;        // knee flexion, positive bends the shank backwards
  double foot_pitch_rad = 0.0;  // foot from the horizontal, toes up positive
};

struct ArmAngles {
  double flexion_rad = 0.0;    // shoulder flexion: the upper arm swings forward
  double abduction_rad = 0.0;  // shoulder abduction: the upper arm rises sideways (pi/2 = horizontal)
  double elbow_rad = 0.0;      // elbow flexion
  double frontal_bend = 0.0;   // 0: the forearm bends forward (walking); 1: in the frontal plane (waving)
};

struct BodyAngles {
  LegAngles leg_left, leg_right;
  ArmAngles arm_left, arm_right;
  double pelvis_yaw_rad = 0.0;  // positive turns the left hip forward
  double trunk_yaw_rad = 0.0;   // of the trunk relative to the pelvis
  double trunk_lean_rad = 0.0;  // forward positive

  static BodyAngles standing();
};

struct BodyPrimitive {
  BodyPart part = BodyPart::kNone;
  bool is_capsule = true;
  Capsule capsule;
  Ellipsoid ellipsoid;
  Frame texture_frame;  // the part's own frame: its texture is evaluated there
  Sphere bound;
};

struct PosedBody {
  std::vector<BodyPrimitive> primitives;
  std::array<cv::Vec3d, core::kJointCount> joints{};  // world, DESIGN section 3 definitions
  std::array<cv::Vec3d, 2> ankles{}, toes{};          // [0] left, [1] right
  std::array<cv::Vec3d, 2> foot_contacts{};           // lowest point of each foot
  Sphere bound;                                       // contains every primitive

  const cv::Vec3d& joint(core::Keypoint k) const { return joints.at(static_cast<std::size_t>(core::index_of(k))); }
  const BodyPrimitive& primitive(BodyPart part) const;
};

// Where the body stands: the waist's floor position (x, z) and the heading (unit, horizontal).
struct Placement {
  cv::Point2d position_xz;
  cv::Vec3d forward{0, 0, 1};
  double floor_y_m = 1.2;
};

PosedBody pose_body(const BodyShape& shape, const BodyAngles& angles, const Placement& placement);

// Whether a surface point of a body primitive belongs to the joint: the primitive is one of the joint's own
// parts and, for a shared trunk part and a left or right joint, the point lies on the joint's half.
bool is_own_surface(core::Keypoint joint, const BodyPrimitive& primitive, const cv::Vec3d& point_world);

// The world up vector (y points down).
inline const cv::Vec3d kUp(0.0, -1.0, 0.0);

}  // namespace smc::synth
