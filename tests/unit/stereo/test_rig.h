// A small, exactly known stereo rig for tests: two pinhole cameras with a 12 cm baseline.
#pragma once

#include "stereo/calibration.h"

namespace smc::stereo::testing {

inline StereoCalibration make_test_calibration(cv::Size size = {320, 240}, double focal_px = 246.0,
                                               double baseline_m = 0.12) {
  StereoCalibration c;
  c.image_size = size;
  c.K1 = (cv::Mat_<double>(3, 3) << focal_px, 0, size.width / 2.0, 0, focal_px, size.height / 2.0, 0, 0, 1);
  c.K2 = c.K1.clone();
  c.D1 = cv::Mat::zeros(1, 5, CV_64F);
  c.D2 = cv::Mat::zeros(1, 5, CV_64F);
  c.R = cv::Mat::eye(3, 3, CV_64F);
  c.T = (cv::Mat_<double>(3, 1) << -baseline_m, 0, 0);
  return c;
}

}  // namespace smc::stereo::testing
