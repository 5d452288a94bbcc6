// The frame's quality measures and their combination, the limb-length consistency in the joints'
// confidences, and the model level chosen from them (pose/frame_quality.h), on a hand-made silhouette and
// skeleton.
#include "pose/frame_quality.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "unit/segment/test_geometry.h"

namespace smc::pose {
namespace {

using core::Keypoint;

constexpr double kFrameS = 1.0 / 30;
constexpr double kDisparityPx = 10.0;  // 2.95 m with the test rig

segment::Silhouette box_person(const cv::Rect& box) {
  segment::Silhouette s;
  s.found = true;
  s.mask = cv::Mat::zeros(240, 320, CV_8UC1);
  s.mask(box).setTo(255);
  s.bbox = box;
  s.area_px = box.area();
  s.com_px = (box.tl() + box.br()) * 0.5;
  s.disparity_px = kDisparityPx;
  s.depth_m = test::kFocalPx * test::kBaselineM / kDisparityPx;
  return s;
}

void place(core::Skeleton& s, Keypoint k, const cv::Point2d& pixel) {
  core::KeypointEstimate& e = s[k];
  e.found = true;
  e.pixel = pixel;
  e.position_m = {0, 0, 2.95};
  e.depth = core::DepthSource::kDirect;
  e.confidence = 1.0;
  e.track = core::TrackState::kFiltered;
  e.innovation = 0.1;
}

// A level-5 skeleton standing in a 40 x 160 px box; foot_left_offset moves the left foot.
core::Skeleton level5(const cv::Point2d& foot_left_offset = {}) {
  core::Skeleton s;
  s.model_level = 5;
  place(s, Keypoint::kHead, {160, 50});
  place(s, Keypoint::kNeck, {160, 70});
  place(s, Keypoint::kWaist, {160, 120});
  place(s, Keypoint::kHipLeft, {152, 120});
  place(s, Keypoint::kHipRight, {168, 120});
  place(s, Keypoint::kFootLeft, cv::Point2d(150, 195) + foot_left_offset);
  place(s, Keypoint::kFootRight, {170, 195});
  return s;
}

class FrameQualityTest : public ::testing::Test {
 protected:
  stereo::RectifiedGeometry geometry_ = test::make_geometry();
  stereo::StereoOptions stereo_;
  cv::Mat disparity_ = test::constant_disparity({320, 240}, kDisparityPx);
  const cv::Rect box_{140, 40, 40, 160};

