#include "synth/stereo_rig.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include <cmath>

#include "stereo/rectification.h"

namespace smc::synth {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

cv::Point2d project(const RigCamera& camera, const cv::Vec3d& point_world) {
  const cv::Vec3d p = camera.to_camera(point_world);
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(std::vector<cv::Point3d>{{p[0], p[1], p[2]}}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                    cv::Mat(camera.K), camera.D, pixels);
  return pixels.front();
}

TEST(StereoRig, MatchesTheBumblebeeLikeGeometryAtEverySize) {
  for (const cv::Size size : {cv::Size(64, 48), cv::Size(320, 240), cv::Size(1920, 1080)}) {
    const StereoRig rig = make_stereo_rig(size);
    EXPECT_NEAR(rig.calibration.baseline_m(), kBaselineM, 0.002);
    const double fov_deg = 2.0 * std::atan(0.5 * size.width / rig.left.K(0, 0)) / kDeg;
    EXPECT_NEAR(fov_deg, 66.0, 0.5) << size;
    EXPECT_TRUE(stereo::validation_errors(rig.calibration).empty());
    EXPECT_NEAR(rig.floor_y_m, 1.2, 1e-12);
  }
  const StereoRig rig = make_stereo_rig({320, 240});
  // Small lens distortion and a slight misalignment of the right camera, as a real rig has.
  EXPECT_LT(rig.calibration.D1.at<double>(0), -0.05);
  EXPECT_GT(rig.calibration.D1.at<double>(0), -0.1);
  cv::Vec3d rotation;
  cv::Rodrigues(rig.calibration.R, rotation);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(std::abs(rotation[i]), 0.1 * kDeg);
    EXPECT_LT(std::abs(rotation[i]), 0.5 * kDeg);
  }
  // The left camera looks 2 degrees down.
  const cv::Vec3d axis = rig.left.camera_from_world.t() * cv::Vec3d(0, 0, 1);
  EXPECT_NEAR(std::asin(axis[1]) / kDeg, kPitchDownDeg, 1e-9);
}

TEST(StereoRig, RayMapsInvertTheLensModelExactly) {
  const cv::Size size(160, 120);
  const StereoRig rig = make_stereo_rig(size);
  for (const RigCamera* camera : {&rig.left, &rig.right}) {
    const cv::Mat rays = make_ray_map(*camera, size);
    double worst_px = 0.0;
    for (int v = 0; v < size.height; v += 7) {
      for (int u = 0; u < size.width; u += 7) {
        const cv::Vec3f d = rays.at<cv::Vec3f>(v, u);
        const cv::Vec3d point = camera->centre_world + cv::Vec3d(d[0], d[1], d[2]) * 4.0;
        worst_px = std::max(worst_px, cv::norm(project(*camera, point) - cv::Point2d(u, v)));
      }
    }
    // Corners included: float ray storage is the only error left.
    EXPECT_LT(worst_px, 1e-3);
  }
}

TEST(StereoRig, RowsDisagreeBeforeRectificationAndAgreeAfter) {
  const StereoRig rig = make_stereo_rig({320, 240});
  const stereo::RectifiedGeometry geometry = stereo::compute_rectified_geometry(rig.calibration);
  double raw_row_gap = 0.0, rectified_row_gap = 0.0;
  for (const cv::Vec3d& point : {cv::Vec3d(-1.5, 0.8, 3.0), cv::Vec3d(1.6, -0.9, 4.0), cv::Vec3d(0.2, 0.3, 6.0)}) {
    raw_row_gap = std::max(raw_row_gap, std::abs(project(rig.left, point).y - project(rig.right, point).y));
    const cv::Vec3d in_left = rig.left.to_camera(point);
    const cv::Point3d rect = geometry.rect_from_left_camera({in_left[0], in_left[1], in_left[2]});
    const cv::Point2d left_pixel = geometry.project(rect);
    // The right rectified pixel: P2 applied to the same rectified point.
    const cv::Matx34d p2(geometry.P2);
    const cv::Vec3d h = p2 * cv::Vec4d(rect.x, rect.y, rect.z, 1.0);
    rectified_row_gap = std::max(rectified_row_gap, std::abs(left_pixel.y - h[1] / h[2]));
    const double disparity = left_pixel.x - h[0] / h[2];
    EXPECT_NEAR(geometry.depth_at_disparity(disparity), rect.z, 1e-6 * rect.z);
  }
  EXPECT_GT(raw_row_gap, 1.0);  // without rectification SAD matching along rows would fail
  EXPECT_LT(rectified_row_gap, 1e-6);
}

}  // namespace
}  // namespace smc::synth
