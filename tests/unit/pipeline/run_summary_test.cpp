// The run summary of `process --json`: the report's 5-frame speed and the walking (filtered) speed side by side.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pipeline/run_summary.h"

namespace smc::pipeline {
namespace {

core::FrameResult frame_at(std::int64_t index, double speed_mps, double walking_speed_mps) {
  core::FrameResult frame;
  frame.index = index;
  frame.time_s = static_cast<double>(index) / 30.0;
  core::PersonResult person;
  person.skeleton.model_level = 5;
  person.metrics.has_com = true;
  person.metrics.com_m = {frame.time_s, 0.0, 4.0};
  person.metrics.speed_mps = speed_mps;
  person.metrics.speed_filtered_mps = walking_speed_mps;
  frame.people.push_back(person);
  return frame;
}

TEST(RunSummary, WalkingSpeedIsTheFilteredSpeed) {
  RunSummary summary;
  for (int i = 0; i < 90; ++i) {
    const double t = i / 30.0;
    const double speed = 1.3 + 0.3 * std::sin(2.0 * std::numbers::pi * 2.0 * t);  // swings with each step
    const double walking = i < 30 ? core::kNaN : (i < 60 ? 1.3 : 1.4);
    summary.add(frame_at(i, speed, walking));
  }
  EXPECT_NEAR(summary.mean_walking_speed_mps(), 1.35, 1e-12);
  EXPECT_NEAR(summary.max_walking_speed_mps(), 1.4, 1e-12);
  const nlohmann::json json = summary.to_json();
  EXPECT_NEAR(json["mean_walking_speed_mps"].get<double>(), 1.35, 1e-12);
  EXPECT_NEAR(json["max_walking_speed_mps"].get<double>(), 1.4, 1e-12);
  // The report's 5-frame values stay as they were, step swings included.
  EXPECT_NEAR(json["mean_speed_mps"].get<double>(), 1.3, 1e-9);
  EXPECT_GT(json["max_speed_mps"].get<double>(), 1.55);
}

TEST(RunSummary, NoWalkingSpeedIsZero) {
  RunSummary summary;
  EXPECT_EQ(summary.to_json()["mean_walking_speed_mps"], 0.0);
  for (int i = 0; i < 10; ++i) summary.add(frame_at(i, 1.0, core::kNaN));
  const nlohmann::json json = summary.to_json();
  EXPECT_EQ(json["mean_walking_speed_mps"], 0.0);
  EXPECT_EQ(json["max_walking_speed_mps"], 0.0);
  EXPECT_NEAR(json["mean_speed_mps"].get<double>(), 1.0, 1e-12);
}

}  // namespace
}  // namespace smc::pipeline