  // Feeds `frames` steady frames so that the running estimates have a history.
  void settle(FrameQuality& quality, int frames, double& time_s) {
    for (int i = 0; i < frames; ++i, time_s += kFrameS) {
      core::Skeleton s = level5();
      quality.apply(s, box_person(box_), disparity_, time_s);
    }
  }
};

TEST(FrameQualityMeasures, RatioScoreIsOneWhenEqualAndZeroAtHalfOrDouble) {
  EXPECT_DOUBLE_EQ(ratio_score(100, 100), 1.0);
  EXPECT_DOUBLE_EQ(ratio_score(50, 100), 0.0);
  EXPECT_DOUBLE_EQ(ratio_score(200, 100), 0.0);
  EXPECT_DOUBLE_EQ(ratio_score(75, 100), 0.5);
  EXPECT_DOUBLE_EQ(ratio_score(0, 100), 0.0);
}

TEST(FrameQualityMeasures, LengthConsistencyFallsLinearlyToTheTolerance) {
  EXPECT_DOUBLE_EQ(length_consistency(1.0, 1.0, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(length_consistency(1.25, 1.0, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(length_consistency(0.75, 1.0, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(length_consistency(3.0, 1.0, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(length_consistency(3.0, 0.0, 0.5), 1.0);  // no reference yet
}

TEST(FrameQualityMeasures, DisparityDensityCountsValidDisparitiesInsideTheMask) {
  cv::Mat disparity(10, 10, CV_16SC1, cv::Scalar(-16));
  disparity(cv::Rect(0, 0, 5, 10)).setTo(test::to_fixed(8.0));
  cv::Mat mask = cv::Mat::zeros(10, 10, CV_8UC1);
  mask(cv::Rect(0, 0, 10, 4)).setTo(255);  // 40 pixels, 20 of them with a disparity
  EXPECT_DOUBLE_EQ(disparity_density(disparity, mask, 1), 0.5);
  EXPECT_TRUE(std::isnan(disparity_density(disparity, cv::Mat::zeros(10, 10, CV_8UC1), 1)));
}

TEST(FrameQualityMeasures, CombinationMultipliesTheSilhouetteByTheAgreement) {
  EXPECT_DOUBLE_EQ(combined_quality(FrameMeasures{}), 1.0);  // nothing known: nothing against the frame
  FrameMeasures m;
  m.area = 0.5;
  m.compactness = 1.0;
  m.disparity = 0.8;
  m.consistency = 1.0;
  m.limbs = 0.5;
  EXPECT_DOUBLE_EQ(combined_quality(m), 0.5 * 0.8 * 0.75);
}

TEST_F(FrameQualityTest, ASteadyFrameScoresHighAndKeepsEveryJoint) {
  FrameQuality quality(PoseOptions{}, stereo_, geometry_);
  double t = 0;
  settle(quality, 10, t);
  core::Skeleton s = level5();
  const FrameMeasures m = quality.apply(s, box_person(box_), disparity_, t);
  EXPECT_DOUBLE_EQ(m.area, 1.0);
  EXPECT_DOUBLE_EQ(m.compactness, 1.0);
  EXPECT_DOUBLE_EQ(m.disparity, 1.0);
  EXPECT_NEAR(m.consistency, 0.9, 1e-9);
  EXPECT_DOUBLE_EQ(m.limbs, 1.0);
  EXPECT_DOUBLE_EQ(m.in_view, 1.0);
  EXPECT_NEAR(s.quality, 0.95, 1e-9);
  EXPECT_EQ(s.model_level, 5);
  for (const Keypoint k : core::keypoints_of_level(5)) {
    EXPECT_TRUE(s[k].found) << core::name_of(k);
    EXPECT_DOUBLE_EQ(s[k].confidence, 1.0) << core::name_of(k);
  }
}

TEST(FrameQualityMeasures, CutOffCountsTheSilhouettesStretchAlongTheMatchableAreasEdges) {
  // A 9x9 window at 320x240: a surface at disparity 31 (the range's largest) has disparities from column 35
  // to 315 and row 4 to 235; one at 10.2 from column 15 (its match is inside the right image from column 11).
  const cv::Rect matchable = stereo::matchable_area({320, 240}, stereo::StereoOptions{}, 31.0);
  EXPECT_EQ(matchable, cv::Rect(35, 4, 281, 232));
  EXPECT_EQ(stereo::matchable_area({320, 240}, stereo::StereoOptions{}, 10.2), cv::Rect(15, 4, 301, 232));
  EXPECT_EQ(stereo::matchable_area({320, 240}, stereo::StereoOptions{}, 99.0), matchable);
  cv::Mat mask = cv::Mat::zeros(240, 320, CV_8UC1);
  const cv::Rect inside(100, 40, 40, 160);
  mask(inside).setTo(255);
  EXPECT_EQ(cut_off_px(mask, inside, matchable), 0);
  // A person walking in from the left: the segmentation stops where the disparities do, 60 rows along it.
  const cv::Rect entering(35, 40, 30, 160);
  mask.setTo(0);
  mask(entering).setTo(255);
  mask(cv::Rect(35, 40, 10, 100)).setTo(0);  // only the lower 60 rows reach the edge
  EXPECT_EQ(cut_off_px(mask, entering, matchable), 60);
  // The right edge, and the top edge (counted in columns).
  mask.setTo(0);
  mask(cv::Rect(290, 40, 25, 160)).setTo(255);
  EXPECT_EQ(cut_off_px(mask, cv::Rect(290, 40, 25, 160), matchable), 160);
  mask.setTo(0);
  mask(cv::Rect(150, 4, 30, 160)).setTo(255);
  EXPECT_EQ(cut_off_px(mask, cv::Rect(150, 4, 30, 160), matchable), 30);
}

TEST_F(FrameQualityTest, APersonHalfBeyondTheDisparitiesLowersTheQualityAndTheConfidences) {
  FrameQuality quality(PoseOptions{}, stereo_, geometry_);
  double t = 0;
  settle(quality, 10, t);
  // At column 35, where the matcher's range once ended, a person at disparity 10 is wholly in view.
  core::Skeleton at_35 = level5();
  EXPECT_DOUBLE_EQ(quality.apply(at_35, box_person(cv::Rect(35, 40, 40, 160)), disparity_, t).in_view, 1.0);
  t += kFrameS;
  // The same silhouette, moved onto the matchable area's left edge (column 14 at disparity 10) over half its
  // height.
  const cv::Rect edge_box(14, 40, 40, 160);
  segment::Silhouette cut = box_person(edge_box);
  cut.mask(cv::Rect(14, 40, 5, 80)).setTo(0);
  cut.area_px = cv::countNonZero(cut.mask);
  core::Skeleton s = level5();
  const FrameMeasures m = quality.apply(s, cut, disparity_, t);
  EXPECT_NEAR(m.in_view, 0.5, 1e-9);
  EXPECT_LT(s.quality, 0.5);
  EXPECT_NEAR(s[Keypoint::kHead].confidence, 0.5, 1e-9);
  EXPECT_TRUE(s[Keypoint::kHead].found);
  // Wholly along the edge the quality is 0, and the confidences fall to 0.3 of what they were, not to 0: the
  // head and trunk of a person whose leading limbs are cut are still right, and stay.
  core::Skeleton along = level5();
  const FrameMeasures all_cut = quality.apply(along, box_person(edge_box), disparity_, t + kFrameS);
  EXPECT_DOUBLE_EQ(all_cut.in_view, 0.0);
  EXPECT_DOUBLE_EQ(along.quality, 0.0);
  EXPECT_TRUE(along[Keypoint::kHead].found);
  EXPECT_NEAR(along[Keypoint::kHead].confidence, 0.3, 1e-9);
}

TEST_F(FrameQualityTest, AShortSliverAtTheEdgeIsALimbInViewAndKeepsOnlyItsCentre) {
  PoseOptions options;
  options.model_level = 6;  // even an explicit level: the model would be built from an arm
  FrameQuality quality(options, stereo_, geometry_);
  double t = 0;
  settle(quality, 10, t);
  // 40 px tall at 2.95 m: 0.48 m, under min_cut_height_m (1.0), on the matchable area's left edge (column 14).
  const cv::Rect sliver(14, 100, 12, 40);
  core::Skeleton at_edge = level5();
  quality.apply(at_edge, box_person(sliver), disparity_, t);
  EXPECT_EQ(at_edge.model_level, 1);
  EXPECT_TRUE(at_edge[Keypoint::kWaist].found);
  for (const Keypoint k : {Keypoint::kHead, Keypoint::kNeck, Keypoint::kHipLeft, Keypoint::kHipRight,
                           Keypoint::kFootLeft, Keypoint::kFootRight}) {
    EXPECT_FALSE(at_edge[k].found) << core::name_of(k);
  }
  // The same silhouette inside the view (a crouch, a child) is not cut: its joints stay.
  quality.reset();
  t = 0;
  settle(quality, 10, t);
  core::Skeleton inside = level5();
  quality.apply(inside, box_person(cv::Rect(150, 100, 12, 40)), disparity_, t);
  EXPECT_EQ(inside.model_level, 5);
  EXPECT_TRUE(inside[Keypoint::kHead].found);
  // Off (0), the sliver at the edge keeps its model too.
  options.min_cut_height_m = 0.0;
  FrameQuality off(options, stereo_, geometry_);
  core::Skeleton kept = level5();
  off.apply(kept, box_person(sliver), disparity_, 0.0);
  EXPECT_EQ(kept.model_level, 5);
  EXPECT_TRUE(kept[Keypoint::kHead].found);
}

TEST_F(FrameQualityTest, AFootFarFromItsRunningLegLengthIsDroppedAndTheOthersKept) {
  FrameQuality quality(PoseOptions{}, stereo_, geometry_);
  double t = 0;
  settle(quality, 10, t);
  core::Skeleton s = level5({0, -60});  // the leg shortened from 75 to 16 px
  quality.apply(s, box_person(box_), disparity_, t);
  EXPECT_FALSE(s[Keypoint::kFootLeft].found);
  EXPECT_EQ(s.model_level, 5);
  for (const Keypoint k : {Keypoint::kHead, Keypoint::kNeck, Keypoint::kWaist, Keypoint::kHipLeft, Keypoint::kHipRight,
                           Keypoint::kFootRight}) {
    EXPECT_TRUE(s[k].found) << core::name_of(k);
  }
}

TEST_F(FrameQualityTest, AnExplicitLevelDropsTheJointButKeepsTheLevel) {
  PoseOptions options;
  options.model_level = 5;
  FrameQuality quality(options, stereo_, geometry_);
  double t = 0;
  settle(quality, 10, t);
  core::Skeleton s = level5({0, -60});
  quality.apply(s, box_person(box_), disparity_, t);
  EXPECT_FALSE(s[Keypoint::kFootLeft].found);
  EXPECT_TRUE(s[Keypoint::kFootRight].found);
  EXPECT_EQ(s.model_level, 5);
}

TEST_F(FrameQualityTest, ASmallLimbDeviationOnlyLowersTheConfidence) {
  FrameQuality quality(PoseOptions{}, stereo_, geometry_);
  double t = 0;
  settle(quality, 10, t);
  core::Skeleton s = level5({0, -10});
  quality.apply(s, box_person(box_), disparity_, t);
  ASSERT_TRUE(s[Keypoint::kFootLeft].found);
  EXPECT_LT(s[Keypoint::kFootLeft].confidence, 0.9);
  EXPECT_GT(s[Keypoint::kFootLeft].confidence, 0.5);
  EXPECT_DOUBLE_EQ(s[Keypoint::kFootRight].confidence, 1.0);
  EXPECT_EQ(s.model_level, 5);
}

TEST_F(FrameQualityTest, APoorSilhouetteLowersAutoToLevelThree) {
  PoseOptions options;
  options.min_frame_quality = 0.2;
  FrameQuality quality(options, stereo_, geometry_);
  double t = 0;
  settle(quality, 10, t);
  // The same box, with no disparity in it and most of the mask lost: a frame whose model is not to be trusted.
  segment::Silhouette poor = box_person(box_);
  poor.mask(cv::Rect(box_.x, box_.y + 20, box_.width, box_.height - 40)).setTo(0);
  poor.area_px = cv::countNonZero(poor.mask);
  const cv::Mat no_disparity = test::constant_disparity({320, 240}, 0.0);
  core::Skeleton s = level5();
  const FrameMeasures m = quality.apply(s, poor, no_disparity, t);
  EXPECT_DOUBLE_EQ(m.disparity, 0.0);
  EXPECT_LT(s.quality, options.min_frame_quality);
  EXPECT_EQ(s.model_level, 3);
  EXPECT_FALSE(s[Keypoint::kFootLeft].found);
  EXPECT_FALSE(s[Keypoint::kHipLeft].found);
  EXPECT_TRUE(s[Keypoint::kNeck].found);
  ASSERT_TRUE(s[Keypoint::kLowerEnd].found);  // level 3's lower bone end, from the silhouette
  EXPECT_DOUBLE_EQ(s[Keypoint::kLowerEnd].pixel.y, box_.y + box_.height - 1);
  EXPECT_NEAR(s[Keypoint::kLowerEnd].pixel.x, 159.5, 1e-9);
}

TEST_F(FrameQualityTest, ThePoorSilhouetteKeepsItsLevelWhenLoweringIsOff) {
  FrameQuality quality(PoseOptions{}, stereo_, geometry_);  // min_frame_quality 0 by default
  double t = 0;
  settle(quality, 10, t);
  segment::Silhouette poor = box_person(box_);
  poor.mask(cv::Rect(box_.x, box_.y + 20, box_.width, box_.height - 40)).setTo(0);
  poor.area_px = cv::countNonZero(poor.mask);
  core::Skeleton s = level5();
  quality.apply(s, poor, test::constant_disparity({320, 240}, 0.0), t);
  EXPECT_EQ(s.model_level, 5);
}

TEST_F(FrameQualityTest, AJumpInTheTrackLowersTheConsistency) {
  FrameQuality quality(PoseOptions{}, stereo_, geometry_);
  double t = 0;
  settle(quality, 10, t);
  core::Skeleton s = level5();
  for (const Keypoint k : core::keypoints_of_level(5)) s[k].innovation = 1.5;  // beyond the gate
  const FrameMeasures m = quality.apply(s, box_person(box_), disparity_, t);
  EXPECT_DOUBLE_EQ(m.consistency, 0.0);
  EXPECT_NEAR(s.quality, 0.5, 1e-9);
}

TEST_F(FrameQualityTest, AGapInTimeRestartsTheRunningEstimates) {
  FrameQuality quality(PoseOptions{}, stereo_, geometry_);
  double t = 0;
  settle(quality, 10, t);
  core::Skeleton s = level5({0, -60});
  quality.apply(s, box_person(box_), disparity_, t + 2.0);  // no reference after the gap
  EXPECT_TRUE(s[Keypoint::kFootLeft].found);
  EXPECT_EQ(s.model_level, 5);
}

TEST(FrameQualityOptions, ValidationNamesTheField) {
  PoseOptions options;
  options.min_joint_confidence = 1.5;
  const std::vector<std::string> errors = options.validate();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors.front().find("pose.min_joint_confidence"), std::string::npos);
}

}  // namespace
}  // namespace smc::pose
