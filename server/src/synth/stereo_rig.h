// The synthetic stereo rig, modelled on the report's Bumblebee (report 3.1, "Hardware"): 12 cm baseline,
// ~66 deg horizontal field of view at any image size (focal length proportional to the width), 1.2 m above
// the floor, looking horizontally with a 2 deg downward pitch. Each camera has mild lens distortion and the
// right camera a slight misalignment (a few tenths of a degree about each axis, millimetre offsets), so the
// pipeline must rectify. The calibration it produces describes the rendering exactly: each pixel's ray is
// found by undistorting it with the same K and D (cv::undistortPoints, tight termination).
// World frame: the level frame of the left camera (origin at its centre, x right, y down, z forward).
// Thread-safety: immutable values.
#pragma once

#include <opencv2/core.hpp>

#include "stereo/calibration.h"

namespace smc::synth {

inline constexpr double kCameraHeightM = 1.2;
inline constexpr double kBaselineM = 0.12;
inline constexpr double kHorizontalFovDeg = 66.0;
inline constexpr double kPitchDownDeg = 2.0;

struct RigCamera {
  cv::Matx33d K;
  cv::Mat D;                      // 1x5 k1 k2 p1 p2 k3
  cv::Matx33d camera_from_world;  // rotation
  cv::Vec3d centre_world;         // optical centre
  double focal_px = 0.0;          // for texture footprints

  cv::Vec3d to_camera(const cv::Vec3d& point_world) const { return camera_from_world * (point_world - centre_world); }
};

struct StereoRig {
  cv::Size image_size;
  RigCamera left, right;
  stereo::StereoCalibration calibration;  // K1 D1 K2 D2 R T of exactly these cameras
  double floor_y_m = kCameraHeightM;      // the floor plane y = floor_y_m in the world frame
};

StereoRig make_stereo_rig(cv::Size image_size);

// Unit ray direction (world frame) of every pixel centre of a camera's distorted image, CV_32FC3.
cv::Mat make_ray_map(const RigCamera& camera, cv::Size image_size);

}  // namespace smc::synth
