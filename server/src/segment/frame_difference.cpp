#include "segment/frame_difference.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "segment/mask_stats.h"

namespace smc::segment {
namespace {

constexpr int kNoiseSampleStride = 4;  // every 4th row: plenty of samples for a median
constexpr double kMadToSigma = 1.4826;

}  // namespace

DoubleFrameDifference::DoubleFrameDifference(int threshold) : threshold_(threshold), effective_threshold_(threshold) {}

void DoubleFrameDifference::reset() {
  frames_ = 0;
  previous_.release();
  diff_previous_.release();
  diff_current_.release();
  motion_.release();
  written_ = cv::Rect();
}

int DoubleFrameDifference::noise_threshold(const cv::Mat& difference) {
  // Median of |I_n - I_{n-1}| over a subsample; most pixels are static, so it measures the noise.
  histogram_.fill(0);
  int count = 0;
  for (int y = 0; y < difference.rows; y += kNoiseSampleStride) {
    const unsigned char* row = difference.ptr<unsigned char>(y);
    for (int x = 0; x < difference.cols; ++x) ++histogram_[row[x]];
    count += difference.cols;
  }
  int median = 0;
  for (int seen = 0; median < 255; ++median) {
    seen += histogram_[static_cast<std::size_t>(median)];
    if (2 * seen >= count) break;
  }
  return static_cast<int>(std::ceil(kNoiseSigmas * kMadToSigma * median));
}

bool DoubleFrameDifference::push(const cv::Mat& grey) {
  SMC_CHECK(grey.type() == CV_8UC1, "grey 8-bit image expected, type " << grey.type());
  if (!previous_.empty() && previous_.size() != grey.size()) reset();
  if (motion_.empty()) {
    motion_ = cv::Mat::zeros(grey.size(), CV_8UC1);
    dilated_ = cv::Mat::zeros(grey.size(), CV_8UC1);
    closed_ = cv::Mat::zeros(grey.size(), CV_8UC1);
  }

  if (frames_ >= 1) {
    cv::absdiff(grey, previous_, diff_current_);
    effective_threshold_ = std::max(threshold_, noise_threshold(diff_current_));
    // THRESH_BINARY keeps values strictly greater than the threshold: "> threshold" of eq. 2.7.
    cv::threshold(diff_current_, diff_current_, effective_threshold_, 255, cv::THRESH_BINARY);
  }
  if (frames_ >= 1) {
    // From the third frame eq. 2.8; on the second the adjacent difference d_n alone (eq. 2.7), which marks the
    // mover where it was in both frames: enough to seed the segmentation a frame earlier.
    if (frames_ >= 2) {
      cv::bitwise_and(diff_previous_, diff_current_, intersection_);
    } else {
      diff_current_.copyTo(intersection_);
    }
    for (cv::Mat* buffer : {&dilated_, &closed_, &motion_}) (*buffer)(written_).setTo(0);
    written_ = cv::Rect();
    const cv::Rect box = mask_stats(intersection_, cv::Rect(0, 0, grey.cols, grey.rows)).bbox;
    if (!box.empty()) {
      // Closing then opening: every result lies within the box grown by r_close (dilation) + 1 (opening).
      const cv::Rect image(0, 0, grey.cols, grey.rows);
      const auto grow = [&image](const cv::Rect& r, int by) {
        return cv::Rect(r.x - by, r.y - by, r.width + 2 * by, r.height + 2 * by) & image;
      };
      const cv::Rect closed_box = grow(box, kCloseRadiusPx);
      morphology_.dilate(intersection_, dilated_, closed_box, kCloseRadiusPx);
      morphology_.erode(dilated_, closed_, closed_box, kCloseRadiusPx);
      written_ = grow(closed_box, 1);
      morphology_.open(closed_, motion_, written_, 1);
    }
  }
  if (frames_ >= 1) cv::swap(diff_previous_, diff_current_);
  grey.copyTo(previous_);
  if (frames_ < 3) ++frames_;
  return ready();
}

}  // namespace smc::segment
