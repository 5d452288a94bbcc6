#include "core/keypoints.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/direction.h"

namespace smc::core {
namespace {

TEST(Keypoints, NamesRoundTrip) {
  for (int i = 0; i < kKeypointCount; ++i) {
    const auto k = static_cast<Keypoint>(i);
    ASSERT_EQ(keypoint_from_name(name_of(k)), k) << name_of(k);
  }
  EXPECT_FALSE(keypoint_from_name("elbow").has_value());
}

TEST(Keypoints, JointsComeFirstInDesignOrder) {
  EXPECT_EQ(name_of(Keypoint::kHead), "head");
  EXPECT_EQ(name_of(Keypoint::kHandRight), "hand_right");
  EXPECT_TRUE(is_joint(Keypoint::kHandRight));
  EXPECT_FALSE(is_joint(Keypoint::kAxisTop));
}

TEST(Keypoints, MirroredSwapsSidesOnly) {
  EXPECT_EQ(mirrored(Keypoint::kFootLeft), Keypoint::kFootRight);
  EXPECT_EQ(mirrored(Keypoint::kHipRight), Keypoint::kHipLeft);
  EXPECT_EQ(mirrored(Keypoint::kHead), Keypoint::kHead);
}

TEST(Keypoints, LevelFiveHasFiveBonesOfTheReportPlusTheNeckSplit) {
  // Report 3.4: the centre of mass joins the head and each hip; each hip joins its foot. The waist-head bone
  // is drawn through the neck, so it is two segments.
  EXPECT_EQ(bones_of_level(5).size(), 6u);
  EXPECT_EQ(keypoints_of_level(5).size(), 7u);
  EXPECT_TRUE(bones_of_level(0).empty());
  EXPECT_TRUE(bones_of_level(kMaxModelLevel + 1).empty());
  for (int level = 1; level <= kMaxModelLevel; ++level) {
    const auto points = keypoints_of_level(level);
    for (const Bone& bone : bones_of_level(level)) {
      EXPECT_NE(std::find(points.begin(), points.end(), bone.from), points.end()) << level;
      EXPECT_NE(std::find(points.begin(), points.end(), bone.to), points.end()) << level;
    }
  }
}

TEST(Keypoints, LevelSixAddsKneesShouldersAndHandsToLevelFive) {
  EXPECT_EQ(kMaxModelLevel, 6);
  const auto five = keypoints_of_level(5);
  const auto six = keypoints_of_level(6);
  EXPECT_EQ(six.size(), static_cast<std::size_t>(kJointCount));  // every named joint
  for (const Keypoint k : five) EXPECT_NE(std::find(six.begin(), six.end(), k), six.end()) << name_of(k);
  for (int i = 0; i < kJointCount; ++i) {
    EXPECT_NE(std::find(six.begin(), six.end(), static_cast<Keypoint>(i)), six.end()) << i;
  }
  // Each leg runs hip-knee-foot, each arm neck-shoulder-hand; the trunk bones are level 5's.
  const auto has_bone = [](int level, Keypoint from, Keypoint to) {
    const auto bones = bones_of_level(level);
    return std::any_of(bones.begin(), bones.end(), [&](const Bone& b) { return b.from == from && b.to == to; });
  };
  EXPECT_TRUE(has_bone(6, Keypoint::kHipLeft, Keypoint::kKneeLeft));
  EXPECT_TRUE(has_bone(6, Keypoint::kKneeRight, Keypoint::kFootRight));
  EXPECT_TRUE(has_bone(6, Keypoint::kNeck, Keypoint::kShoulderLeft));
  EXPECT_TRUE(has_bone(6, Keypoint::kShoulderRight, Keypoint::kHandRight));
  EXPECT_FALSE(has_bone(6, Keypoint::kHipLeft, Keypoint::kFootLeft));
  EXPECT_TRUE(has_bone(6, Keypoint::kWaist, Keypoint::kNeck));
  EXPECT_EQ(bones_of_level(6).size(), 12u);
}

TEST(Direction, NamesRoundTrip) {
  for (std::size_t i = 0; i < kDirectionNames.size(); ++i) {
    const auto d = static_cast<Direction>(i);
    EXPECT_EQ(direction_from_name(name_of(d)), d);
  }
  EXPECT_FALSE(direction_from_name("sideways").has_value());
}

}  // namespace
}  // namespace smc::core
