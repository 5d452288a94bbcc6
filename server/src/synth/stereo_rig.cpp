#include "synth/stereo_rig.h"

#include <opencv2/calib3d.hpp>

#include <cmath>

#include "core/check.h"
#include "synth/primitives.h"

namespace smc::synth {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Fixed lens and mounting imperfections (the same physical rig at every seed and size).
constexpr double kLeftDistortion[5] = {-0.080, 0.012, 0.0006, -0.0004, 0.0};
constexpr double kRightDistortion[5] = {-0.068, 0.008, -0.0003, 0.0005, 0.0};
constexpr double kRightRotationDeg[3] = {-0.30, -0.25, 0.35};         // Rodrigues vector, left to right camera
constexpr double kRightCentreInLeftM[3] = {0.1200, 0.0012, -0.0009};  // baseline plus millimetre offsets

cv::Matx33d camera_matrix(double fx, double fy, double cx, double cy) { return {fx, 0, cx, 0, fy, cy, 0, 0, 1}; }

cv::Mat to_mat(const cv::Matx33d& m) { return cv::Mat(m, true); }

cv::Mat distortion(const double (&d)[5]) { return (cv::Mat_<double>(1, 5) << d[0], d[1], d[2], d[3], d[4]); }

}  // namespace

StereoRig make_stereo_rig(cv::Size image_size) {
  SMC_CHECK(image_size.width > 0 && image_size.height > 0, image_size);
  const double w = image_size.width, h = image_size.height;
  const double focal = 0.5 * w / std::tan(0.5 * kHorizontalFovDeg * kDeg);
  StereoRig rig;
  rig.image_size = image_size;
  rig.floor_y_m = kCameraHeightM;

  const double pitch = kPitchDownDeg * kDeg;
  const cv::Matx33d left_from_world(1, 0, 0, 0, std::cos(pitch), -std::sin(pitch), 0, std::sin(pitch), std::cos(pitch));
  rig.left.K = camera_matrix(focal, focal * 1.0008, 0.5 * (w - 1) + 0.006 * w, 0.5 * (h - 1) - 0.005 * h);
  rig.left.D = distortion(kLeftDistortion);
  rig.left.camera_from_world = left_from_world;
  rig.left.centre_world = cv::Vec3d(0, 0, 0);
  rig.left.focal_px = focal;

  cv::Matx33d right_from_left;
  cv::Rodrigues(cv::Vec3d(kRightRotationDeg[0], kRightRotationDeg[1], kRightRotationDeg[2]) * kDeg, right_from_left);
  const cv::Vec3d right_centre_in_left(kRightCentreInLeftM[0], kRightCentreInLeftM[1], kRightCentreInLeftM[2]);
  const double focal_right = focal * 1.0035;
  rig.right.K = camera_matrix(focal_right, focal_right * 0.9995, 0.5 * (w - 1) - 0.004 * w, 0.5 * (h - 1) + 0.0045 * h);
  rig.right.D = distortion(kRightDistortion);
  rig.right.camera_from_world = right_from_left * left_from_world;
  rig.right.centre_world = left_from_world.t() * right_centre_in_left;
  rig.right.focal_px = focal_right;

  stereo::StereoCalibration& c = rig.calibration;
  c.image_size = image_size;
  c.K1 = to_mat(rig.left.K);
  c.D1 = rig.left.D.clone();
  c.K2 = to_mat(rig.right.K);
  c.D2 = rig.right.D.clone();
  c.R = to_mat(right_from_left);
  const cv::Vec3d t = -(right_from_left * right_centre_in_left);  // x_right = R x_left + T
  c.T = cv::Mat(t, true);
  c.rms_px = 0.0;  // exact by construction
  return rig;
}

cv::Mat make_ray_map(const RigCamera& camera, cv::Size image_size) {
  std::vector<cv::Point2d> pixels;
  pixels.reserve(static_cast<std::size_t>(image_size.area()));
  for (int v = 0; v < image_size.height; ++v) {
    for (int u = 0; u < image_size.width; ++u) pixels.emplace_back(u, v);
  }
  std::vector<cv::Point2d> normalised;
  // The default five iterations leave up to a pixel of error at the corners; iterate to convergence.
  cv::undistortPoints(pixels, normalised, cv::Mat(camera.K), camera.D, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-10));
  cv::Mat rays(image_size, CV_32FC3);
  const cv::Matx33d world_from_camera = camera.camera_from_world.t();
  for (int v = 0; v < image_size.height; ++v) {
    auto* row = rays.ptr<cv::Vec3f>(v);
    for (int u = 0; u < image_size.width; ++u) {
      const cv::Point2d& n = normalised[static_cast<std::size_t>(v) * static_cast<std::size_t>(image_size.width) +
                                        static_cast<std::size_t>(u)];
      const cv::Vec3d d = normalized(world_from_camera * cv::Vec3d(n.x, n.y, 1.0));
      row[u] = cv::Vec3f(static_cast<float>(d[0]), static_cast<float>(d[1]), static_cast<float>(d[2]));
    }
  }
  return rays;
}

}  // namespace smc::synth
