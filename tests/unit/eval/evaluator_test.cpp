// The evaluator's statistics on hand-made results and ground truth: pixel, normalised and 3D errors, the frames
// more than 20 px off, the left/right swap rate of the feet, pooling reports of several recordings, the
// scenario named by recording.json, and the JSON and text layouts.
#include "eval/evaluator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

namespace smc::eval {
namespace {

using core::Keypoint;
using ::testing::HasSubstr;

const cv::Size kImage(320, 240);

// A person 100 px tall: head centre 90 px above the feet' midpoint (kHeadToFeetFraction 0.9).
capture::GroundTruthRow truth_row(std::int64_t frame) {
  capture::GroundTruthRow row;
  row.frame = frame;
  row.time_s = frame / 30.0;
  for (capture::GroundTruthJoint& j : row.joints) {
    j.pixel = {100, 100};
    j.position_m = {0.0, 0.0, 3.5};
    j.visible = true;
  }
  row[Keypoint::kHead].pixel = {100, 50};
  row[Keypoint::kFootLeft].pixel = {90, 140};
  row[Keypoint::kFootRight].pixel = {110, 140};
  return row;
}

core::KeypointEstimate estimate_at(const cv::Point2d& pixel, const cv::Point3d& position_m = {0, 0, 3.5}) {
  core::KeypointEstimate e;
  e.found = true;
  e.pixel = pixel;
  e.position_m = position_m;
  e.depth = core::DepthSource::kDirect;
  return e;
}

// A frame whose person has the head (offset by head_error px) and both feet (optionally swapped) emitted.
core::FrameResult result_frame(std::int64_t frame, double head_error_px, bool swap_feet) {
  const capture::GroundTruthRow t = truth_row(frame);
  core::FrameResult r;
  r.index = frame;
  core::PersonResult person;
  person.skeleton.model_level = 4;
  person.skeleton[Keypoint::kHead] =
      estimate_at(t[Keypoint::kHead].pixel + cv::Point2d(head_error_px, 0), {0.03, 0.0, 3.5});
  const cv::Point2d left = t[Keypoint::kFootLeft].pixel, right = t[Keypoint::kFootRight].pixel;
  person.skeleton[Keypoint::kFootLeft] = estimate_at(swap_feet ? right : left);
  person.skeleton[Keypoint::kFootRight] = estimate_at(swap_feet ? left : right);
  r.people.push_back(person);
  return r;
}

TEST(ErrorStats, MergeEqualsAddingEverything) {
  ErrorStats a, b, all;
  for (double v : {1.0, 4.0, 2.0}) {
    a.add(v);
    all.add(v);
  }
  for (double v : {8.0, 0.5}) {
    b.add(v);
    all.add(v);
  }
  a.merge(b);
  EXPECT_EQ(a.count(), all.count());
  EXPECT_DOUBLE_EQ(a.mean(), all.mean());
  EXPECT_DOUBLE_EQ(a.min(), 0.5);
  EXPECT_DOUBLE_EQ(a.max(), 8.0);
  EXPECT_NEAR(a.stddev(), all.stddev(), 1e-12);
  ErrorStats empty;
  empty.merge(ErrorStats{});
  EXPECT_EQ(empty.count(), 0);
}

TEST(Score, PixelNormalisedAnd3dErrorsPerJoint) {
  const std::vector<core::FrameResult> results = {result_frame(0, 5.0, false), result_frame(1, 15.0, false)};
  const std::vector<capture::GroundTruthRow> truth = {truth_row(0), truth_row(1)};
  const EvaluationReport report = score(results, truth, kImage, 5);
  const JointAccuracy& head = report.joints.at("head");
  EXPECT_DOUBLE_EQ(head.pixel_error.mean(), 10.0);
  EXPECT_NEAR(head.normalised_error.mean(), 0.10, 1e-12);  // 10 px of a 100 px tall person
  EXPECT_NEAR(head.position_error.mean(), 30.0, 1e-9);     // mm
  EXPECT_EQ(head.over_20px, 0);
  EXPECT_DOUBLE_EQ(head.detection_rate(), 1.0);
  EXPECT_EQ(report.joints.at("neck").detected, 0);  // never emitted
  const nlohmann::json j = report.to_json();
  EXPECT_NEAR(j["joints"]["head"]["mean_norm"].get<double>(), 0.10, 1e-12);
  EXPECT_NEAR(j["joints"]["head"]["mean_mm"].get<double>(), 30.0, 1e-9);
  EXPECT_DOUBLE_EQ(j["joints"]["head"]["fraction_over_20px"].get<double>(), 0.0);
  EXPECT_TRUE(j["joints"]["neck"]["mean_px"].is_null());
  EXPECT_TRUE(j["joints"]["neck"]["mean_norm"].is_null());
  EXPECT_TRUE(j["joints"]["neck"]["fraction_over_20px"].is_null());
}

TEST(Score, CountsJointsAndFramesMoreThan20PxOff) {
  std::vector<core::FrameResult> results;
  std::vector<capture::GroundTruthRow> truth;
  for (int i = 0; i < 4; ++i) {
    results.push_back(result_frame(i, i == 2 ? 25.0 : 1.0, false));
    truth.push_back(truth_row(i));
  }
  const EvaluationReport report = score(results, truth, kImage, 5);
  EXPECT_EQ(report.joints.at("head").over_20px, 1);
  EXPECT_DOUBLE_EQ(report.joints.at("head").over_20px_rate(), 0.25);
  EXPECT_EQ(report.frames_with_outlier, 1);
  EXPECT_DOUBLE_EQ(report.outlier_frame_rate(), 0.25);
  const nlohmann::json j = report.to_json();
  EXPECT_EQ(j["joints"]["head"]["frames_over_20px"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(j["joints"]["head"]["fraction_over_20px"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(j["fraction_frames_with_joint_over_20px"].get<double>(), 0.25);
}

TEST(Score, SwapRateCountsFramesWithBothFeetEmittedAndInsideTheImage) {
  std::vector<core::FrameResult> results;
  std::vector<capture::GroundTruthRow> truth;
  for (int i = 0; i < 6; ++i) {
    results.push_back(result_frame(i, 1.0, i == 1));  // frame 1 swapped
    truth.push_back(truth_row(i));
  }
  results[4].people.front().skeleton[Keypoint::kFootRight].found = false;  // one foot only: not counted
  truth[5][Keypoint::kFootLeft].pixel = {90, 260};                         // a true foot below the image
  results[5] = result_frame(5, 1.0, true);
  const EvaluationReport report = score(results, truth, kImage, 5);
  EXPECT_EQ(report.left_right().frames, 4);  // frames 0..3
  EXPECT_EQ(report.left_right().swaps, 1);
  EXPECT_DOUBLE_EQ(report.left_right_swap_rate(), 0.25);
  // Ignoring sides, the swapped frame still fits the truth exactly.
  EXPECT_NEAR(report.joints.at("foot_1").pixel_error.max(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(report.to_json()["left_right_swap_rate"].get<double>(), 0.25);
  EXPECT_EQ(report.to_json()["left_right_frames"].get<int>(), 4);
}

// Seen from the side both hips project to one pixel, 0.2 m apart in depth: ignoring sides, the 3D error takes the
// assignment that fits in space, whichever the image prefers.
TEST(Score, SidesIgnoredMatchThe3dErrorInSpace) {
  capture::GroundTruthRow t = truth_row(0);
  t[Keypoint::kHipLeft].pixel = {100, 100};
  t[Keypoint::kHipLeft].position_m = {0.0, 0.0, 3.4};
  t[Keypoint::kHipRight].pixel = {101, 100};
  t[Keypoint::kHipRight].position_m = {0.0, 0.0, 3.6};
  core::FrameResult r = result_frame(0, 0.0, false);
  // Labelled left, the emitted hip at the right hip's pixel is the near one in space (and vice versa).
  r.people.front().skeleton.model_level = 5;
  r.people.front().skeleton[Keypoint::kHipLeft] = estimate_at({101, 100}, {0.0, 0.0, 3.41});
  r.people.front().skeleton[Keypoint::kHipRight] = estimate_at({100, 100}, {0.0, 0.0, 3.61});
  const EvaluationReport report = score({r}, {t}, kImage, 5);
  EXPECT_NEAR(report.any_side.at("hip_any").pixel_error.max(), 0.0, 1e-12);
  EXPECT_NEAR(report.any_side.at("hip_any").position_error.mean(), 10.0, 1e-9);
  EXPECT_NEAR(report.joints.at("hip_left").position_error.mean(), 10.0, 1e-9);  // as labelled
}

TEST(Score, SwapRateIsZeroWithoutFramesToCompare) {
  const EvaluationReport report = score({}, {}, kImage, 5);
  EXPECT_EQ(report.left_right().frames, 0);
  EXPECT_DOUBLE_EQ(report.left_right_swap_rate(), 0.0);
}

// A synthetic walk that starts again jumps across the room in one frame: no speed window over the jump is scored.
TEST(Score, SpeedIsNotScoredAcrossATeleportInTheTruth) {
  std::vector<capture::GroundTruthRow> truth;
  std::vector<core::FrameResult> results;
  for (std::int64_t frame = 0; frame < 20; ++frame) {
    capture::GroundTruthRow row = truth_row(frame);
    const double x = (frame < 10 ? frame : frame - 100) * 0.04;  // 1.2 m/s, then 4 m back at frame 10
    row[Keypoint::kWaist].position_m = {x, 0.0, 3.5};
    truth.push_back(row);
    core::FrameResult r = result_frame(frame, 0.0, false);
    r.people.front().metrics.speed_mps = 1.2;
    results.push_back(r);
  }
  const EvaluationReport report = score(results, truth, kImage, 5);
  // Windows end at frames 5..19; those ending at 10..14 hold the jump from frame 9 to 10.
  EXPECT_EQ(report.speed_error_mps.count(), 10);
  EXPECT_NEAR(report.speed_error_mps.mean(), 0.0, 1e-9);
}

// The frame of result_frame with the person (truth and emitted joints) moved by depth_m along the depth, and the
// emitted head error_m beside its truth.
core::FrameResult result_at_depth(std::int64_t frame, double depth_m, double head_error_m) {
  core::FrameResult r = result_frame(frame, 0.0, false);
  for (core::KeypointEstimate& joint : r.people[0].skeleton.points) joint.position_m.z += depth_m;
  r.people[0].skeleton[Keypoint::kHead].position_m = {head_error_m, 0.0, 3.5 + depth_m};
  return r;
}

capture::GroundTruthRow truth_at_depth(std::int64_t frame, double depth_m) {
  capture::GroundTruthRow row = truth_row(frame);
  for (capture::GroundTruthJoint& j : row.joints) j.position_m.z += depth_m;
  return row;
}

TEST(DepthBand, RoundsToTheNearestMetre) {
  EXPECT_EQ(depth_band_m(2.5), 3);
  EXPECT_EQ(depth_band_m(3.49), 3);
  EXPECT_EQ(depth_band_m(3.5), 4);
  EXPECT_EQ(depth_band_m(5.9), 6);
}

TEST(Score, The3dErrorIsAlsoKeptByTheJointsTrueDepth) {
  // 3.4 m and 3.2 m fall in the 3 m band, 4.6 m in the 5 m band; the head is 30, 50 and 90 mm off.
  const std::vector<core::FrameResult> results = {result_at_depth(0, -0.1, 0.03), result_at_depth(1, -0.3, 0.05),
                                                  result_at_depth(2, 1.1, 0.09)};
  const std::vector<capture::GroundTruthRow> truth = {truth_at_depth(0, -0.1), truth_at_depth(1, -0.3),
                                                      truth_at_depth(2, 1.1)};
  EvaluationReport report = score(results, truth, kImage, 5);
  const std::map<int, ErrorStats>& head = report.joints.at("head").position_error_by_depth;
  ASSERT_EQ(head.size(), 2u);
  EXPECT_EQ(head.at(3).count(), 2);
  EXPECT_NEAR(head.at(3).mean(), 40.0, 1e-9);
  EXPECT_NEAR(head.at(5).mean(), 90.0, 1e-9);
  EXPECT_NEAR(report.joints.at("head").position_error.mean(), 170.0 / 3.0, 1e-9);  // the bands add up to it

  const nlohmann::json j = report.to_json()["joints"]["head"]["mean_mm_by_depth"];
  EXPECT_NEAR(j["3"]["mean_mm"].get<double>(), 40.0, 1e-9);
  EXPECT_EQ(j["3"]["frames"].get<int>(), 2);
  EXPECT_NEAR(j["5"]["mean_mm"].get<double>(), 90.0, 1e-9);
  EXPECT_FALSE(j.contains("4"));
  EXPECT_TRUE(report.to_json()["joints"]["neck"]["mean_mm_by_depth"].empty());  // never emitted

  const std::string table = report.to_table();
  EXPECT_THAT(table, HasSubstr("3D error by the joint's true distance"));
  EXPECT_THAT(table, HasSubstr("head                40 (   2)    90 (   1)"));

  // Pooling another recording merges band by band.
  report.merge(score({result_at_depth(0, 0.6, 0.07)}, {truth_at_depth(0, 0.6)}, kImage, 5));
  const std::map<int, ErrorStats>& pooled = report.joints.at("head").position_error_by_depth;
  EXPECT_EQ(pooled.size(), 3u);
  EXPECT_NEAR(pooled.at(4).mean(), 70.0, 1e-9);
  EXPECT_EQ(pooled.at(3).count(), 2);
}

TEST(Score, TheSwapRateIsAlsoKeptByTheFeetsTrueDepth) {
  // Frames 0-2 at 3.5 m (the 4 m band), 3-4 at 5.4 m (the 5 m band); frames 1 and 3 and 4 swapped.
  std::vector<core::FrameResult> results;
  std::vector<capture::GroundTruthRow> truth;
  for (int i = 0; i < 5; ++i) {
    const double depth_m = i < 3 ? 0.0 : 1.9;
    results.push_back(result_frame(i, 0.0, i == 1 || i >= 3));
    for (core::KeypointEstimate& joint : results.back().people[0].skeleton.points) joint.position_m.z += depth_m;
    truth.push_back(truth_at_depth(i, depth_m));
  }
  // The band is the feet's mean depth: one foot at 4.4 m and the other at 6.4 m average 5.4 m.
  truth[4][Keypoint::kFootLeft].position_m.z = 4.4;
  truth[4][Keypoint::kFootRight].position_m.z = 6.4;
  EvaluationReport report = score(results, truth, kImage, 5);
  ASSERT_EQ(report.left_right_by_depth.size(), 2u);
  EXPECT_EQ(report.left_right_by_depth.at(4).frames, 3);
  EXPECT_EQ(report.left_right_by_depth.at(4).swaps, 1);
  EXPECT_EQ(report.left_right_by_depth.at(5).frames, 2);
  EXPECT_DOUBLE_EQ(report.left_right_by_depth.at(5).rate(), 1.0);
  EXPECT_DOUBLE_EQ(report.left_right_swap_rate(), 0.6);  // the bands add up to the whole

  const nlohmann::json j = report.to_json()["left_right_swap_rate_by_depth"];
  EXPECT_NEAR(j["4"]["rate"].get<double>(), 1.0 / 3.0, 1e-12);
  EXPECT_EQ(j["4"]["frames"].get<int>(), 3);
  EXPECT_DOUBLE_EQ(j["5"]["rate"].get<double>(), 1.0);
  EXPECT_FALSE(j.contains("3"));
  EXPECT_THAT(report.to_table(), HasSubstr("Feet swapped %    33.3 (   3) 100.0 (   2)"));

  // Pooling merges band by band.
  report.merge(score({result_frame(0, 0.0, false)}, {truth_row(0)}, kImage, 5));
  EXPECT_EQ(report.left_right_by_depth.at(4).frames, 4);
  EXPECT_EQ(report.left_right_by_depth.at(4).swaps, 1);
  EXPECT_EQ(report.left_right_by_depth.at(5).frames, 2);
}

TEST(EvaluationReport, AReportWithoutFramesStillPrintsItsTables) {
  const EvaluationReport report = score({}, {}, kImage, 5);
  EXPECT_THAT(report.to_table(), HasSubstr("frames 0, with a person 0"));
  EXPECT_THAT(summary_table({report}), HasSubstr("swap%"));
  EXPECT_TRUE(report.to_json()["joints"]["foot_any"]["mean_px"].is_null());
}

TEST(EvaluationReport, TableWithoutDepthsHasNoDistanceBlock) {
  core::FrameResult frame = result_frame(0, 4.0, false);
  for (core::KeypointEstimate& joint : frame.people[0].skeleton.points) joint.depth = core::DepthSource::kNone;
  const EvaluationReport report = score({frame}, {truth_row(0)}, kImage, 5);
  EXPECT_EQ(report.depth_table(), "");
  EXPECT_THAT(report.to_table(), ::testing::Not(HasSubstr("true distance")));
}

TEST(EvaluationReport, MergePoolsFramesAndKeepsACommonScenario) {
  EvaluationReport a = score({result_frame(0, 4.0, false)}, {truth_row(0)}, kImage, 5);
  EvaluationReport b = score({result_frame(0, 8.0, true)}, {truth_row(0)}, kImage, 5);
  a.scenario = b.scenario = "shadow";
  a.source = "synth shadow seed 3";
  b.source = "synth shadow seed 4";
  a.merge(b);
  EXPECT_EQ(a.recordings, 2);
  EXPECT_EQ(a.frames, 2);
  EXPECT_EQ(a.scenario, "shadow");
  EXPECT_EQ(a.source, "mixed");
  EXPECT_DOUBLE_EQ(a.joints.at("head").pixel_error.mean(), 6.0);
  EXPECT_DOUBLE_EQ(a.left_right_swap_rate(), 0.5);
}

TEST(EvaluationReport, PoolByScenarioGroupsInFirstSeenOrder) {
  std::vector<EvaluationReport> reports(3, score({result_frame(0, 2.0, false)}, {truth_row(0)}, kImage, 5));
  reports[0].scenario = "walk-left-right";
  reports[1].scenario = "near-wall";
  reports[2].scenario = "walk-left-right";
  const std::vector<EvaluationReport> pools = pool_by_scenario(reports);
  ASSERT_EQ(pools.size(), 2u);
  EXPECT_EQ(pools[0].scenario, "walk-left-right");
  EXPECT_EQ(pools[0].recordings, 2);
  EXPECT_EQ(pools[1].scenario, "near-wall");
  const std::string table = summary_table(pools);
  EXPECT_THAT(table, HasSubstr("walk-left-right"));
  EXPECT_THAT(table, HasSubstr("near-wall"));
  EXPECT_THAT(table, HasSubstr("swap%"));
}

TEST(ScenarioOf, NamesTheSynthScenarioElseTheFolder) {
  capture::RecordingInfo info;
  info.source = "synth near-wall seed 7";
  EXPECT_EQ(scenario_of(info, "/tmp/x"), "near-wall");
  info.source = "uvc 1234:5678";
  EXPECT_EQ(scenario_of(info, "/data/lab-walk"), "lab-walk");
  EXPECT_EQ(scenario_of(info, "/data/lab-walk/"), "lab-walk");
}

TEST(EvaluationReport, TableNamesTheScenarioAndTheNewColumns) {
  EvaluationReport report = score({result_frame(0, 4.0, false)}, {truth_row(0)}, kImage, 5);
  report.scenario = "shadow";
  report.source = "synth shadow seed 3";
  const std::string table = report.to_table();
  EXPECT_THAT(table, HasSubstr("Scenario shadow (synth shadow seed 3)"));
  EXPECT_THAT(table, HasSubstr("% height"));
  EXPECT_THAT(table, HasSubstr(">20 px"));
  EXPECT_THAT(table, HasSubstr("left/right feet swapped in 0.0 % of 1 frames"));
}

struct ScoredFrames {
  std::vector<core::FrameResult> results;
  std::vector<capture::GroundTruthRow> truth;
};

// Four level-4 frames with every joint of the level emitted on its true pixel (head, neck, waist and the feet), each
// then changed by edit(frame, skeleton, truth).
ScoredFrames level4_frames(const std::function<void(int, core::Skeleton&, capture::GroundTruthRow&)>& edit) {
  ScoredFrames frames;
  for (int frame = 0; frame < 4; ++frame) {
    core::FrameResult r = result_frame(frame, 0.0, false);
    capture::GroundTruthRow t = truth_row(frame);
    core::Skeleton& s = r.people.front().skeleton;
    s[Keypoint::kNeck] = estimate_at({100, 100});
    s[Keypoint::kWaist] = estimate_at({100, 100});
    edit(frame, s, t);
    frames.results.push_back(r);
    frames.truth.push_back(t);
  }
  return frames;
}

// Level 4 emits head, neck, waist and the feet; the knees and hands (level 6) are never emitted and must not
// pull the lowest detection rate to 0.
TEST(EvaluationReport, LowestDetectionRateUsesTheJointsOfTheLevelInUse) {
  const ScoredFrames frames = level4_frames([](int frame, core::Skeleton& s, capture::GroundTruthRow&) {
    if (frame == 3) s[Keypoint::kFootLeft].found = false;  // detected in 3 of 4 frames
  });
  const EvaluationReport report = score(frames.results, frames.truth, kImage, 5);
  EXPECT_EQ(report.level_frames[4], 4);
  EXPECT_EQ(report.level_in_use(), 4);
  EXPECT_DOUBLE_EQ(report.joints.at("knee_left").detection_rate(), 0.0);
  EXPECT_DOUBLE_EQ(report.lowest_level_detection_rate(), 0.75);
  const std::string summary = summary_table({report});
  EXPECT_THAT(summary, HasSubstr("  75.0 "));
  const nlohmann::json json = report.to_json();
  EXPECT_EQ(json["model_level"], 4);
  EXPECT_EQ(json["model_level_frames"][4], 4);
  EXPECT_DOUBLE_EQ(json["lowest_level_detection_rate"].get<double>(), 0.75);
}

// The right camera of a pair with f * b = 30 px m sees a joint at 3.5 m (disparity 8.6 px, window half 4) from column
// 12.6 on: the left foot at column 10 is visible to the left camera only. Missed in every frame, it pulls the
// detection rate where visible down, not the rate where both cameras see the joint.
TEST(Score, DetectionWhereBothCamerasSeeLeavesOutTheLeftImagesStrip) {
  const ScoredFrames frames = level4_frames([](int frame, core::Skeleton& s, capture::GroundTruthRow& t) {
    s[Keypoint::kFootLeft].found = false;
    if (frame == 3) s[Keypoint::kFootRight].found = false;  // missed once where both cameras see it
    t[Keypoint::kFootLeft].pixel = {10, 140};
  });
  const StereoView view{30.0, 4, kImage};
  const EvaluationReport report = score(frames.results, frames.truth, kImage, 5, view);
  const JointAccuracy& left = report.joints.at("foot_left");
  EXPECT_EQ(left.visible, 4);
  EXPECT_EQ(left.in_stereo_view, 0);
  EXPECT_DOUBLE_EQ(left.detection_rate(), 0.0);
  const JointAccuracy& right = report.joints.at("foot_right");
  EXPECT_EQ(right.in_stereo_view, 4);
  EXPECT_DOUBLE_EQ(right.stereo_view_detection_rate(), 0.75);
  EXPECT_DOUBLE_EQ(report.lowest_level_detection_rate(), 0.0);
  EXPECT_DOUBLE_EQ(report.lowest_level_stereo_view_detection_rate(), 0.75);
  const nlohmann::json json = report.to_json();
  EXPECT_EQ(json["joints"]["foot_left"]["in_stereo_view"].get<int>(), 0);
  EXPECT_TRUE(json["joints"]["foot_left"]["detected_in_stereo_view"].is_null());
  EXPECT_DOUBLE_EQ(json["joints"]["foot_right"]["detected_in_stereo_view"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(json["lowest_level_detection_rate_in_stereo_view"].get<double>(), 0.75);
  // Pooled reports add the counts.
  EvaluationReport pooled = report;
  pooled.merge(report);
  EXPECT_EQ(pooled.joints.at("foot_right").in_stereo_view, 8);
  EXPECT_EQ(pooled.joints.at("foot_right").detected_in_stereo_view, 6);
}

TEST(StereoView, IsWhereTheMatcherGivesADisparityAndEverywhereWithoutTheRig) {
  capture::GroundTruthJoint truth;
  truth.pixel = {0, 0};
  truth.position_m = {0, 0, 3.0};
  EXPECT_TRUE(StereoView{}.sees(truth));
  const StereoView rig{30.0, 4, kImage};
  EXPECT_FALSE(rig.sees(truth));
  truth.pixel = {14, 4};  // disparity 10 + half window 4, and half a window below the top
  EXPECT_TRUE(rig.sees(truth));
  truth.pixel = {316, 4};  // within half a window of the right edge
  EXPECT_FALSE(rig.sees(truth));
  truth.pixel = {14, 236};  // and of the bottom
  EXPECT_FALSE(rig.sees(truth));
  truth.pixel = {14, 4};
  truth.position_m.z = 0;  // behind the camera: no right-image column
  EXPECT_FALSE(rig.sees(truth));
}

TEST(EvaluationReport, LevelInUseIsTheLevelOfMostFramesAndMerges) {
  EvaluationReport a, b;
  a.level_frames = {10, 0, 0, 3, 0, 2, 0};
  EXPECT_EQ(a.level_in_use(), 3);  // frames without a person (index 0) do not count
  b.level_frames = {0, 0, 0, 0, 0, 4, 0};
  a.merge(b);
  EXPECT_EQ(a.level_frames[5], 6);
  EXPECT_EQ(a.level_in_use(), 5);
  EXPECT_EQ(EvaluationReport{}.level_in_use(), 0);
}

}  // namespace
}  // namespace smc::eval
