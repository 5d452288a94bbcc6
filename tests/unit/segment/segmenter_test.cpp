#include "segment/segmenter.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/check.h"
#include "unit/segment/test_geometry.h"

namespace smc::segment {
namespace {

// A hand-made scene at the product's working size: a textured wall at 3 px disparity, a floor plane below
// the horizon (a level camera 1.2 m up: d = B (v - cy) / h), and a textured rectangle "person" at 8 px
// disparity (3.7 m) standing on the floor, its bottom row where the floor is at 8 px too.
class Scene {
 public:
  static constexpr int kWidth = 40, kHeight = 120, kTop = 80;  // the person: rows 80..199
  static constexpr double kPersonPx = 8.0, kWallPx = 3.0, kCameraHeightM = 1.2;

  // wall_px: the wall's disparity; fattening_px: how far beside the person the SAD window spreads its disparity
  // over the wall.
  explicit Scene(double wall_px = kWallPx, int fattening_px = 0)
      : wall_px_(wall_px),
        fattening_px_(fattening_px),
        geometry_(test::make_geometry()),
        background_(geometry_.image_size, CV_8UC1),
        texture_(kHeight, kWidth, CV_8UC1) {
    cv::RNG rng(11);
    rng.fill(background_, cv::RNG::UNIFORM, 0, 256);
    rng.fill(texture_, cv::RNG::UNIFORM, 0, 256);
  }

  const stereo::RectifiedGeometry& geometry() const { return geometry_; }
  static cv::Rect person_at(int x) { return {x, kTop, kWidth, kHeight}; }

  // Left image with the person at column x, brightness added to every pixel; and the person's extras.
  cv::Mat left(int x, int brightness = 0, const cv::Rect& arm = cv::Rect()) const {
    cv::Mat image = background_.clone();
    texture_.copyTo(image(person_at(x)));
    if (!arm.empty()) image(arm).setTo(255);
    if (brightness != 0) image += cv::Scalar(brightness);  // saturating, like a camera's gain step
    return image;
  }

  cv::Mat disparity(int x, const cv::Rect& arm = cv::Rect()) const {
    cv::Mat d = test::constant_disparity(geometry_.image_size, wall_px_);
    for (int v = 0; v < d.rows; ++v) {
      const double floor_px = geometry_.baseline_m * (v - geometry_.cy) / kCameraHeightM;
      if (floor_px > wall_px_) d.row(v).setTo(test::to_fixed(floor_px));
    }
    const cv::Rect person = person_at(x);
    const cv::Rect fattened(person.x - fattening_px_, person.y, person.width + 2 * fattening_px_, person.height);
    d(fattened &
      cv::Rect(0, 0, d.cols, geometry_.cy + static_cast<int>(wall_px_ * kCameraHeightM / geometry_.baseline_m)))
        .setTo(test::to_fixed(kPersonPx));
    d(person).setTo(test::to_fixed(kPersonPx));
    if (!arm.empty()) d(arm).setTo(test::to_fixed(kPersonPx));
    return d;
  }

 private:
  double wall_px_;
  int fattening_px_;
  stereo::RectifiedGeometry geometry_;
  cv::Mat background_, texture_;
};

// The rows that lie within floor_margin_m (4 cm) of the floor: 1.2 (8 - d_floor) / 8 < 0.04 below row 197.
constexpr int kLowestKeptRow = 197;

void expect_person(const SegmentationResult& result, int x, const char* what) {
  ASSERT_EQ(result.people.size(), 1u) << what;
  const Silhouette& person = result.people[0];
  ASSERT_TRUE(person.found) << what;
  const cv::Rect truth = Scene::person_at(x);
  // Nothing outside the rectangle: neither the floor in the band nor the wall.
  cv::Mat outside = person.mask.clone();
  outside(truth).setTo(0);
  EXPECT_EQ(cv::countNonZero(outside), 0) << what;
  EXPECT_EQ(person.bbox.x, truth.x) << what;
  EXPECT_EQ(person.bbox.width, truth.width) << what;
  EXPECT_EQ(person.bbox.y, truth.y) << what;
  EXPECT_EQ(person.bbox.y + person.bbox.height - 1, kLowestKeptRow) << what;
  EXPECT_EQ(person.area_px, truth.width * (kLowestKeptRow - truth.y + 1)) << what;
  EXPECT_NEAR(person.com_px.x, truth.x + (truth.width - 1) / 2.0, 0.01) << what;
  EXPECT_DOUBLE_EQ(person.disparity_px, Scene::kPersonPx) << what;
  EXPECT_NEAR(person.depth_m, test::kFocalPx * test::kBaselineM / Scene::kPersonPx, 1e-9) << what;
}

// The segmenter with the caller's side of its contract: a double difference that each frame is pushed into
// before segment().
class MotionSegmenter {
 public:
  MotionSegmenter(const SegmentOptions& options, const stereo::RectifiedGeometry& geometry)
      : difference_(options.difference_threshold), segmenter_(options, stereo::StereoOptions{}, geometry) {}

