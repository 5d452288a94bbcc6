// Summary statistics on hand-made signals: peak counting with hysteresis, time per level, distance, walking speed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "store/session_summary.h"

namespace smc::store {
namespace {

TEST(PeakCounter, CountsOnePeakPerPeriodOfANoisySine) {
  PeakCounter counter;
  std::uint32_t noise = 12345;
  for (int i = 0; i < 300; ++i) {  // 10 periods of 30 samples
    noise = noise * 1664525u + 1013904223u;
    const double jitter = (static_cast<double>(noise >> 8) / (1 << 24) - 0.5) * 20.0;
    counter.add(1000.0 + 300.0 * std::sin(2.0 * std::numbers::pi * i / 30.0) + jitter);
  }
  EXPECT_GE(counter.peaks(), 9);
  EXPECT_LE(counter.peaks(), 10);
}

TEST(PeakCounter, AFlatSignalHasNoPeaks) {
  PeakCounter counter;
  for (int i = 0; i < 100; ++i) counter.add(500.0 + (i % 2));
  EXPECT_EQ(counter.peaks(), 0);
}

TEST(SessionSummary, EmptySessionIsAllZero) {
  const nlohmann::json summary = SessionSummaryBuilder().to_json();
  EXPECT_EQ(summary["frames"], 0);
  EXPECT_EQ(summary["duration_s"], 0.0);
  EXPECT_EQ(summary["gait_cycles"], 0);
  EXPECT_EQ(summary["mean_walking_speed_mps"], 0.0);
  EXPECT_EQ(summary["max_walking_speed_mps"], 0.0);
}

TEST(SessionSummary, WalkingSpeedIsTheFilteredSpeedBesideThe5FrameOne) {
  SessionSummaryBuilder builder;
  for (int i = 0; i < 90; ++i) {
    SummaryFrame frame;
    frame.frame_index = i;
    frame.time_s = i / 30.0;
    frame.has_person = i % 30 != 29;  // nobody now and then: no speed of either kind counted
    frame.model_level = 5;
    // The 5-frame speed swings +-0.3 m/s with each step; the walking speed is unknown for the first second,
    // then steady at 1.3 m/s with one faster stretch at 1.5 m/s.
    frame.speed_mps = 1.3 + 0.3 * std::sin(2.0 * std::numbers::pi * 2.0 * frame.time_s);
    frame.accel_mps2 = 0.0;
    frame.speed_filtered_mps = i < 30 ? std::numeric_limits<double>::quiet_NaN() : (i >= 60 && i < 70 ? 1.5 : 1.3);
    frame.cyclic_area_px = 800.0;
    builder.add(frame);
  }
  const nlohmann::json summary = builder.to_json();
  // Frames 30..89 with a person: 58, of which 10 at 1.5 m/s.
  EXPECT_NEAR(summary["mean_walking_speed_mps"].get<double>(), (48 * 1.3 + 10 * 1.5) / 58.0, 1e-12);
  EXPECT_NEAR(summary["max_walking_speed_mps"].get<double>(), 1.5, 1e-12);
  // The 5-frame values are unchanged by the walking speed: their maximum still holds the step swing.
  EXPECT_GT(summary["max_speed_mps"].get<double>(), 1.55);
  EXPECT_NEAR(summary["mean_speed_mps"].get<double>(), 1.3, 0.02);
}

TEST(SessionSummary, NoWalkingSpeedIsZeroLikeTheMeanSpeed) {
  SessionSummaryBuilder builder;
  for (int i = 0; i < 30; ++i) {
    SummaryFrame frame;
    frame.frame_index = i;
    frame.time_s = i / 30.0;
    frame.has_person = true;
    frame.model_level = 5;
    frame.speed_mps = 1.0;
    builder.add(frame);  // speed_filtered_mps left unknown, as for rows stored before schema version 3
  }
  const nlohmann::json summary = builder.to_json();
  EXPECT_EQ(summary["mean_walking_speed_mps"], 0.0);
  EXPECT_EQ(summary["max_walking_speed_mps"], 0.0);
  EXPECT_NEAR(summary["mean_speed_mps"].get<double>(), 1.0, 1e-12);
}

TEST(SessionSummary, StraightWalkDistanceAndCycles) {
  SessionSummaryBuilder builder(5);
  for (int i = 0; i < 150; ++i) {
    SummaryFrame frame;
    frame.frame_index = i;
    frame.time_s = i / 30.0;
    frame.has_person = true;
    frame.model_level = i < 30 ? 3 : 5;
    frame.has_com = true;
    frame.com_x_m = 1.5 * frame.time_s;  // 1.5 m/s
    frame.com_z_m = 4.0;
    frame.speed_mps = 1.5;
    frame.accel_mps2 = -0.2;
    // Two steps per second: one gait cycle per second.
    frame.cyclic_area_px = 800.0 + 200.0 * std::cos(2.0 * std::numbers::pi * 2.0 * frame.time_s);
    builder.add(frame);
  }
  const nlohmann::json summary = builder.to_json();
  EXPECT_NEAR(summary["distance_m"].get<double>(), 1.5 * 145.0 / 30.0, 1e-9);
  EXPECT_NEAR(summary["mean_accel_mps2"].get<double>(), 0.2, 1e-12);
  EXPECT_NEAR(summary["time_per_level_s"]["3"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(summary["time_per_level_s"]["5"].get<double>(), 4.0, 1e-9);
  EXPECT_NEAR(summary["full_model_fraction"].get<double>(), 120.0 / 150.0, 1e-12);
  EXPECT_GE(summary["steps"].get<int>(), 9);
  EXPECT_LE(summary["steps"].get<int>(), 10);
  EXPECT_GE(summary["gait_cycles"].get<int>(), 4);
}

}  // namespace
}  // namespace smc::store
