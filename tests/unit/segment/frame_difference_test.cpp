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

TEST(DoubleFrameDifference, NotReadyBeforeThreeFrames) {
  DoubleFrameDifference difference(15);
  EXPECT_FALSE(difference.push(frame_with_square(10)));
  EXPECT_EQ(cv::countNonZero(difference.motion()), 0);
  EXPECT_FALSE(difference.push(frame_with_square(40)));
  EXPECT_EQ(cv::countNonZero(difference.motion()), 0);
  EXPECT_TRUE(difference.push(frame_with_square(70)));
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
