#include "pose/direction_classifier.h"

#include <gtest/gtest.h>

namespace smc::pose {
namespace {

using core::Direction;

constexpr double kFrameS = 1.0 / 30;

// Feeds a straight track at constant velocity (m/s) for `seconds` and returns the last class.
Direction run(DirectionClassifier& classifier, cv::Point3d velocity_mps, double seconds,
              cv::Point3d start = {0, 1, 3.5}, double t0 = 0.0) {
  Direction d = classifier.current();
  for (int i = 0; i * kFrameS <= seconds; ++i) {
    const double t = i * kFrameS;
    d = classifier.update(start + velocity_mps * t, t0 + t);
  }
  return d;
}

TEST(DirectionClassifier, GivesEachOfTheFiveClassesOnStraightTracks) {
  const DirectionOptions options;
  struct Case {
    cv::Point3d velocity;
    Direction expected;
  };
  for (const Case& c : {Case{{0, 0, 0}, Direction::kStationary}, Case{{1.2, 0, 0}, Direction::kLeftToRight},
                        Case{{-1.2, 0, 0}, Direction::kRightToLeft}, Case{{0, 0, 1.2}, Direction::kFrontToBack},
                        Case{{0, 0, -1.2}, Direction::kBackToFront}}) {
    DirectionClassifier classifier(options);
    EXPECT_EQ(run(classifier, c.velocity, 1.0), c.expected) << core::name_of(c.expected);
  }
}

TEST(DirectionClassifier, TheLargerDisplacementDecides) {
  DirectionClassifier classifier{DirectionOptions{}};
  EXPECT_EQ(run(classifier, {0.9, 0, -0.4}, 1.0), Direction::kLeftToRight);
  classifier.reset();
  EXPECT_EQ(run(classifier, {0.3, 0, 1.1}, 1.0), Direction::kFrontToBack);
}

TEST(DirectionClassifier, VerticalMovementAndSlowDriftAreStationary) {
  DirectionClassifier classifier{DirectionOptions{}};
  EXPECT_EQ(run(classifier, {0, 1.5, 0}, 1.0), Direction::kStationary);  // jumping on the spot
  classifier.reset();
  EXPECT_EQ(run(classifier, {0.15, 0, 0.1}, 1.0), Direction::kStationary);  // below 0.25 m/s
}

TEST(DirectionClassifier, StaysStationaryUntilTheTrackSpansHalfTheWindow) {
  DirectionClassifier classifier{DirectionOptions{}};
  EXPECT_EQ(run(classifier, {1.5, 0, 0}, 0.2), Direction::kStationary);
  EXPECT_EQ(run(classifier, {1.5, 0, 0}, 0.4, {0.3, 1, 3.5}, 0.2 + kFrameS), Direction::kLeftToRight);
}

TEST(DirectionClassifier, TurningAroundFollowsWithinTheWindow) {
  DirectionClassifier classifier{DirectionOptions{}};
  ASSERT_EQ(run(classifier, {1.2, 0, 0}, 1.0), Direction::kLeftToRight);
  const double t0 = 1.0 + kFrameS;
  const cv::Point3d turn_at(1.2, 1, 3.5);
  EXPECT_EQ(run(classifier, {-1.2, 0, 0}, 1.0, turn_at, t0), Direction::kRightToLeft);
}

TEST(DirectionClassifier, DoesNotFlickerBetweenTwoNearlyEqualAxes) {
  // A diagonal walk whose x and z displacements alternate being the larger one by a few per cent.
  DirectionClassifier classifier{DirectionOptions{}};
  cv::Point3d p(0, 1, 3.5);
  int changes = 0;
  Direction last = Direction::kStationary;
  for (int i = 0; i < 120; ++i) {
    const double wobble = (i / 10) % 2 == 0 ? 1.05 : 0.95;
    p += cv::Point3d(0.8 * kFrameS * wobble, 0, 0.8 * kFrameS / wobble);
    const Direction d = classifier.update(p, i * kFrameS);
    if (i > 20 && d != last) ++changes;
    last = d;
  }
  EXPECT_EQ(changes, 0);
  EXPECT_TRUE(last == Direction::kLeftToRight || last == Direction::kFrontToBack) << core::name_of(last);
}

TEST(DirectionClassifier, HysteresisAroundTheStationarySpeed) {
  DirectionClassifier classifier{DirectionOptions{}};
  ASSERT_EQ(run(classifier, {1.0, 0, 0}, 1.0), Direction::kLeftToRight);
  // Slowing to just under the threshold keeps the class; well under it is stationary.
  const double t0 = 1.0 + kFrameS;
  EXPECT_EQ(run(classifier, {0.23, 0, 0}, 1.0, {1.0, 1, 3.5}, t0), Direction::kLeftToRight);
  EXPECT_EQ(run(classifier, {0.1, 0, 0}, 1.0, {1.23, 1, 3.5}, t0 + 1.0 + kFrameS), Direction::kStationary);
  // And starting again needs more than the threshold.
  EXPECT_EQ(run(classifier, {0.27, 0, 0}, 1.0, {1.33, 1, 3.5}, t0 + 2.0 + 2 * kFrameS), Direction::kStationary);
}

TEST(DirectionClassifier, TimeGoingBackStartsANewTrack) {
  DirectionClassifier classifier{DirectionOptions{}};
  ASSERT_EQ(run(classifier, {1.2, 0, 0}, 1.0), Direction::kLeftToRight);
  EXPECT_EQ(classifier.update({5, 1, 3.5}, 0.0), Direction::kLeftToRight);  // too little track to change
  EXPECT_EQ(run(classifier, {0, 0, -1.2}, 1.0, {5, 1, 3.5}, kFrameS), Direction::kBackToFront);
}

}  // namespace
}  // namespace smc::pose
