// Hand-made rectified geometry and disparity images for the algorithm tests (segment, pose, metrics):
// an ideal rectified pair with focal length f, principal point at the image centre and baseline B, so that
// z = f B / d exactly (eq. 2.3). Thread-safety: stateless helpers.
#pragma once

#include <opencv2/core.hpp>

#include "stereo/matcher.h"
#include "stereo/rectification.h"

namespace smc::test {

inline constexpr double kFocalPx = 246.0;
inline constexpr double kBaselineM = 0.12;

inline stereo::RectifiedGeometry make_geometry(cv::Size size = {320, 240}, double focal_px = kFocalPx,
                                               double baseline_m = kBaselineM) {
  stereo::RectifiedGeometry g;
  g.image_size = size;
  g.focal_px = focal_px;
  g.cx = size.width / 2.0;
  g.cy = size.height / 2.0;
  g.baseline_m = baseline_m;
  g.R1 = cv::Mat::eye(3, 3, CV_64F);
  g.R2 = cv::Mat::eye(3, 3, CV_64F);
  g.P1 = (cv::Mat_<double>(3, 4) << focal_px, 0, g.cx, 0, 0, focal_px, g.cy, 0, 0, 0, 1, 0);
  g.P2 = (cv::Mat_<double>(3, 4) << focal_px, 0, g.cx, -focal_px * baseline_m, 0, focal_px, g.cy, 0, 0, 0, 1, 0);
  g.Q = (cv::Mat_<double>(4, 4) << 1, 0, 0, -g.cx, 0, 1, 0, -g.cy, 0, 0, 0, focal_px, 0, 0, 1.0 / baseline_m, 0);
  return g;
}

// A CV_16S disparity image (OpenCV fixed point) filled with one disparity in pixels; 0 disparity means none.
inline cv::Mat constant_disparity(cv::Size size, double disparity_px) {
  return cv::Mat(size, CV_16SC1, cv::Scalar(std::round(disparity_px * stereo::kDisparityScale)));
}

inline short to_fixed(double disparity_px) {
  return static_cast<short>(std::lround(disparity_px * stereo::kDisparityScale));
}

}  // namespace smc::test
