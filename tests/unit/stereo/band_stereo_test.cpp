// Issue 7, both cores: a tall stereo region matched as two bands on two threads gives the disparities of the
// region matched at once; the split happens only when it pays; and the disparity range follows the geometry
// (stereo.nearest_depth_m) without ever shrinking below num_disparities.
#include <gtest/gtest.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "core/opencv_threads.h"
#include "stereo/matcher.h"
#include "stereo/stereo_options.h"
#include "unit/stereo/textured_pair.h"

namespace smc::stereo {
namespace {

void make_pair(cv::Size size, cv::Mat& left, cv::Mat& right) { test::make_textured_pair(size, 11, left, right); }

TEST(BandStereo, TwoBandsGiveTheDisparitiesOfOneMatch) {
  const cv::Size size(640, 480);
  cv::Mat left, right;
  make_pair(size, left, right);
  StereoOptions whole_options;
  whole_options.band_split = false;
  Matcher whole(whole_options), banded(StereoOptions{});
  const core::OpenCvThreads threads(2);
  for (const cv::Rect region : {cv::Rect(150, 60, 300, 360), cv::Rect(0, 0, 640, 480), cv::Rect(400, 97, 101, 203)}) {
    ASSERT_EQ(banded.bands_for(region, cv::getNumThreads()), Matcher::kBands) << region;
    cv::Mat expected(size, CV_16SC1, cv::Scalar(1234)), actual(size, CV_16SC1, cv::Scalar(1234));
    whole.compute_region(left, right, region, expected);
    banded.compute_region(left, right, region, actual);
    EXPECT_EQ(cv::countNonZero(expected != actual), 0) << region;  // inside, and nothing written outside
  }
  // Real matches are compared, not only invalid marks: the near box has its disparity in both bands.
  cv::Mat disparity(size, CV_16SC1, cv::Scalar(0));
  banded.compute_region(left, right, cv::Rect(0, 0, 640, 480), disparity);
  EXPECT_EQ(disparity.at<short>(size.height / 4 + 20, size.width / 3 + 40), 20 * kDisparityScale);
  EXPECT_EQ(disparity.at<short>(3 * size.height / 4 - 20, size.width / 3 + 40), 20 * kDisparityScale);
}

TEST(BandStereo, SplitsOnlyTallRegionsOnMoreThanOneThread) {
  const Matcher matcher{StereoOptions{}};
  const cv::Rect tall(10, 20, 200, 2 * Matcher::kMinBandRows), short_one(10, 20, 200, 2 * Matcher::kMinBandRows - 1);
  EXPECT_EQ(matcher.bands_for(tall, 2), Matcher::kBands);
  EXPECT_EQ(matcher.bands_for(tall, 1), 1);
  EXPECT_EQ(matcher.bands_for(short_one, 2), 1);
  StereoOptions off;
  off.band_split = false;
  EXPECT_EQ(Matcher(off).bands_for(tall, 2), 1);
  StereoOptions sgbm;
  sgbm.matcher = MatcherKind::kSemiGlobal;
  EXPECT_EQ(Matcher(sgbm).bands_for(tall, 2), 1);
}

TEST(BandStereo, BandsTileTheRegion) {
  const cv::Rect region(7, 13, 50, 101);
  const cv::Rect top = Matcher::band_of(region, 0, 2), bottom = Matcher::band_of(region, 1, 2);
  EXPECT_EQ(top | bottom, region);
  EXPECT_TRUE((top & bottom).empty());
  EXPECT_LE(std::abs(top.height - bottom.height), 1);
}

TEST(DepthRange, CoversTheNearestDepthInMultiplesOf16) {
  StereoOptions options;  // num_disparities 32, nearest 2.5 m
  // 1280x720 of the synthetic rig: f 985 px, b 0.12 m -> 47.3 px at 2.5 m.
  EXPECT_EQ(with_depth_range(options, 985.0 * 0.12).num_disparities, 48);
  // 320x240: 11.8 px at 2.5 m; the configured 32 is kept (the range only grows).
  EXPECT_EQ(with_depth_range(options, 246.0 * 0.12).num_disparities, 32);
  options.nearest_depth_m = 1.0;
  EXPECT_EQ(with_depth_range(options, 985.0 * 0.12).num_disparities, 128);
  options.nearest_depth_m = 0.0;  // off: exactly as configured
  EXPECT_EQ(with_depth_range(options, 985.0 * 0.12).num_disparities, 32);
  options.nearest_depth_m = 0.01;  // capped at validate()'s bound
  EXPECT_EQ(with_depth_range(options, 985.0 * 0.12).num_disparities, 512);
}

}  // namespace
}  // namespace smc::stereo
