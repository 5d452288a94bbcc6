#include "core/keypoints.h"

#include <gtest/gtest.h>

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
  EXPECT_TRUE(bones_of_level(6).empty());
  for (int level = 1; level <= kMaxModelLevel; ++level) {
    const auto points = keypoints_of_level(level);
    for (const Bone& bone : bones_of_level(level)) {
      EXPECT_NE(std::find(points.begin(), points.end(), bone.from), points.end()) << level;
      EXPECT_NE(std::find(points.begin(), points.end(), bone.to), points.end()) << level;
    }
  }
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
