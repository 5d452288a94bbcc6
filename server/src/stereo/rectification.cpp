#include "stereo/rectification.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "core/check.h"

namespace smc::stereo {

cv::Point2d RectifiedGeometry::project(const cv::Point3d& p) const {
  return {focal_px * p.x / p.z + cx, focal_px * p.y / p.z + cy};
}

cv::Point3d RectifiedGeometry::reproject(const cv::Point2d& pixel, double disparity_px) const {
  // [X Y Z W]^T = Q [u v d 1]^T (OpenCV's reprojectImageTo3D for a single point).
  const cv::Matx44d q(Q);
  const cv::Vec4d h = q * cv::Vec4d(pixel.x, pixel.y, disparity_px, 1.0);
  return {h[0] / h[3], h[1] / h[3], h[2] / h[3]};
}

cv::Point3d RectifiedGeometry::rect_from_left_camera(const cv::Point3d& p) const {
  const cv::Matx33d r(R1);
  const cv::Vec3d v = r * cv::Vec3d(p.x, p.y, p.z);
  return {v[0], v[1], v[2]};
}

RectifiedGeometry compute_rectified_geometry(const StereoCalibration& c) {
  RectifiedGeometry g;
  g.image_size = c.image_size;
  cv::stereoRectify(c.K1, c.D1, c.K2, c.D2, c.image_size, c.R, c.T, g.R1, g.R2, g.P1, g.P2, g.Q,
                    cv::CALIB_ZERO_DISPARITY, 0.0, c.image_size);
  g.focal_px = g.P1.at<double>(0, 0);
  g.cx = g.P1.at<double>(0, 2);
  g.cy = g.P1.at<double>(1, 2);
  // P2(0,3) = -f * b for a horizontal rig (OpenCV's convention, T in metres).
  g.baseline_m = std::abs(g.P2.at<double>(0, 3) / g.focal_px);
  SMC_CHECK(g.focal_px > 0 && g.baseline_m > 0, "focal " << g.focal_px << " baseline " << g.baseline_m);
  return g;
}

namespace {

// The affine map of pixel centres from one image size to another, as a 3x3 matrix on homogeneous pixels.
cv::Matx33d pixel_scale(cv::Size from, cv::Size to) {
  const double sx = static_cast<double>(to.width) / from.width, sy = static_cast<double>(to.height) / from.height;
  return {sx, 0, 0.5 * sx - 0.5, 0, sy, 0.5 * sy - 0.5, 0, 0, 1};
}

}  // namespace

RectifiedGeometry scaled_geometry(const RectifiedGeometry& geometry, cv::Size size) {
  SMC_CHECK(size.width > 0 && size.height > 0, size);
  if (size == geometry.image_size) return geometry;
  const double sx = static_cast<double>(size.width) / geometry.image_size.width;
  const double sy = static_cast<double>(size.height) / geometry.image_size.height;
  SMC_CHECK(std::abs(sx - sy) < 1e-3 * sx,
            "processing size " << size << " changes the aspect of " << geometry.image_size);
  const cv::Mat scale(pixel_scale(geometry.image_size, size));
  RectifiedGeometry g = geometry;
  g.image_size = size;
  g.P1 = scale * geometry.P1;
  g.P2 = scale * geometry.P2;
  g.focal_px = g.P1.at<double>(0, 0);
  g.cx = g.P1.at<double>(0, 2);
  g.cy = g.P1.at<double>(1, 2);
  // Q maps camera-size (u, v, d, 1); a processing pixel is u = (u' - o) / s, d = d' / s with o = (s - 1) / 2.
  const double ox = 0.5 * sx - 0.5, oy = 0.5 * sy - 0.5;
  const cv::Matx44d from_scaled(1 / sx, 0, 0, -ox / sx, 0, 1 / sy, 0, -oy / sy, 0, 0, 1 / sx, 0, 0, 0, 0, 1);
  g.Q = cv::Mat(cv::Matx44d(geometry.Q) * from_scaled);
  return g;
}

StereoCalibration scaled_calibration(const StereoCalibration& calibration, cv::Size size) {
  StereoCalibration c = calibration;
  if (size == calibration.image_size) return c;
  const cv::Mat scale(pixel_scale(calibration.image_size, size));
  c.image_size = size;
  c.K1 = scale * calibration.K1;
  c.K2 = scale * calibration.K2;
  return c;
}

Rectifier::Rectifier(const StereoCalibration& calibration) : Rectifier(calibration, calibration.image_size) {}

Rectifier::Rectifier(const StereoCalibration& calibration, cv::Size processing_size)
    : geometry_(scaled_geometry(compute_rectified_geometry(calibration), processing_size)) {
  const StereoCalibration scaled = scaled_calibration(calibration, processing_size);
  // CV_16SC2 + CV_16UC1: OpenCV's fixed-point tables, the fastest form for cv::remap.
  cv::initUndistortRectifyMap(scaled.K1, scaled.D1, geometry_.R1, geometry_.P1, processing_size, CV_16SC2, left_map_xy_,
                              left_map_fraction_);
  cv::initUndistortRectifyMap(scaled.K2, scaled.D2, geometry_.R2, geometry_.P2, processing_size, CV_16SC2,
                              right_map_xy_, right_map_fraction_);
}

void Rectifier::rectify(const cv::Mat& left, const cv::Mat& right, cv::Mat& left_rectified,
                        cv::Mat& right_rectified) const {
  rectify_left(left, left_rectified);
  SMC_CHECK(right.size() == geometry_.image_size, "right image " << right.size() << " vs " << geometry_.image_size);
  cv::remap(right, right_rectified, right_map_xy_, right_map_fraction_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
}

void Rectifier::rectify_left(const cv::Mat& left, cv::Mat& left_rectified) const {
  SMC_CHECK(left.size() == geometry_.image_size, "left image " << left.size() << " vs " << geometry_.image_size);
  cv::remap(left, left_rectified, left_map_xy_, left_map_fraction_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
}

}  // namespace smc::stereo

namespace smc::stereo {

void Rectifier::rectify_right_region(const cv::Mat& right, const cv::Rect& region, cv::Mat& right_rectified) const {
  SMC_CHECK(right.size() == geometry_.image_size, "right image " << right.size() << " vs " << geometry_.image_size);
  right_rectified.create(geometry_.image_size, right.type());
  const cv::Rect inside = region & cv::Rect(0, 0, right.cols, right.rows);
  if (inside.empty()) return;
  cv::Mat target = right_rectified(inside);  // a view: remap writes into the full image
  cv::remap(right, target, right_map_xy_(inside), right_map_fraction_(inside), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
}

}  // namespace smc::stereo
