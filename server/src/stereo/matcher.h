// Correlation stereo on a rectified grey pair (report 2.1.1 eq. 2.4 SAD, 3.3): OpenCV's StereoBM, the same
// SAD block matching as the Bumblebee's Triclops, or StereoSGBM as an option. Output: CV_16S disparity in
// OpenCV's fixed point (pixels * 16), negative where there is none. Thread-safety: not thread-safe (the
// matcher owns scratch buffers); use one per thread.
#pragma once

#include <opencv2/calib3d.hpp>

#include "stereo/stereo_options.h"

namespace smc::stereo {

inline constexpr int kDisparityScale = 16;  // OpenCV's fixed point: disparity * 16

class Matcher {
 public:
  explicit Matcher(const StereoOptions& options);

  // left/right: rectified 8-bit grey of equal size; disparity16 is reused when already allocated.
  void compute(const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity16) const;
  const StereoOptions& options() const { return options_; }

 private:
  StereoOptions options_;
  cv::Ptr<cv::StereoMatcher> matcher_;
};

}  // namespace smc::stereo
