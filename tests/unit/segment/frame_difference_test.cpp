#include "segment/frame_difference.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace smc::segment {
namespace {

const cv::Size kSize(160, 120);
constexpr int kSquarePx = 20;

cv::Mat frame_with_square(int x) {
  cv::Mat frame(kSize, CV_8UC1, cv::Scalar(60));
  cv::rectangle(frame, cv::Rect(x, 50, kSquarePx, kSquarePx), cv::Scalar(200), cv::FILLED);
  return frame;
}

int count_in(const cv::Mat& mask, int x) { return cv::countNonZero(mask(cv::Rect(x, 50, kSquarePx, kSquarePx))); }

TEST(DoubleFrameDifference, TheSecondFrameHasTheAdjacentDifferenceAndTheThirdTheDoubleOne) {
  DoubleFrameDifference difference(15);
  EXPECT_FALSE(difference.push(frame_with_square(10)));
  EXPECT_EQ(cv::countNonZero(difference.motion()), 0);
  // The second frame: d_n alone (eq. 2.7) holds the square at both positions, to seed the segmentation early.
  EXPECT_TRUE(difference.push(frame_with_square(40)));
  EXPECT_EQ(count_in(difference.motion(), 10), kSquarePx * kSquarePx);
  EXPECT_EQ(count_in(difference.motion(), 40), kSquarePx * kSquarePx);
  EXPECT_EQ(cv::countNonZero(difference.motion()), 2 * kSquarePx * kSquarePx);
  // The third: eq. 2.8, only the middle position.
  EXPECT_TRUE(difference.push(frame_with_square(70)));
  EXPECT_EQ(cv::countNonZero(difference.motion()), kSquarePx * kSquarePx);
}

TEST(DoubleFrameDifference, FastSquareAppearsOnlyAtItsMiddlePosition) {
  DoubleFrameDifference difference(15);
  difference.push(frame_with_square(10));
  difference.push(frame_with_square(40));
  difference.push(frame_with_square(70));
  // Eq. 2.8: d_{n-1} holds the squares at 10 and 40, d_n those at 40 and 70; only 40 is in both.
  const cv::Mat& motion = difference.motion();
  EXPECT_EQ(count_in(motion, 40), kSquarePx * kSquarePx);
  EXPECT_EQ(count_in(motion, 10), 0);
  EXPECT_EQ(count_in(motion, 70), 0);
  EXPECT_EQ(cv::countNonZero(motion), kSquarePx * kSquarePx);

  difference.push(frame_with_square(100));
  EXPECT_EQ(count_in(difference.motion(), 70), kSquarePx * kSquarePx);
  EXPECT_EQ(count_in(difference.motion(), 40), 0);
  EXPECT_EQ(count_in(difference.motion(), 100), 0);
  EXPECT_EQ(cv::countNonZero(difference.motion()), kSquarePx * kSquarePx);
}

TEST(DoubleFrameDifference, AdjacentDifferenceWouldShowTheSquareTwice) {
  // The failure that eq. 2.8 removes (report 2.2.1): a single difference (eq. 2.7) holds both positions.
  cv::Mat single;
  cv::absdiff(frame_with_square(40), frame_with_square(70), single);
  cv::threshold(single, single, 15, 255, cv::THRESH_BINARY);
  EXPECT_EQ(count_in(single, 40), kSquarePx * kSquarePx);
  EXPECT_EQ(count_in(single, 70), kSquarePx * kSquarePx);
}

TEST(DoubleFrameDifference, ChangesAtOrBelowTheThresholdAndIsolatedPixelsAreNotMotion) {
  DoubleFrameDifference difference(15);
  cv::Mat a(kSize, CV_8UC1, cv::Scalar(100)), b(kSize, CV_8UC1, cv::Scalar(115)), c(kSize, CV_8UC1, cv::Scalar(100));
  // Isolated pixels that flip in every frame: real changes, but noise-sized; the opening removes them.
  for (cv::Mat* m : {&b}) {
    for (int i = 0; i < 30; ++i) m->at<unsigned char>(5 + 3 * i, 7 + 5 * i) = 250;
  }
  difference.push(a);
  difference.push(b);
  difference.push(c);
  EXPECT_EQ(cv::countNonZero(difference.motion()), 0);
}

TEST(DoubleFrameDifference, CameraNoiseRaisesTheThreshold) {
  // Sensor noise of sigma 5 grey levels would exceed a threshold of 8 everywhere; the noise-based threshold
  // (3 robust standard deviations of the difference) keeps it out, and a square moving by fast still shows.
  DoubleFrameDifference difference(8);
  cv::RNG rng(5);
  for (int frame = 0; frame < 4; ++frame) {
    cv::Mat image = frame_with_square(10 + 30 * frame);
    cv::Mat noise(image.size(), CV_16SC1);
    rng.fill(noise, cv::RNG::NORMAL, 0, 5);
    cv::Mat noisy;
    image.convertTo(noisy, CV_16S);
    noisy += noise;
    noisy.convertTo(image, CV_8U);
    difference.push(image);
  }
  EXPECT_GT(difference.effective_threshold(), 15);
  EXPECT_GE(count_in(difference.motion(), 70), kSquarePx * kSquarePx * 9 / 10);  // the square at frame n-1
  EXPECT_LE(cv::countNonZero(difference.motion()), kSquarePx * kSquarePx * 11 / 10);
}

TEST(DoubleFrameDifference, AGlobalIlluminationStepIsNotMotion) {
  // The step moves the median difference, so the threshold follows it: no whole-frame "motion".
  DoubleFrameDifference difference(8);
  difference.push(frame_with_square(40));
  difference.push(frame_with_square(40));
  cv::Mat brighter = frame_with_square(40) + cv::Scalar(40);
  difference.push(brighter);
  EXPECT_EQ(cv::countNonZero(difference.motion()), 0);
  difference.push(brighter);
  EXPECT_EQ(cv::countNonZero(difference.motion()), 0);
}

TEST(DoubleFrameDifference, ThinFragmentsOfAMoverAreJoinedNotErased) {
  // On smooth textures the difference of a mover is a few thin edges; the closing joins them before the
  // opening, which alone would erase one-pixel lines.
  auto frame = [](int x) {
    cv::Mat image(kSize, CV_8UC1, cv::Scalar(60));
    for (int i = 0; i < 6; ++i) image.col(x + 3 * i).rowRange(40, 80).setTo(200);  // vertical stripes
    return image;
  };
  DoubleFrameDifference difference(15);
  difference.push(frame(20));
  difference.push(frame(21));
  difference.push(frame(22));
  const cv::Mat& motion = difference.motion();
  EXPECT_GT(cv::countNonZero(motion), 10 * 30);
  const cv::Rect box = cv::boundingRect(motion);
  EXPECT_GE(box.y, 38);
  EXPECT_LE(box.y + box.height, 82);
}

TEST(DoubleFrameDifference, ResetForgetsThePreviousFrames) {
  DoubleFrameDifference difference(15);
  difference.push(frame_with_square(10));
  difference.push(frame_with_square(40));
  difference.push(frame_with_square(70));
  difference.reset();
  EXPECT_FALSE(difference.push(frame_with_square(10)));
  EXPECT_EQ(cv::countNonZero(difference.motion()), 0);
}

}  // namespace
}  // namespace smc::segment
