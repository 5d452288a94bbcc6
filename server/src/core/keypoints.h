// The named body joints of the product (DESIGN section 3, fixed names) and the extra key points that the
// report's simpler model levels use as bone ends (report 3.4, model levels 1-3), with the bones of each
// model level: 1-5 as the report, 6 adds knees, shoulders and hands to level 5 (report chapter 6, future
// work). Thread-safety: constant data, safe from any thread.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace smc::core {

enum class Keypoint : std::uint8_t {
  // The joints of DESIGN section 3, in the column order of the CSV (section 4).
  kHead,
  kNeck,
  kWaist,
  kHipLeft,
  kHipRight,
  kKneeLeft,
  kKneeRight,
  kFootLeft,
  kFootRight,
  kShoulderLeft,
  kShoulderRight,
  kHandLeft,
  kHandRight,
  // Bone ends of model levels 1-3 that are not anatomical joints.
  kAxisTop,     // upper end of the level 1 bar / level 2 principal-axis bone
  kAxisBottom,  // lower end of the level 1 bar / level 2 principal-axis bone
  kLowerEnd,    // level 3 lower bone end: lowest point combined with the lower-body centre
};

inline constexpr int kJointCount = 13;
inline constexpr int kKeypointCount = 16;
inline constexpr int kMaxModelLevel = 6;
inline constexpr int kReportModelLevel = 5;  // the report's full model (figure 3.9)

inline constexpr std::array<std::string_view, kKeypointCount> kKeypointNames = {
    "head",       "neck",      "waist",       "hip_left",      "hip_right",      "knee_left",
    "knee_right", "foot_left", "foot_right",  "shoulder_left", "shoulder_right", "hand_left",
    "hand_right", "axis_top",  "axis_bottom", "lower_end"};

constexpr int index_of(Keypoint k) { return static_cast<int>(k); }
constexpr bool is_joint(Keypoint k) { return index_of(k) < kJointCount; }
constexpr std::string_view name_of(Keypoint k) { return kKeypointNames[static_cast<std::size_t>(index_of(k))]; }
std::optional<Keypoint> keypoint_from_name(std::string_view name);

// The person's own left/right counterpart of a joint (hip_left <-> hip_right); others map to themselves.
Keypoint mirrored(Keypoint k);

struct Bone {
  Keypoint from;
  Keypoint to;
};

// Bones drawn for each model level 1..6 (report 3.4, figures 3.5-3.9; level 6: each leg hip-knee-foot, each
// arm neck-shoulder-hand). Level 0 (no person) has none.
std::span<const Bone> bones_of_level(int model_level);

// Joints estimated at each model level (the CSV leaves the others empty).
std::span<const Keypoint> keypoints_of_level(int model_level);

}  // namespace smc::core
