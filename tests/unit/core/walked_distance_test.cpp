// The distance walked: the walking speed's integral once it is known, nothing while standing, raw chords before.
#include "core/walked_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace smc::core {
namespace {

constexpr double kFps = 30.0;

WalkedDistance::Sample at(int frame, double x_m, double walking_speed_mps = std::nan("")) {
  return {frame, frame / kFps, x_m, 0.0, 4.0, walking_speed_mps};
}

TEST(WalkedDistance, IntegratesTheWalkingSpeedFromTheTracksStart) {
  WalkedDistance distance(5);
  // 1.2 m/s along x; the walking speed is known from frame 33 (1.1 s) on.
  for (int frame = 0; frame <= 150; ++frame) {
    distance.add(at(frame, 1.2 * frame / kFps, frame >= 33 ? 1.2 : std::nan("")));
  }
  EXPECT_NEAR(distance.metres(), 1.2 * 150 / kFps, 1e-9);
}

TEST(WalkedDistance, AStandingPersonWalksNowhere) {
  WalkedDistance distance(5);
  std::mt19937 random(7);
  std::normal_distribution<double> sway_m(0.0, 0.03);
  for (int frame = 0; frame <= 180; ++frame) distance.add(at(frame, sway_m(random), frame >= 33 ? 0.05 : std::nan("")));
  EXPECT_EQ(distance.metres(), 0.0);
  // The raw chords of the same sway would have added metres.
  WalkedDistance chords(5);
  for (int frame = 0; frame <= 180; ++frame) chords.add(at(frame, sway_m(random)));
  EXPECT_GT(chords.metres(), 0.5);
}

TEST(WalkedDistance, WithoutAWalkingSpeedSumsTheChordsOfEachTrack) {
  WalkedDistance distance(5);
  for (int frame = 0; frame <= 10; ++frame) distance.add(at(frame, 0.05 * frame));  // 0.5 m in two chords
  distance.gap();
  for (int frame = 20; frame <= 25; ++frame) distance.add(at(frame, 3.0 + 0.05 * (frame - 20)));  // 0.25 m
  EXPECT_NEAR(distance.metres(), 0.75, 1e-9);  // the jump across the gap is not walked
}

}  // namespace
}  // namespace smc::core