  const SegmentationResult& segment(const cv::Mat& left_gray, const cv::Mat& disparity16) {
    difference_.push(left_gray);
    return segmenter_.segment(left_gray, difference_, disparity16);
  }
  const DoubleFrameDifference& difference() const { return difference_; }

 private:
  DoubleFrameDifference difference_;
  Segmenter segmenter_;
};

SegmentOptions options_with_memory(int frames) {
  SegmentOptions options;
  options.memory_frames = frames;
  return options;
}

TEST(Segmenter, FindsTheMovingRectangleAndExcludesTheFloor) {
  const Scene scene;
  MotionSegmenter segmenter(SegmentOptions{}, scene.geometry());
  for (int frame = 0; frame < 12; ++frame) {
    const int x = 60 + 4 * frame;
    const SegmentationResult& result = segmenter.segment(scene.left(x), scene.disparity(x));
    if (frame < 1) {
      EXPECT_TRUE(result.people.empty()) << "no motion in the first frame";
      continue;
    }
    EXPECT_TRUE(result.floor_valid);
    EXPECT_GT(cv::countNonZero(result.motion_mask), 0);
    expect_person(result, x, "moving");
  }
}

// The disparity of a surface behind_m behind the person (Scene::kPersonPx).
double disparity_behind_the_person(double behind_m) {
  const double focal_baseline_px_m = test::kFocalPx * test::kBaselineM;
  return focal_baseline_px_m / (focal_baseline_px_m / Scene::kPersonPx + behind_m);
}

TEST(Segmenter, NearTheWallTheSilhouetteKeepsToTheMotionNotTheWallsFattenedDisparity) {
  // Report 5.1: the wall 0.4 m behind the person lies in the person's band, and the SAD window spreads the
  // person's disparity 8 px over it on either side, above the wall's foot. The band is cut before the wall, but
  // the fattened strips stay at the person's disparity; the motion, one frame behind (eq. 2.8: the mover where it
  // was in frame n-1, here 4 px to the right), grown by half the SAD window, leaves the left strip out.
  const Scene scene(disparity_behind_the_person(0.4), 8);
  for (const bool trim : {false, true}) {
    SCOPED_TRACE(trim);
    SegmentOptions options;
    options.trim_to_motion_near_background = trim;
    MotionSegmenter segmenter(options, scene.geometry());
    for (int frame = 0; frame < 8; ++frame) {
      const int x = 200 - 4 * frame;
      const SegmentationResult& result = segmenter.segment(scene.left(x), scene.disparity(x));
      if (frame < 2) continue;
      ASSERT_EQ(result.people.size(), 1u) << frame;
      const cv::Rect box = result.people[0].bbox;
      EXPECT_EQ(box.x, trim ? x : x - 8) << frame;
      EXPECT_EQ(box.y, Scene::kTop) << frame;
    }
  }
}

// FramePipeline holds the first frame until the second's difference shows where its mover was: the first
// segment() after a reset then reads the mover's disparity from its own frame.
TEST(Segmenter, TheFirstFrameIsSegmentedOnceTheNextFrameShowsTheMotion) {
  const Scene scene;
  DoubleFrameDifference difference(SegmentOptions{}.difference_threshold);
  Segmenter segmenter(SegmentOptions{}, stereo::StereoOptions{}, scene.geometry());
  difference.push(scene.left(60));
  difference.push(scene.left(64));
  const SegmentationResult& first = segmenter.segment(scene.left(60), difference, scene.disparity(60));
  EXPECT_TRUE(first.floor_valid);
  expect_person(first, 60, "first frame, late");
  expect_person(segmenter.segment(scene.left(64), difference, scene.disparity(64)), 64, "second frame");
}

TEST(Segmenter, AFirstFrameWithoutAFloorWaitsForTheNext) {
  const Scene scene;
  DoubleFrameDifference difference(SegmentOptions{}.difference_threshold);
  Segmenter segmenter(SegmentOptions{}, stereo::StereoOptions{}, scene.geometry());
  cv::Mat no_floor = scene.disparity(60);
  no_floor.rowRange(no_floor.rows / 2, no_floor.rows).setTo(0);  // no disparity where the floor is sampled
  difference.push(scene.left(60));
  difference.push(scene.left(64));
  const SegmentationResult& first = segmenter.segment(scene.left(60), difference, no_floor);
  EXPECT_FALSE(first.floor_valid);
  EXPECT_TRUE(first.people.empty()) << "the floor would join the silhouette";
  difference.push(scene.left(68));
  expect_person(segmenter.segment(scene.left(64), difference, scene.disparity(64)), 64, "second frame");
}

TEST(Segmenter, WithoutFloorRemovalTheFloorInTheBandJoinsThePerson) {
  // The same scene without the floor model shows why it is there: the floor at the feet is at their depth.
  const Scene scene;
  SegmentOptions options;
  options.remove_floor = false;
  MotionSegmenter segmenter(options, scene.geometry());
  const SegmentationResult* result = nullptr;
  for (int frame = 0; frame < 4; ++frame)
    result = &segmenter.segment(scene.left(60 + 4 * frame), scene.disparity(60 + 4 * frame));
  ASSERT_EQ(result->people.size(), 1u);
  EXPECT_GT(result->people[0].bbox.y + result->people[0].bbox.height - 1, 205);
  EXPECT_FALSE(result->floor_valid);
}

TEST(Segmenter, NothingMovingMeansNobody) {
  const Scene scene;
  MotionSegmenter segmenter(SegmentOptions{}, scene.geometry());
  for (int frame = 0; frame < 5; ++frame) {
    EXPECT_TRUE(segmenter.segment(scene.left(100), scene.disparity(100)).people.empty());
  }
}

TEST(Segmenter, KeepsAStationaryPersonForMemoryFramesThenDropsThem) {
  const Scene scene;
  MotionSegmenter segmenter(options_with_memory(5), scene.geometry());
  int x = 60;
  for (int frame = 0; frame < 6; ++frame, x += 4) segmenter.segment(scene.left(x), scene.disparity(x));
  x -= 4;
  // Standing still: d_n is empty from the second still frame on, so only the memory seed finds the person.
  int found = 0;
  for (int frame = 0; frame < 10; ++frame) {
    const SegmentationResult& result = segmenter.segment(scene.left(x), scene.disparity(x));
    if (!result.people.empty()) {
      ++found;
      expect_person(result, x, "still");
    }
  }
  EXPECT_GE(found, 5);
  EXPECT_LE(found, 7);
  EXPECT_TRUE(segmenter.segment(scene.left(x), scene.disparity(x)).people.empty());
}

TEST(Segmenter, SegmentsTheWholeBodyWhenOnlyAnArmMoves) {
  // Report 3.2: the disparity filter segments the whole person even when only part of it moves.
  const Scene scene;
  MotionSegmenter segmenter(SegmentOptions{}, scene.geometry());
  int x = 60;
  for (int frame = 0; frame < 5; ++frame, x += 4) segmenter.segment(scene.left(x), scene.disparity(x));
  x -= 4;
  for (int frame = 0; frame < 8; ++frame) {
    const cv::Rect arm(x + Scene::kWidth, 120 + (frame % 2) * 12, 8, 10);  // waving beside the body
    const SegmentationResult& result = segmenter.segment(scene.left(x, 0, arm), scene.disparity(x, arm));
    ASSERT_EQ(result.people.size(), 1u) << frame;
    const cv::Rect box = result.people[0].bbox;
    EXPECT_EQ(box.x, x) << frame;
    EXPECT_EQ(box.y, Scene::kTop) << frame;
    EXPECT_EQ(box.y + box.height - 1, kLowestKeptRow) << frame;
    EXPECT_GE(box.x + box.width, x + Scene::kWidth) << frame;
  }
}

TEST(Segmenter, NearTheWallAWavingArmStillKeepsTheWholeBody) {
  // Only the arm moves: the motion cannot bound the silhouette, and the disparity filter alone keeps the body.
  const Scene scene(disparity_behind_the_person(0.4));
  MotionSegmenter segmenter(SegmentOptions{}, scene.geometry());
  int x = 60;
  for (int frame = 0; frame < 5; ++frame, x += 4) segmenter.segment(scene.left(x), scene.disparity(x));
  x -= 4;
  for (int frame = 0; frame < 6; ++frame) {
    const cv::Rect arm(x + Scene::kWidth, 120 + (frame % 2) * 12, 8, 10);
    const SegmentationResult& result = segmenter.segment(scene.left(x, 0, arm), scene.disparity(x, arm));
    ASSERT_EQ(result.people.size(), 1u) << frame;
    const cv::Rect box = result.people[0].bbox;
    EXPECT_EQ(box.x, x) << frame;
    EXPECT_EQ(box.y, Scene::kTop) << frame;
    EXPECT_GE(box.y + box.height - 1, Scene::kTop + Scene::kHeight - 10) << frame;
  }
}

TEST(Segmenter, TheFirstStepsSegmentTheWholeBodyWhenOnlyTheLegsMove) {
  // A person first seen starting to walk (or walking away, the upper body barely changing in the image): only
  // the lowest 30 rows move. The window around that motion alone would stop 10 rows above it; it reaches up a
  // tall person's height at the mover's depth, so the whole body is segmented from the first frame.
  const Scene scene;
  MotionSegmenter segmenter(SegmentOptions{}, scene.geometry());
  const int x = 60;
  const cv::Rect legs(x, Scene::kTop + Scene::kHeight - 30, Scene::kWidth, 30);
  cv::RNG rng(5);
  bool found = false;
  for (int frame = 0; frame < 4 && !found; ++frame) {
    cv::Mat left = scene.left(x);
    rng.fill(left(legs), cv::RNG::UNIFORM, 0, 256);  // the legs' texture changes every frame: motion there only
    const SegmentationResult& result = segmenter.segment(left, scene.disparity(x));
    if (result.people.empty()) continue;
    found = true;
    const cv::Rect box = result.people[0].bbox;
    EXPECT_EQ(box.y, Scene::kTop) << frame;
    EXPECT_EQ(box.x, x) << frame;
    EXPECT_EQ(box.y + box.height - 1, kLowestKeptRow) << frame;
  }
  EXPECT_TRUE(found);
}

TEST(Segmenter, KeepsTheBodyWhenOnlyADetachedArmOverlapsTheMotion) {
  // The waving arm is cut off from the body by a disparity gap: the component that overlaps the motion is
  // the arm alone, and the remembered body is kept with it.
  const Scene scene;
  MotionSegmenter segmenter(SegmentOptions{}, scene.geometry());
  int x = 60;
  for (int frame = 0; frame < 5; ++frame, x += 4) segmenter.segment(scene.left(x), scene.disparity(x));
  x -= 4;
  for (int frame = 0; frame < 8; ++frame) {
    const cv::Rect arm(x + Scene::kWidth + 4, 100 + (frame % 2) * 3, 8, 30);  // 4 px away from the body
    const SegmentationResult& result = segmenter.segment(scene.left(x, 0, arm), scene.disparity(x, arm));
    ASSERT_EQ(result.people.size(), 1u) << frame;
    const Silhouette& person = result.people[0];
    EXPECT_EQ(person.bbox.x, x) << frame;
    EXPECT_EQ(person.bbox.y, Scene::kTop) << frame;
    EXPECT_EQ(cv::countNonZero(person.mask(Scene::person_at(x))), Scene::kWidth * (kLowestKeptRow - Scene::kTop + 1))
        << frame;
  }
}

TEST(Segmenter, RecoversWithinAFewFramesAfterABrightnessStep) {
  const Scene scene;
  MotionSegmenter segmenter(SegmentOptions{}, scene.geometry());
  int x = 60;
  for (int frame = 0; frame < 5; ++frame, x += 4) segmenter.segment(scene.left(x), scene.disparity(x));
  // A gain ramp over two frames (+30, +60): at its second frame both differences cover the whole image,
  // a "motion" of nearly every pixel, which is rejected in favour of the remembered person.
  int missed = 0;
  for (int frame = 0; frame < 8; ++frame, x += 4) {
    const int brightness = frame == 0 ? 30 : 60;
    const SegmentationResult& result = segmenter.segment(scene.left(x, brightness), scene.disparity(x));
    if (result.people.empty()) {
      ++missed;
      continue;
    }
    if (frame >= 3) expect_person(result, x, "after the step");
  }
  EXPECT_LE(missed, 2);
}

TEST(Segmenter, RecoversAfterASingleBrightnessStep) {
  const Scene scene;
  MotionSegmenter segmenter(SegmentOptions{}, scene.geometry());
  int x = 60;
  for (int frame = 0; frame < 5; ++frame, x += 4) segmenter.segment(scene.left(x), scene.disparity(x));
  for (int frame = 0; frame < 6; ++frame, x += 4) {
    const SegmentationResult& result = segmenter.segment(scene.left(x, 50), scene.disparity(x));
    if (frame >= 2) expect_person(result, x, "after a step");
  }
}

TEST(Segmenter, ResultMasksReuseTheirBuffersAndHoldOnlyTheCurrentFrame) {
  // Issue 7, no per-frame allocation: the person's mask is one buffer rewritten each frame and the motion mask a
  // header of the caller's difference, so a consumer that keeps a mask past the next frame must clone it.
  const Scene scene;
  MotionSegmenter segmenter(SegmentOptions{}, scene.geometry());
  const unsigned char* mask_data = nullptr;
  for (int frame = 0; frame < 8; ++frame) {
    const int x = 60 + 4 * frame;
    const SegmentationResult& result = segmenter.segment(scene.left(x), scene.disparity(x));
    if (frame < 2) continue;
    EXPECT_EQ(result.motion_mask.data, segmenter.difference().motion().data) << frame;
    ASSERT_EQ(result.people.size(), 1u) << frame;
    if (mask_data == nullptr) mask_data = result.people[0].mask.data;
    EXPECT_EQ(result.people[0].mask.data, mask_data) << frame;
    expect_person(result, x, "reused buffer");  // nothing is left of the last frame's silhouette
  }
}

TEST(Segmenter, RejectsADifferenceThisFrameWasNotPushedInto) {
  const Scene scene;
  Segmenter segmenter(SegmentOptions{}, stereo::StereoOptions{}, scene.geometry());
  const DoubleFrameDifference never_pushed(SegmentOptions{}.difference_threshold);
  EXPECT_THROW(segmenter.segment(scene.left(60), never_pushed, scene.disparity(60)), core::CheckFailure);
}

TEST(SegmentOptions, ValidateNamesTheField) {
  SegmentOptions options;
  EXPECT_TRUE(options.validate().empty());
  options.max_motion_fraction = 1.5;
  options.close_kernel_px = 4;
  const std::vector<std::string> errors = options.validate();
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_NE(errors[0].find("segment.max_motion_fraction"), std::string::npos);
  EXPECT_NE(errors[1].find("segment.close_kernel_px"), std::string::npos);
}

}  // namespace
}  // namespace smc::segment
