// Region-of-interest stereo (issue 7): inside a region the disparities equal the full-frame match's; outside it
// the output is left alone. And the geometry of a processing size is the camera's scaled.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "stereo/matcher.h"
#include "stereo/rectification.h"
#include "test_rig.h"
#include "unit/stereo/textured_pair.h"

namespace smc::stereo {
namespace {

void make_pair(cv::Size size, cv::Mat& left, cv::Mat& right) { test::make_textured_pair(size, 7, left, right); }

int differing(const cv::Mat& a, const cv::Mat& b, const cv::Rect& region) {
  cv::Mat diff;
  cv::compare(a(region), b(region), diff, cv::CMP_NE);
  return cv::countNonZero(diff);
}

TEST(MatcherRegion, EqualsTheFullFrameInsideTheRegionAndLeavesTheRestAlone) {
  const cv::Size size(320, 240);
  cv::Mat left, right;
  make_pair(size, left, right);
  StereoOptions options;
  Matcher full_matcher(options), region_matcher(options);
  cv::Mat full;
  full_matcher.compute(left, right, full);
  for (const cv::Rect region : {cv::Rect(100, 50, 80, 120), cv::Rect(0, 0, 60, 40), cv::Rect(250, 180, 70, 60)}) {
    cv::Mat partial(size, CV_16SC1, cv::Scalar(1234));
    region_matcher.compute_region(left, right, region, partial);
    EXPECT_EQ(differing(full, partial, region), 0) << region;
    cv::Mat outside = partial.clone();
    outside(region).setTo(1234);
    EXPECT_EQ(cv::countNonZero(outside != 1234), 0) << "written outside " << region;
  }
  // The near box is found with its disparity: the test exercises real matches, not only invalid marks.
  const cv::Rect inner(size.width / 3 + 8, size.height / 4 + 8, 20, 20);
  cv::Mat partial(size, CV_16SC1, cv::Scalar(region_matcher.invalid_value()));
  region_matcher.compute_region(left, right, inner, partial);
  EXPECT_EQ(partial.at<short>(inner.y + 10, inner.x + 10), 20 * kDisparityScale);
}

TEST(MatcherRegion, CropHoldsTheRegionAndTheDisparityReach) {
  StereoOptions options;
  const Matcher matcher(options);
  const cv::Size size(320, 240);
  const cv::Rect region(150, 60, 40, 50);
  const cv::Rect crop = matcher.crop_for(region, size);
  EXPECT_EQ(crop & cv::Rect(0, 0, size.width, size.height), crop);
  EXPECT_EQ(crop & region, region);
  EXPECT_LE(crop.x, region.x - (options.num_disparities - 1) - options.block_size / 2);
  EXPECT_EQ(crop.width % Matcher::kCropQuantumPx, 0);
  EXPECT_EQ(matcher.crop_for(cv::Rect(0, 0, 320, 240), size), cv::Rect(0, 0, 320, 240));
}

// A plane at disparity 6: right(x - 6) = left(x), and the right image sees 6 columns of the plane beyond the
// left image's right edge; the left image's first 6 columns are beyond the right image's left edge.
void make_plane_pair(cv::Size size, cv::Mat& left, cv::Mat& right) {
  constexpr int kDisparity = 6;
  cv::Mat texture(size.height, size.width + kDisparity, CV_8UC1);
  cv::RNG rng(11);
  rng.fill(texture, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(texture, texture, cv::Size(3, 3), 0.8);
  texture(cv::Rect(0, 0, size.width, size.height)).copyTo(left);
  texture(cv::Rect(kDisparity, 0, size.width, size.height)).copyTo(right);
}

TEST(MatcherLeftEdge, ColumnsLeftOfTheDisparityRangeGetTheDisparitiesWhoseMatchIsInTheRightImage) {
  const cv::Size size(320, 240);
  cv::Mat left, right;
  make_plane_pair(size, left, right);
  StereoOptions options;  // 32 disparities, 9x9: StereoBM alone gives nothing left of column 35
  Matcher full_matcher(options), region_matcher(options);
  cv::Mat full;
  full_matcher.compute(left, right, full);
  const cv::Rect edge(10, 20, 25, 200);  // the window has the right image from column 10 (6 + 4)
  cv::Mat near_6;
  cv::inRange(full(edge), 6 * kDisparityScale - 4, 6 * kDisparityScale + 4, near_6);
  EXPECT_GE(cv::countNonZero(near_6), edge.area() * 95 / 100);
  // No match whose window reaches beyond the right image's left edge: none larger than its column minus the
  // window's half.
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < 40; ++x) {
      const short d = full.at<short>(y, x);
      if (d >= 0) {
        EXPECT_LE(d, (x - options.block_size / 2) * kDisparityScale) << x << "," << y;
      }
    }
  }
  // A region at the left edge is continued as the full frame is.
  cv::Mat partial(size, CV_16SC1, cv::Scalar(region_matcher.invalid_value()));
  const cv::Rect region(0, 10, 50, 80);
  region_matcher.compute_region(left, right, region, partial);
  EXPECT_EQ(differing(full, partial, region), 0);
}

TEST(MatcherRegion, SemiGlobalHasNoRegions) {
  StereoOptions options;
  options.matcher = MatcherKind::kSemiGlobal;
  EXPECT_FALSE(Matcher(options).supports_regions());
  EXPECT_TRUE(Matcher(StereoOptions{}).supports_regions());
}

TEST(ScaledGeometry, PixelsAndDisparitiesScaleWithTheImageAndPointsStay) {
  const StereoCalibration calibration = testing::make_test_calibration({640, 480}, 500.0, 0.12);
  const RectifiedGeometry camera = compute_rectified_geometry(calibration);
  const RectifiedGeometry half = scaled_geometry(camera, {320, 240});
  EXPECT_EQ(half.image_size, cv::Size(320, 240));
  EXPECT_DOUBLE_EQ(half.baseline_m, camera.baseline_m);
  const cv::Point3d point(0.3, -0.2, 3.0);
  const cv::Point2d at_camera = camera.project(point), at_half = half.project(point);
  EXPECT_NEAR(at_half.x, (at_camera.x + 0.5) * 0.5 - 0.5, 1e-9);
  EXPECT_NEAR(at_half.y, (at_camera.y + 0.5) * 0.5 - 0.5, 1e-9);
  const double d_half = half.disparity_at_depth(point.z);
  EXPECT_NEAR(d_half, 0.5 * camera.disparity_at_depth(point.z), 1e-9);
  const cv::Point3d back = half.reproject(at_half, d_half);
  EXPECT_NEAR(back.x, point.x, 1e-9);
  EXPECT_NEAR(back.y, point.y, 1e-9);
  EXPECT_NEAR(back.z, point.z, 1e-9);
}

TEST(ScaledGeometry, RectifierAtAProcessingSizeMatchesTheScaledGeometry) {
  const StereoCalibration calibration = testing::make_test_calibration({640, 480}, 500.0, 0.12);
  const Rectifier half(calibration, {320, 240});
  EXPECT_EQ(half.geometry().image_size, cv::Size(320, 240));
  EXPECT_NEAR(half.geometry().focal_px, 250.0, 1e-6);
  // An identity rig: the rectified half-size image is the half-size image.
  cv::Mat image(240, 320, CV_8UC1);
  cv::randu(image, 0, 256);
  cv::Mat left, right;
  half.rectify(image, image, left, right);
  cv::Mat diff;
  cv::absdiff(left(cv::Rect(2, 2, 316, 236)), image(cv::Rect(2, 2, 316, 236)), diff);
  EXPECT_LE(cv::norm(diff, cv::NORM_INF), 1.0);
  EXPECT_THROW(scaled_geometry(compute_rectified_geometry(calibration), {320, 100}), std::exception);
}

TEST(Rectifier, RightRegionRemapsOnlyTheRegion) {
  const StereoCalibration calibration = testing::make_test_calibration();
  const Rectifier rectifier(calibration);
  cv::Mat image(240, 320, CV_8UC1);
  cv::randu(image, 0, 256);
  cv::Mat full_left, full_right;
  rectifier.rectify(image, image, full_left, full_right);
  cv::Mat partial(240, 320, CV_8UC1, cv::Scalar(7));
  const cv::Rect region(40, 30, 100, 80);
  rectifier.rectify_right_region(image, region, partial);
  EXPECT_EQ(cv::norm(partial(region), full_right(region), cv::NORM_INF), 0.0);
  partial(region).setTo(7);
  EXPECT_EQ(cv::countNonZero(partial != 7), 0);
}

}  // namespace
}  // namespace smc::stereo
