#include "pipeline/config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "core/check.h"

namespace smc::pipeline {
namespace {

std::string patch_error(const nlohmann::json& patch) {
  try {
    apply_patch(Config{}, patch);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, DefaultsComeFromTheReportAndAreValid) {
  const Config config;
  EXPECT_TRUE(config.validate().empty());
  EXPECT_EQ(config.stereo.block_size, 9);             // 9x9 correlation mask
  EXPECT_EQ(config.stereo.speckle_window_size, 255);  // surface validation size
  EXPECT_EQ(config.stereo.texture_threshold, 0);      // texture validation off
  EXPECT_EQ(config.stereo.uniqueness_ratio, 0);       // uniqueness validation off
  EXPECT_DOUBLE_EQ(config.pose.neck_ratio, 0.70);     // the report's 75 % is from the centre of mass: pose_estimator.h
  EXPECT_EQ(config.metrics.speed_window_frames, 5);
}

TEST(Config, JsonRoundTripsEveryField) {
  Config config;
  config.stereo.num_disparities = 48;
  config.stereo.matcher = stereo::MatcherKind::kSemiGlobal;
  config.segment.remove_floor = false;
  config.pose.model_level = 3;
  const Config back = apply_patch(Config{}, to_json(config));
  EXPECT_EQ(to_json(back), to_json(config));
  EXPECT_EQ(back.stereo.matcher, stereo::MatcherKind::kSemiGlobal);
}

TEST(Config, PatchChangesOnlyWhatItNames) {
  const Config patched = apply_patch(Config{}, {{"stereo", {{"num_disparities", 64}}}});
  EXPECT_EQ(patched.stereo.num_disparities, 64);
  EXPECT_EQ(patched.stereo.block_size, 9);
}

TEST(Config, RefusalsNameTheField) {
  EXPECT_EQ(patch_error({{"stereo", {{"num_disparities", 50}}}}),
            "stereo.num_disparities must be a positive multiple of 16, got 50");
  EXPECT_EQ(patch_error({{"stereo", {{"num_disparities", "64"}}}}),
            "stereo.num_disparities must be an integer, got \"64\"");
  EXPECT_EQ(patch_error({{"stereo", {{"foo", 1}}}}), "unknown field stereo.foo");
  EXPECT_EQ(patch_error({{"camera", {}}}), "unknown configuration section \"camera\"");
  EXPECT_EQ(patch_error({{"stereo", {{"matcher", "census"}}}}),
            "stereo.matcher must be \"bm\" or \"sgbm\", got \"census\"");
  EXPECT_EQ(patch_error({{"pose", {{"model_level", 9}}}}), "pose.model_level must be in [0, 6], got 9");
  EXPECT_EQ(patch_error({{"pose", {{"waist_height_ratio", 0.9}}}}),
            "pose.waist_height_ratio must be in [0, 0.7], got 0.9");
  EXPECT_EQ(patch_error({{"segment", {{"still_person_interval_frames", 0}}}}),
            "segment.still_person_interval_frames must be in [1, 100000], got 0");
  EXPECT_EQ(patch_error({{"segment", {{"detect_still_people", 1}}}}),
            "segment.detect_still_people must be a boolean, got 1");
  EXPECT_EQ(patch_error(nlohmann::json::array()), "configuration must be a JSON object, got []");
}

TEST(Config, FileErrorsNameTheFile) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "smc_config_test.json";
  std::ofstream(path) << "{\"segment\": {\"depth_band_m\": -1}}";
  try {
    load_config_file(path);
    FAIL() << "expected an error";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), ::testing::StartsWith(path.string() + ": segment.depth_band_m must be in"));
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace smc::pipeline
