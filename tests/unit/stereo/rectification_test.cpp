#include "stereo/rectification.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include "unit/stereo/test_rig.h"

namespace smc::stereo {
namespace {

TEST(RectifiedGeometry, IdealRigKeepsFocalAndBaseline) {
  const RectifiedGeometry g = compute_rectified_geometry(testing::make_test_calibration());
  EXPECT_NEAR(g.focal_px, 246.0, 1.0);
  EXPECT_NEAR(g.baseline_m, 0.12, 1e-9);
}

TEST(RectifiedGeometry, ReprojectInvertsProjectWithDisparityOfEquation2_3) {
  const RectifiedGeometry g = compute_rectified_geometry(testing::make_test_calibration());
  const cv::Point3d point(0.4, -0.3, 3.5);
  const cv::Point2d pixel = g.project(point);
  const double disparity = g.disparity_at_depth(point.z);
  EXPECT_NEAR(disparity, g.baseline_m * g.focal_px / 3.5, 1e-12);  // z = b f / d
  const cv::Point3d back = g.reproject(pixel, disparity);
  EXPECT_NEAR(back.x, point.x, 1e-9);
  EXPECT_NEAR(back.y, point.y, 1e-9);
  EXPECT_NEAR(back.z, point.z, 1e-9);
}

TEST(Rectifier, AlignsRowsOfAMisalignedRig) {
  // A right camera rotated by 0.5 degrees about x and with lens distortion: after rectification a 3D point
  // must land on the same row in both eyes.
  StereoCalibration c = testing::make_test_calibration();
  cv::Mat rvec = (cv::Mat_<double>(3, 1) << 0.5 * CV_PI / 180.0, 0.2 * CV_PI / 180.0, 0.1 * CV_PI / 180.0);
  cv::Rodrigues(rvec, c.R);
  c.D1 = (cv::Mat_<double>(1, 5) << -0.08, 0.01, 0.0005, -0.0003, 0);
  c.D2 = (cv::Mat_<double>(1, 5) << -0.06, 0.008, -0.0004, 0.0002, 0);
  const RectifiedGeometry g = compute_rectified_geometry(c);
  const cv::Point3d in_left(0.3, 0.2, 3.0);
  // Project into both distorted cameras, then undistort-rectify the pixels with R1/P1 and R2/P2.
  std::vector<cv::Point3d> object = {in_left};
  std::vector<cv::Point2d> left_px, right_px;
  cv::projectPoints(object, cv::Mat::zeros(3, 1, CV_64F), cv::Mat::zeros(3, 1, CV_64F), c.K1, c.D1, left_px);
  cv::Mat r_vec;
  cv::Rodrigues(c.R, r_vec);
  cv::projectPoints(object, r_vec, c.T, c.K2, c.D2, right_px);
  std::vector<cv::Point2d> left_rect, right_rect;
  cv::undistortPoints(left_px, left_rect, c.K1, c.D1, g.R1, g.P1);
  cv::undistortPoints(right_px, right_rect, c.K2, c.D2, g.R2, g.P2);
  EXPECT_NEAR(left_rect[0].y, right_rect[0].y, 0.01);
  const double disparity = left_rect[0].x - right_rect[0].x;
  const cv::Point3d back = g.reproject(left_rect[0], disparity);
  const cv::Point3d expected = g.rect_from_left_camera(in_left);
  EXPECT_NEAR(back.z, expected.z, 1e-3);
  EXPECT_NEAR(back.x, expected.x, 1e-3);
}

TEST(Rectifier, IdentityRigLeavesImagesUnchanged) {
  const Rectifier rectifier(testing::make_test_calibration());
  cv::Mat left(240, 320, CV_8UC1), right(240, 320, CV_8UC1);
  cv::randu(left, 0, 255);
  cv::randu(right, 0, 255);
  cv::Mat left_rect, right_rect;
  rectifier.rectify(left, right, left_rect, right_rect);
  cv::Mat difference;
  cv::absdiff(left_rect(cv::Rect(2, 2, 316, 236)), left(cv::Rect(2, 2, 316, 236)), difference);
  double max_difference = 0;
  cv::minMaxLoc(difference, nullptr, &max_difference);
  EXPECT_LE(max_difference, 1.0);
}

}  // namespace
}  // namespace smc::stereo
