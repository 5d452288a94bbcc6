#include "synth/synth.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "capture/recording_format.h"
#include "capture/recording_source.h"
#include "core/check.h"
#include "stereo/calibration.h"
#include "stereo/matcher.h"
#include "synth/body_model.h"
#include "synth/gait.h"
#include "synth/scenarios.h"
#include "synth/stereo_rig.h"

namespace smc::synth {
namespace {

using ::testing::HasSubstr;
using K = core::Keypoint;

SynthOptions small_options(const std::string& scenario, int frames, cv::Size size = {160, 120}) {
  SynthOptions o;
  o.scenario = scenario;
  o.frames = frames;
  o.size = size;
  return o;
}

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The left labels remapped into the rectified left image (nearest neighbour), as the pipeline sees it.
cv::Mat rectified_labels(const SyntheticSource& source) {
  const stereo::StereoCalibration& c = source.calibration();
  const stereo::RectifiedGeometry& g = source.rectified_geometry();
  cv::Mat map_x, map_y, out;
  cv::initUndistortRectifyMap(c.K1, c.D1, g.R1, g.P1, c.image_size, CV_32FC1, map_x, map_y);
  cv::remap(source.left_labels(), out, map_x, map_y, cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  return out;
}

// World (level left camera frame) coordinates of a ground-truth point of the rectified left camera frame.
cv::Vec3d world_of(const cv::Point3d& rect, const SyntheticSource& source) {
  const StereoRig rig = make_stereo_rig(source.options().size);
  const cv::Matx33d r1(source.rectified_geometry().R1);
  const cv::Vec3d in_left = r1.t() * cv::Vec3d(rect.x, rect.y, rect.z);
  return rig.left.camera_from_world.t() * in_left + rig.left.centre_world;
}

class TempFolders : public ::testing::Test {
 protected:
  std::filesystem::path root_ =
      std::filesystem::temp_directory_path() /
      ("smc_synth_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  void SetUp() override { std::filesystem::remove_all(root_); }
  void TearDown() override { std::filesystem::remove_all(root_); }
};

TEST(SynthOptions, DefaultsAreValidAndMatchTheIssue) {
  const SynthOptions o;
  EXPECT_TRUE(o.validate().empty());
  EXPECT_EQ(o.scenario, "walk-left-right");
  EXPECT_EQ(o.size, cv::Size(320, 240));
  EXPECT_DOUBLE_EQ(o.distance_m, 3.5);
  EXPECT_DOUBLE_EQ(o.speed_mps, 1.3);
}

TEST(SynthOptions, InvalidValuesNameTheField) {
  SynthOptions o;
  o.size = {10, 10};
  EXPECT_THAT(o.validate(), ::testing::ElementsAre("synth.size must be in [64x48, 1920x1080], got 10x10"));
  o = {};
  o.size = {1921, 1080};
  EXPECT_THAT(o.validate().front(), HasSubstr("synth.size"));
  o = {};
  o.frames = -1;
  EXPECT_THAT(o.validate().front(), HasSubstr("synth.frames must be in [0, "));
  o = {};
  o.distance_m = 9.0;
  EXPECT_THAT(o.validate().front(), HasSubstr("synth.distance_m must be in [2, 5], got 9"));
  o = {};
  o.speed_mps = 0.0;
  EXPECT_THAT(o.validate().front(), HasSubstr("synth.speed_mps"));
  o = {};
  o.fps = 0.0;
  EXPECT_THAT(o.validate().front(), HasSubstr("synth.fps"));
  o.size = {10, 10};
  EXPECT_THROW(SyntheticSource{o}, core::InputError);
}

TEST(SynthOptions, UnknownScenarioListsTheKnownOnes) {
  SynthOptions o;
  o.scenario = "moonwalk";
  try {
    SyntheticSource source(o);
    FAIL() << "expected InputError";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("synth.scenario must be one of walk-left-right, walk-right-left"));
    EXPECT_THAT(e.what(), HasSubstr("tour, shadow, near-wall, got \"moonwalk\""));
  }
  EXPECT_THROW(generate_recording(o, std::filesystem::temp_directory_path() / "smc_never"), core::InputError);
}

TEST(Scenarios, ListHasTheNamesOfTheIssue) {
  std::vector<std::string> names;
  for (const ScenarioInfo& s : list_scenarios()) {
    names.push_back(s.name);
    EXPECT_FALSE(s.description.empty());
  }
  EXPECT_THAT(names,
              ::testing::ElementsAre("walk-left-right", "walk-right-left", "walk-toward", "walk-away", "walk-diagonal",
                                     "turn", "stand-wave", "clutter", "tour", "shadow", "near-wall"));
}

TEST(Scenarios, EveryScenarioRendersThreeSmallFrames) {
  for (const ScenarioInfo& s : list_scenarios()) {
    SyntheticSource source(small_options(s.name, 3));
    int frames = 0;
    while (const auto frame = source.next()) {
      ASSERT_EQ(frame->left.size(), cv::Size(160, 120)) << s.name;
      ASSERT_EQ(frame->left.type(), CV_8UC3) << s.name;
      ASSERT_EQ(frame->right.size(), cv::Size(160, 120)) << s.name;
      EXPECT_GT(cv::countNonZero(source.left_labels()), 50) << s.name;  // the person is in view
      ++frames;
    }
    EXPECT_EQ(frames, 3) << s.name;
    EXPECT_EQ(source.info().description, "synthetic:" + s.name);
  }
}

TEST(Scenarios, NaturalLengthsFollowSpeedAndDistance) {
  // Lateral pass at 3.5 m: 2 * (3.5 tan 33 - 0.45) m at 1.3 m/s.
  const SyntheticSource lateral(small_options("walk-left-right", 0));
  EXPECT_NEAR(lateral.natural_frames(), std::round(2 * (3.5 * std::tan(33.0 * CV_PI / 180) - 0.45) / 1.3 * 30), 1);
  EXPECT_EQ(lateral.frame_count(), lateral.natural_frames());
  SynthOptions slower = small_options("walk-left-right", 0);
  slower.speed_mps = 0.65;
  EXPECT_NEAR(SyntheticSource(slower).natural_frames(), 2 * lateral.natural_frames(), 1);
  const SyntheticSource tour(small_options("tour", 0));
  EXPECT_NEAR(tour.natural_frames() / 30.0, 12.0, 1.5);
  EXPECT_EQ(SyntheticSource(small_options("stand-wave", 0)).natural_frames(), 180);
}

TEST(Scenarios, PathsRepeatBeyondTheNaturalLength) {
  SyntheticSource source(small_options("walk-left-right", 0, {64, 48}));
  const std::int64_t n = source.natural_frames();
  source.render(3);
  const capture::GroundTruthRow first = source.ground_truth();
  source.render(n + 3);
  const capture::GroundTruthRow again = source.ground_truth();
  EXPECT_EQ(again.frame, n + 3);
  EXPECT_NEAR(again.time_s, (n + 3) / 30.0, 1e-9);
  EXPECT_NEAR(again[K::kHead].position_m.x, first[K::kHead].position_m.x, 1e-12);
}

TEST(Scenarios, DirectionsUseTheRectifiedLeftCameraFrame) {
  const auto travel = [](const std::string& name) {
    SyntheticSource source(small_options(name, 0, {64, 48}));
    source.render(0);
    const cv::Point3d start = source.ground_truth()[K::kWaist].position_m;
    source.render(source.natural_frames() - 1);
    return source.ground_truth()[K::kWaist].position_m - start;
  };
  EXPECT_GT(travel("walk-left-right").x, 3.0);
  EXPECT_LT(travel("walk-right-left").x, -3.0);
  const cv::Point3d toward = travel("walk-toward");
  EXPECT_LT(toward.z, -2.5);
  EXPECT_LT(std::abs(toward.x), 0.2);
  EXPECT_GT(travel("walk-away").z, 2.5);
  const cv::Point3d diagonal = travel("walk-diagonal");
  EXPECT_GT(diagonal.x, 2.0);
  EXPECT_GT(diagonal.z, 2.0);
}

TEST(Scenarios, TowardAndAwayStayBetweenTheNearAndFarLimits) {
  SyntheticSource source(small_options("walk-toward", 0, {64, 48}));
  double nearest = 1e9, farthest = 0;
  for (std::int64_t i = 0; i < source.natural_frames(); i += 4) {
    source.render(i);
    nearest = std::min(nearest, source.ground_truth()[K::kWaist].position_m.z);
    farthest = std::max(farthest, source.ground_truth()[K::kWaist].position_m.z);
  }
  EXPECT_GT(nearest, 2.7);
  EXPECT_LT(farthest, 6.1);
}

TEST(Scenarios, LateralPassesKeepTheWholeBodyInTheImage) {
  SyntheticSource source(small_options("walk-left-right", 0));
  for (std::int64_t i = 0; i < source.natural_frames(); i += 5) {
    source.render(i);
    const cv::Mat labels = source.left_labels();
    const cv::Rect box = cv::boundingRect(labels > 0);
    EXPECT_GT(box.x, 0) << i;
    EXPECT_LT(box.x + box.width, labels.cols) << i;
    EXPECT_GT(box.y, 0) << i;
    EXPECT_LT(box.y + box.height, labels.rows) << i;
  }
}

TEST_F(TempFolders, SameOptionsGiveByteIdenticalRecordingsAndAnotherSeedDiffers) {
  SynthOptions o = small_options("walk-left-right", 5);
  const SynthSummary first = generate_recording(o, root_ / "a");
  generate_recording(o, root_ / "b");
  o.seed = 2;
  generate_recording(o, root_ / "c");
  EXPECT_EQ(first.frames, 5);
  EXPECT_NEAR(first.duration_s, 5.0 / 30.0, 1e-12);
  EXPECT_EQ(first.scenario, "walk-left-right");
  for (const char* file : {"stereo.avi", "recording.json", "calibration.yml", "groundtruth.csv"}) {
    const std::string a = read_bytes(root_ / "a" / file), b = read_bytes(root_ / "b" / file);
    ASSERT_FALSE(a.empty()) << file;
    EXPECT_TRUE(a == b) << file << " differs between two identical runs";
  }
  EXPECT_NE(read_bytes(root_ / "a" / "stereo.avi"), read_bytes(root_ / "c" / "stereo.avi"));
  EXPECT_NE(read_bytes(root_ / "a" / "groundtruth.csv"), read_bytes(root_ / "c" / "groundtruth.csv"));
}

TEST(SyntheticSource, PixelsDoNotDependOnTheThreadCount) {
  const int threads = cv::getNumThreads();
  const auto render = [] {
    SyntheticSource source(small_options("clutter", 0));
    return source.render(40);
  };
  const core::StereoFrame several = render();  // OpenCV's default pool
  cv::setNumThreads(1);
  const core::StereoFrame one = render();
  cv::setNumThreads(threads);
  EXPECT_EQ(cv::norm(one.left, several.left, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(one.right, several.right, cv::NORM_INF), 0.0);
}

TEST_F(TempFolders, RecordingFolderFollowsDesignSection3) {
  const SynthOptions o = small_options("turn", 4);
  generate_recording(o, root_);
  const capture::RecordingInfo info = capture::load_recording_info(root_);
  EXPECT_EQ(info.eye_size, o.size);
  EXPECT_EQ(info.frames, 4);
  EXPECT_EQ(info.source, "synth turn seed 1");
  const stereo::StereoCalibration loaded = stereo::load_calibration(root_ / "calibration.yml");
  const stereo::StereoCalibration exact = make_stereo_rig(o.size).calibration;
  EXPECT_LT(cv::norm(loaded.K1, exact.K1), 1e-12);
  EXPECT_LT(cv::norm(loaded.D2, exact.D2), 1e-15);
  EXPECT_LT(cv::norm(loaded.R, exact.R), 1e-15);
  EXPECT_LT(cv::norm(loaded.T, exact.T), 1e-15);
  const std::vector<capture::GroundTruthRow> rows = capture::load_groundtruth(root_ / "groundtruth.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[3].frame, 3);
  EXPECT_EQ(rows[3].person, 0);
  capture::RecordingSource player(root_);
  int frames = 0;
  while (const auto frame = player.next()) {
    EXPECT_EQ(frame->left.size(), o.size);
    ++frames;
  }
  EXPECT_EQ(frames, 4);
}

TEST(GroundTruth, JointsProjectOntoTheirBodyPartsInTheRectifiedImage) {
  SyntheticSource source(small_options("walk-toward", 0, {320, 240}));
  for (const std::int64_t i : {std::int64_t{0}, std::int64_t{30}}) {
    source.render(i);
    const capture::GroundTruthRow& truth = source.ground_truth();
    const cv::Mat labels = rectified_labels(source);
    const capture::GroundTruthJoint& head = truth[K::kHead];
    ASSERT_TRUE(head.visible);
    EXPECT_EQ(labels.at<std::uint8_t>(cvRound(head.pixel.y), cvRound(head.pixel.x)),
              static_cast<std::uint8_t>(BodyPart::kHead));
    const capture::GroundTruthJoint& waist = truth[K::kWaist];
    const std::uint8_t waist_label = labels.at<std::uint8_t>(cvRound(waist.pixel.y), cvRound(waist.pixel.x));
    EXPECT_TRUE(waist_label == static_cast<std::uint8_t>(BodyPart::kPelvis) ||
                waist_label == static_cast<std::uint8_t>(BodyPart::kAbdomen))
        << static_cast<int>(waist_label);
    for (const capture::GroundTruthJoint& joint : truth.joints) {
      // x, y, z reproject to u, v with the rectified geometry.
      const cv::Point2d reprojected = source.rectified_geometry().project(joint.position_m);
      EXPECT_LT(cv::norm(reprojected - joint.pixel), 1e-9);
      if (joint.visible) {
        // Within a pixel of the joint's projection there is body: nearest-neighbour remapping and rounding
        // can step off a thin limb's edge by one pixel.
        const cv::Rect around(cvRound(joint.pixel.x) - 1, cvRound(joint.pixel.y) - 1, 3, 3);
        EXPECT_GT(cv::countNonZero(labels(around & cv::Rect(0, 0, labels.cols, labels.rows))), 0)
            << &joint - truth.joints.data();
      }
    }
  }
}

TEST(GroundTruth, FeetStayNearTheFloorAndTheBodyHasItsHeight) {
  for (const std::uint64_t seed : {1, 2, 3}) {
    SynthOptions o = small_options("walk-left-right", 0, {64, 48});
    o.seed = seed;
    SyntheticSource source(o);
    EXPECT_GE(source.body_height_m(), 1.6);
    EXPECT_LE(source.body_height_m(), 1.9);
    for (std::int64_t i = 0; i < source.natural_frames(); i += 3) {
      source.render(i);
      const capture::GroundTruthRow& t = source.ground_truth();
      const double floor_y = kCameraHeightM;
      const double left = floor_y - world_of(t[K::kFootLeft].position_m, source)[1];
      const double right = floor_y - world_of(t[K::kFootRight].position_m, source)[1];
      EXPECT_GT(std::min(left, right), 0.02) << i;
      EXPECT_LT(std::min(left, right), 0.11) << i;  // one foot is down (flat: about 0.03 H)
      EXPECT_LT(std::max(left, right), 0.35) << i;
      const double head = floor_y - world_of(t[K::kHead].position_m, source)[1];
      EXPECT_NEAR(head, 0.935 * source.body_height_m(), 0.06) << i;
    }
  }
}

TEST(GroundTruth, FarSideFootIsSometimesButNotAlwaysOccluded) {
  SyntheticSource source(small_options("walk-left-right", 0));
  int far_hidden = 0, near_hidden = 0, frames = 0;
  while (source.next()) {
    const capture::GroundTruthRow& t = source.ground_truth();
    // Walking to +x the person's left side faces away from the camera.
    far_hidden += t[K::kFootLeft].visible ? 0 : 1;
    near_hidden += t[K::kFootRight].visible ? 0 : 1;
    EXPECT_TRUE(t[K::kHead].visible);
    EXPECT_FALSE(t[K::kHipLeft].visible);  // behind the pelvis
    ++frames;
  }
  EXPECT_GT(far_hidden, 0);
  EXPECT_LT(far_hidden, frames);
  EXPECT_LT(near_hidden, far_hidden);
}

TEST(GroundTruth, JointsOutsideTheImageAreNotVisible) {
  SynthOptions o = small_options("walk-toward", 0, {320, 180});  // 16:9: the feet leave the view up close
  SyntheticSource source(o);
  source.render(source.natural_frames() - 1);
  const capture::GroundTruthRow& t = source.ground_truth();
  EXPECT_GT(t[K::kFootLeft].pixel.y, 179.0);
  EXPECT_FALSE(t[K::kFootLeft].visible);
  EXPECT_TRUE(t[K::kHead].visible);
}

// After rectifying with the written calibration, SAD block matching (StereoBM 9x9) finds the person's depth.
TEST(Rectification, StereoMatchingAtTheWaistGivesTheGroundTruthDepth) {
  const stereo::StereoOptions options;  // the report's 9x9 SAD
  stereo::Matcher matcher(options);
  for (const char* scenario : {"stand-wave", "walk-toward", "walk-away", "walk-left-right"}) {
    SyntheticSource source(small_options(scenario, 0, {320, 240}));
    const core::StereoFrame frame = source.render(20);
    const stereo::Rectifier rectifier(source.calibration());
    cv::Mat left, right, left_grey, right_grey, disparity;
    rectifier.rectify(frame.left, frame.right, left, right);
    cv::cvtColor(left, left_grey, cv::COLOR_BGR2GRAY);
    cv::cvtColor(right, right_grey, cv::COLOR_BGR2GRAY);
    matcher.compute(left_grey, right_grey, disparity);
    const capture::GroundTruthJoint& waist = source.ground_truth()[K::kWaist];
    std::vector<double> samples;
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) {
        const short d = disparity.at<short>(cvRound(waist.pixel.y) + dy, cvRound(waist.pixel.x) + dx);
        if (d > 0) samples.push_back(d / 16.0);
      }
    }
    ASSERT_GE(samples.size(), 13u) << scenario;  // dense matches on the textured body
    std::nth_element(samples.begin(), samples.begin() + samples.size() / 2, samples.end());
    const double depth_m = source.rectified_geometry().depth_at_disparity(samples[samples.size() / 2]);
    if (std::string(scenario) == "walk-left-right") {
      // Seen from the side the pelvis surface is half a hip width in front of the waist joint.
      EXPECT_LT(depth_m, waist.position_m.z) << scenario;
      EXPECT_GT(depth_m, waist.position_m.z - 0.25) << scenario;
    } else {
      EXPECT_NEAR(depth_m, waist.position_m.z, 0.05 * waist.position_m.z) << scenario;
    }
  }
}

TEST(SyntheticSource, LoopsForeverWhenAsked) {
  SyntheticSource source(small_options("walk-away", 2, {64, 48}), true);
  EXPECT_EQ(source.info().frame_count, 0);
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(source.next().has_value());
  EXPECT_EQ(source.ground_truth().frame, 4);
}

TEST(SyntheticSource, IlluminationJumpsInTheClutterScenario) {
  SyntheticSource source(small_options("clutter", 0, {160, 120}));
  const std::int64_t n = source.natural_frames();
  const double before = cv::mean(source.render(n / 2 - 2).left)[1];
  const double after = cv::mean(source.render(n / 2 + 2).left)[1];
  EXPECT_GT(after, 1.2 * before);
  EXPECT_GT(cv::countNonZero(source.left_labels() == kPropLabel), 20);  // the moving box is in view
}

// Mean grey level of the left image over the pixels of a mask.
double mean_grey(const cv::Mat& bgr, const cv::Mat& mask) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  return cv::mean(grey, mask)[0];
}

TEST(SyntheticSource, ShadowDarkensTheFloorBesideTheFeetInBothCameras) {
  // The shadow scenario's floor next to the feet (on the side away from the lamp, image right) is much darker
  // than with no person there; the shadow is background (label 0), not part of the person.
  SyntheticSource shadow(small_options("shadow", 0, {320, 240}));
  const std::int64_t middle = shadow.natural_frames() / 2;
  const core::StereoFrame frame = shadow.render(middle);
  const cv::Mat labels = shadow.left_labels().clone();
  const cv::Rect person = cv::boundingRect(labels > 0);
  // A strip of floor just right of the person's lowest rows.
  const cv::Rect strip(person.x + person.width + 2, person.y + person.height - 8, 25, 6);
  ASSERT_TRUE((strip & cv::Rect(0, 0, 320, 240)) == strip);
  const cv::Mat strip_mask = cv::Mat::zeros(labels.size(), CV_8U);
  strip_mask(strip).setTo(255);
  EXPECT_EQ(cv::countNonZero(labels(strip)), 0);
  // The same floor a few seconds later, when the person is far away from it, is lit.
  const core::StereoFrame later = shadow.render(shadow.natural_frames() - 1);
  const double shadowed = mean_grey(frame.left, strip_mask), lit = mean_grey(later.left, strip_mask);
  EXPECT_LT(shadowed, 0.6 * lit) << shadowed << " " << lit;
  // The right camera sees it too, a few pixels to the left (the disparity of the floor there).
  const cv::Rect right_strip = strip - cv::Point(8, 0);
  const cv::Mat right_mask = cv::Mat::zeros(labels.size(), CV_8U);
  right_mask(right_strip).setTo(255);
  EXPECT_LT(mean_grey(frame.right, right_mask), 0.7 * mean_grey(later.right, right_mask));
  // Other scenarios cast no shadow: the same strip is as bright with the person there as without.
  SyntheticSource plain(small_options("walk-left-right", 0, {320, 240}));
  const double plain_near = mean_grey(plain.render(middle).left, strip_mask);
  const double plain_far = mean_grey(plain.render(plain.natural_frames() - 1).left, strip_mask);
  EXPECT_GT(plain_near, 0.85 * plain_far);
}

TEST(Scenarios, NearWallWalksBetweenPointSixAndPointThreeMetresFromTheBackWall) {
  const Scenario near_wall("near-wall", 3.5, 1.3);
  const Room room = near_wall.room(kCameraHeightM);
  EXPECT_NEAR(room.back_z_m, 3.5 + 0.6, 1e-12);
  EXPECT_DOUBLE_EQ(Scenario("walk-left-right", 3.5, 1.3).room(kCameraHeightM).back_z_m, Room{}.back_z_m);
  const GaitModel gait(make_body_shape(1.75, 1.0), 1.3);
  const double start_gap = room.back_z_m - near_wall.person_at(0.0, gait).position_xz.y;
  const double end_gap = room.back_z_m - near_wall.person_at(near_wall.duration_s(), gait).position_xz.y;
  EXPECT_NEAR(start_gap, 0.6, 0.02);
  EXPECT_NEAR(end_gap, 0.3, 0.02);
  // The person is in view in front of the wall.
  SyntheticSource source(small_options("near-wall", 0, {160, 120}));
  source.render(source.natural_frames() / 2);
  EXPECT_GT(cv::countNonZero(source.left_labels()), 50);
}

}  // namespace
}  // namespace smc::synth
