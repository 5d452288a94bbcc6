#include "core/keypoints.h"

namespace smc::core {
namespace {

using K = Keypoint;

constexpr std::array<Bone, 1> kLevel1Bones = {{{K::kAxisTop, K::kAxisBottom}}};
constexpr std::array<Bone, 1> kLevel2Bones = {{{K::kAxisTop, K::kAxisBottom}}};
constexpr std::array<Bone, 3> kLevel3Bones = {{{K::kWaist, K::kNeck}, {K::kNeck, K::kHead}, {K::kWaist, K::kLowerEnd}}};
constexpr std::array<Bone, 4> kLevel4Bones = {
    {{K::kWaist, K::kNeck}, {K::kNeck, K::kHead}, {K::kWaist, K::kFootLeft}, {K::kWaist, K::kFootRight}}};
constexpr std::array<Bone, 6> kLevel5Bones = {{{K::kWaist, K::kNeck},
                                               {K::kNeck, K::kHead},
                                               {K::kWaist, K::kHipLeft},
                                               {K::kWaist, K::kHipRight},
                                               {K::kHipLeft, K::kFootLeft},
                                               {K::kHipRight, K::kFootRight}}};

constexpr std::array<Bone, 12> kLevel6Bones = {{{K::kWaist, K::kNeck},
                                                {K::kNeck, K::kHead},
                                                {K::kWaist, K::kHipLeft},
                                                {K::kWaist, K::kHipRight},
                                                {K::kHipLeft, K::kKneeLeft},
                                                {K::kKneeLeft, K::kFootLeft},
                                                {K::kHipRight, K::kKneeRight},
                                                {K::kKneeRight, K::kFootRight},
                                                {K::kNeck, K::kShoulderLeft},
                                                {K::kNeck, K::kShoulderRight},
                                                {K::kShoulderLeft, K::kHandLeft},
                                                {K::kShoulderRight, K::kHandRight}}};

constexpr std::array<K, 3> kLevel1Points = {K::kWaist, K::kAxisTop, K::kAxisBottom};
constexpr std::array<K, 3> kLevel2Points = {K::kWaist, K::kAxisTop, K::kAxisBottom};
constexpr std::array<K, 4> kLevel3Points = {K::kHead, K::kNeck, K::kWaist, K::kLowerEnd};
constexpr std::array<K, 5> kLevel4Points = {K::kHead, K::kNeck, K::kWaist, K::kFootLeft, K::kFootRight};
constexpr std::array<K, 7> kLevel5Points = {K::kHead,     K::kNeck,     K::kWaist,    K::kHipLeft,
                                            K::kHipRight, K::kFootLeft, K::kFootRight};
constexpr std::array<K, 13> kLevel6Points = {
    K::kHead,     K::kNeck,      K::kWaist,        K::kHipLeft,       K::kHipRight, K::kKneeLeft, K::kKneeRight,
    K::kFootLeft, K::kFootRight, K::kShoulderLeft, K::kShoulderRight, K::kHandLeft, K::kHandRight};

}  // namespace

std::optional<Keypoint> keypoint_from_name(std::string_view name) {
  for (int i = 0; i < kKeypointCount; ++i) {
    if (kKeypointNames[static_cast<std::size_t>(i)] == name) return static_cast<Keypoint>(i);
  }
  return std::nullopt;
}

Keypoint mirrored(Keypoint k) {
  switch (k) {
    case K::kHipLeft:
      return K::kHipRight;
    case K::kHipRight:
      return K::kHipLeft;
    case K::kKneeLeft:
      return K::kKneeRight;
    case K::kKneeRight:
      return K::kKneeLeft;
    case K::kFootLeft:
      return K::kFootRight;
    case K::kFootRight:
      return K::kFootLeft;
    case K::kShoulderLeft:
      return K::kShoulderRight;
    case K::kShoulderRight:
      return K::kShoulderLeft;
    case K::kHandLeft:
      return K::kHandRight;
    case K::kHandRight:
      return K::kHandLeft;
    default:
      return k;
  }
}

std::span<const Bone> bones_of_level(int model_level) {
  switch (model_level) {
    case 1:
      return kLevel1Bones;
    case 2:
      return kLevel2Bones;
    case 3:
      return kLevel3Bones;
    case 4:
      return kLevel4Bones;
    case 5:
      return kLevel5Bones;
    case 6:
      return kLevel6Bones;
    default:
      return {};
  }
}

std::span<const Keypoint> keypoints_of_level(int model_level) {
  switch (model_level) {
    case 1:
      return kLevel1Points;
    case 2:
      return kLevel2Points;
    case 3:
      return kLevel3Points;
    case 4:
      return kLevel4Points;
    case 5:
      return kLevel5Points;
    case 6:
      return kLevel6Points;
    default:
      return {};
  }
}

}  // namespace smc::core
