#include "stereo/depth_lookup.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <vector>

#include "stereo/matcher.h"
#include "unit/stereo/test_rig.h"

namespace smc::stereo {
namespace {

class DepthLookupTest : public ::testing::Test {
 protected:
  RectifiedGeometry geometry_ = compute_rectified_geometry(testing::make_test_calibration());
  StereoOptions options_;
  cv::Mat disparity16_ = cv::Mat(240, 320, CV_16SC1, cv::Scalar(-16));
};

TEST_F(DepthLookupTest, DirectDisparityIsUsedWhenPresent) {
  disparity16_.at<short>(100, 50) = 8 * kDisparityScale + 8;  // 8.5 px
  DepthLookup lookup(disparity16_, geometry_, options_);
  const std::optional<DepthSample> sample = lookup.disparity_at({50, 100});
  ASSERT_TRUE(sample);
  EXPECT_EQ(sample->source, core::DepthSource::kDirect);
  EXPECT_DOUBLE_EQ(sample->disparity_px, 8.5);
  EXPECT_EQ(lookup.stats().direct, 1);
}

TEST_F(DepthLookupTest, HoleIsFilledWithTheRoiAverageOfSection3_3) {
  disparity16_(cv::Rect(45, 95, 11, 11)).setTo(8 * kDisparityScale);
  disparity16_(cv::Rect(45, 95, 5, 11)).setTo(10 * kDisparityScale);
  disparity16_.at<short>(100, 50) = -16;  // the pixel itself has none
  DepthLookup lookup(disparity16_, geometry_, options_);
  const std::optional<DepthSample> sample = lookup.disparity_at({50, 100});
  ASSERT_TRUE(sample);
  EXPECT_EQ(sample->source, core::DepthSource::kRoiAverage);
  // ROI 9x9 around (50,100): columns 46..54; 46..49 hold 10 px, 50..54 hold 8 px (minus the hole).
  const double expected = (4 * 9 * 10.0 + (5 * 9 - 1) * 8.0) / (4 * 9 + 5 * 9 - 1);
  EXPECT_NEAR(sample->disparity_px, expected, 1e-9);
  EXPECT_EQ(lookup.stats().roi_average, 1);
}

TEST_F(DepthLookupTest, MaskKeepsBackgroundOutOfTheAverage) {
  disparity16_(cv::Rect(40, 90, 21, 21)).setTo(4 * kDisparityScale);  // background
  disparity16_(cv::Rect(52, 90, 9, 21)).setTo(9 * kDisparityScale);   // person
  cv::Mat mask = cv::Mat::zeros(240, 320, CV_8UC1);
  mask(cv::Rect(52, 90, 9, 21)).setTo(255);
  DepthLookup lookup(disparity16_, geometry_, options_, mask);
  const std::optional<DepthSample> sample = lookup.disparity_at({50, 100});
  ASSERT_TRUE(sample);
  EXPECT_DOUBLE_EQ(sample->disparity_px, 9.0);
}

TEST_F(DepthLookupTest, BandDisparityUsesTheInteriorOfEachRowOnly) {
  // A body 21 px wide at 8 px, its fattened edges (2 px each side) carrying the background's 2 px.
  cv::Mat mask = cv::Mat::zeros(240, 320, CV_8UC1);
  mask(cv::Rect(100, 50, 21, 40)).setTo(255);
  disparity16_(cv::Rect(100, 50, 21, 40)).setTo(8 * kDisparityScale);
  disparity16_(cv::Rect(100, 50, 2, 40)).setTo(2 * kDisparityScale);
  disparity16_(cv::Rect(119, 50, 2, 40)).setTo(2 * kDisparityScale);
  DepthLookup lookup(disparity16_, geometry_, options_, mask);
  const std::optional<double> interior = lookup.band_disparity({110, 55}, {110, 85}, 0.5);
  ASSERT_TRUE(interior);
  EXPECT_DOUBLE_EQ(*interior, 8.0);
  // The whole rows hold 4 edge pixels of 21: the interquartile mean still rejects them.
  const std::optional<double> whole = lookup.band_disparity({110, 55}, {110, 85}, 1.0);
  ASSERT_TRUE(whole);
  EXPECT_DOUBLE_EQ(*whole, 8.0);
}

TEST_F(DepthLookupTest, BandDisparityKeepsSubPixelValuesAndFollowsTheSegment) {
  cv::Mat mask = cv::Mat::zeros(240, 320, CV_8UC1);
  mask(cv::Rect(100, 50, 10, 20)).setTo(255);                              // upper part, left
  mask(cv::Rect(130, 70, 10, 20)).setTo(255);                              // lower part, right
  disparity16_(cv::Rect(100, 50, 10, 20)).setTo(6 * kDisparityScale + 8);  // 6.5 px
  disparity16_(cv::Rect(130, 70, 10, 20)).setTo(6 * kDisparityScale + 8);
  DepthLookup lookup(disparity16_, geometry_, options_, mask);
  const std::optional<double> band = lookup.band_disparity({105, 50}, {135, 89}, 0.5);
  ASSERT_TRUE(band);
  EXPECT_DOUBLE_EQ(*band, 6.5);
  EXPECT_FALSE(lookup.band_disparity({200, 50}, {200, 89}, 0.5).has_value());  // off the mask
}

TEST_F(DepthLookupTest, AStripAlongOneOfTwoMergedLegsTakesThatLegsDisparity) {
  // Seen from the front: two legs 8 px wide, the near one (image-left) at 7 px, the far one at 6 px, merged in the
  // mask by a 4 px gap that the SAD window filled with a mix of both.
  cv::Mat mask = cv::Mat::zeros(240, 320, CV_8UC1);
  mask(cv::Rect(100, 150, 20, 30)).setTo(255);
  disparity16_(cv::Rect(100, 150, 8, 30)).setTo(7 * kDisparityScale);
  disparity16_(cv::Rect(108, 150, 4, 30)).setTo(6 * kDisparityScale + 8);
  disparity16_(cv::Rect(112, 150, 8, 30)).setTo(6 * kDisparityScale);
  const DepthLookup lookup(disparity16_, geometry_, options_, mask);
  // The middle of each row's run is the gap, whichever leg the band follows.
  EXPECT_DOUBLE_EQ(*lookup.band_disparity({116, 150}, {116, 179}, 0.5), 6.5);
  EXPECT_DOUBLE_EQ(*lookup.band_disparity({104, 150}, {104, 179}, 0.5), 6.5);
  EXPECT_DOUBLE_EQ(*lookup.strip_disparity({116, 150}, {116, 179}, 3), 6.0);
  EXPECT_DOUBLE_EQ(*lookup.strip_disparity({104, 150}, {104, 179}, 3), 7.0);
  EXPECT_FALSE(lookup.strip_disparity({200, 150}, {200, 179}, 3).has_value());  // off the mask
}

TEST_F(DepthLookupTest, TheMedianOutsideTheMaskIsTheSurfaceBesideThePerson) {
  cv::Mat mask = cv::Mat::zeros(240, 320, CV_8UC1);
  mask(cv::Rect(100, 50, 20, 40)).setTo(255);
  disparity16_(cv::Rect(100, 50, 20, 40)).setTo(8 * kDisparityScale);  // the person
  disparity16_(cv::Rect(80, 50, 20, 40)).setTo(3 * kDisparityScale);   // the wall left of them
  disparity16_(cv::Rect(80, 50, 5, 40)).setTo(4 * kDisparityScale);    // a quarter of it nearer
  const DepthLookup lookup(disparity16_, geometry_, options_, mask);
  EXPECT_DOUBLE_EQ(*lookup.median_outside_mask(cv::Rect(80, 50, 30, 40), 10), 3.0);     // the person's 8 px left out
  EXPECT_FALSE(lookup.median_outside_mask(cv::Rect(200, 50, 10, 40), 1).has_value());   // no valid disparity there
  EXPECT_FALSE(lookup.median_outside_mask(cv::Rect(80, 50, 20, 40), 801).has_value());  // too few
  EXPECT_TRUE(lookup.median_outside_mask(cv::Rect(-10, 50, 100, 40), 1).has_value());   // clipped to the image
}

TEST_F(DepthLookupTest, ALentScratchBufferGivesTheSameBandAndOutlivesTheLookup) {
  // Issue 7: the pipeline constructs a lookup per person per frame; the buffer it lends keeps its capacity.
  cv::Mat mask = cv::Mat::zeros(240, 320, CV_8UC1);
  mask(cv::Rect(100, 50, 21, 40)).setTo(255);
  disparity16_(cv::Rect(100, 50, 21, 40)).setTo(8 * kDisparityScale);
  disparity16_(cv::Rect(100, 50, 2, 40)).setTo(2 * kDisparityScale);
  const DepthLookup own(disparity16_, geometry_, options_, mask);
  const std::optional<double> expected = own.band_disparity({110, 55}, {110, 85}, 1.0);
  ASSERT_TRUE(expected);
  std::vector<short> scratch;
  {
    const DepthLookup first_frame(disparity16_, geometry_, options_, mask, &scratch);
    EXPECT_EQ(first_frame.band_disparity({110, 55}, {110, 85}, 1.0), expected);
  }
  ASSERT_GT(scratch.capacity(), 0u);
  const short* data = scratch.data();
  const DepthLookup next_frame(disparity16_, geometry_, options_, mask, &scratch);
  EXPECT_EQ(next_frame.band_disparity({110, 55}, {110, 85}, 1.0), expected);
  EXPECT_EQ(next_frame.band_disparity({105, 50}, {105, 89}, 0.5), own.band_disparity({105, 50}, {105, 89}, 0.5));
  EXPECT_EQ(scratch.data(), data);  // not reallocated
}

TEST_F(DepthLookupTest, NothingNearbyFailsAndIsCounted) {
  DepthLookup lookup(disparity16_, geometry_, options_);
  EXPECT_FALSE(lookup.point_at({160, 120}).has_value());
  EXPECT_EQ(lookup.stats().failed, 1);
}

TEST_F(DepthLookupTest, PointAtGivesMetricDepth) {
  disparity16_.at<short>(120, 160) = static_cast<short>(std::lround(geometry_.disparity_at_depth(3.5) * 16));
  DepthLookup lookup(disparity16_, geometry_, options_);
  const std::optional<cv::Point3d> point = lookup.point_at({160, 120});
  ASSERT_TRUE(point);
  EXPECT_NEAR(point->z, 3.5, 0.02);
}

TEST(Matcher, RecoversTheShiftOfATexturedPlane) {
  cv::Mat left(120, 160, CV_8UC1);
  cv::RNG rng(7);
  rng.fill(left, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(left, left, cv::Size(3, 3), 0.8);
  cv::Mat right = cv::Mat::zeros(left.size(), CV_8UC1);
  const int shift = 6;
  left(cv::Rect(shift, 0, left.cols - shift, left.rows)).copyTo(right(cv::Rect(0, 0, left.cols - shift, left.rows)));
  StereoOptions options;
  cv::Mat disparity16;
  Matcher(options).compute(left, right, disparity16);
  const cv::Mat centre = disparity16(cv::Rect(60, 30, 60, 60));
  int exact = 0;
  for (int y = 0; y < centre.rows; ++y) {
    for (int x = 0; x < centre.cols; ++x) exact += std::abs(centre.at<short>(y, x) - shift * kDisparityScale) <= 4;
  }
  EXPECT_GT(exact, static_cast<int>(0.95 * centre.total()));
}

TEST(StereoOptions, ValidationMessagesNameFieldRangeAndValue) {
  StereoOptions options;
  options.num_disparities = 50;
  options.block_size = 8;
  const std::vector<std::string> errors = options.validate();
  ASSERT_GE(errors.size(), 2u);
  EXPECT_EQ(errors[0], "stereo.num_disparities must be a positive multiple of 16, got 50");
  EXPECT_EQ(errors[1], "stereo.block_size must be odd and in [5, 21], got 8");
}

}  // namespace
}  // namespace smc::stereo
