// Rectification of a calibrated stereo pair (report 3.1 step 4, 3.3): the geometry computed once per
// calibration with cv::stereoRectify (CALIB_ZERO_DISPARITY, alpha 0: every rectified pixel is valid, same
// size as the input), and fixed-point remap tables for both eyes. The rectified left camera frame
// (x right, y down, z forward, metres) and rectified left pixels are the frames of the ground truth and
// of every result (DESIGN section 3). A Rectifier may work at a processing size other than the calibration's
// (issue 7): the geometry is then the calibration's rectified geometry scaled to it (scaled_geometry), so that a
// processing pixel maps back to a camera-size rectified pixel by the same scale. Thread-safety: immutable after
// construction, safe from any thread.
#pragma once

#include <opencv2/core.hpp>

#include "stereo/calibration.h"

namespace smc::stereo {

struct RectifiedGeometry {
  cv::Size image_size;
  cv::Mat R1, R2;         // rotation of each camera into its rectified frame (3x3)
  cv::Mat P1, P2;         // 3x4 projections in the rectified frames
  cv::Mat Q;              // 4x4 disparity-to-depth matrix
  double focal_px = 0.0;  // rectified focal length
  double cx = 0.0, cy = 0.0;
  double baseline_m = 0.0;

  // Pinhole projection of a point of the rectified left camera frame.
  cv::Point2d project(const cv::Point3d& point_in_rect_left) const;
  // Back-projection of a rectified left pixel with a disparity (pixels) through Q (eq. 2.3).
  cv::Point3d reproject(const cv::Point2d& pixel, double disparity_px) const;
  // Disparity in pixels of a point at depth z (z = b f / d, eq. 2.3).
  double disparity_at_depth(double depth_m) const { return baseline_m * focal_px / depth_m; }
  double depth_at_disparity(double disparity_px) const { return baseline_m * focal_px / disparity_px; }
  // A point of the (unrectified) left camera frame expressed in the rectified left frame.
  cv::Point3d rect_from_left_camera(const cv::Point3d& point_in_left_camera) const;
};

RectifiedGeometry compute_rectified_geometry(const StereoCalibration& calibration);
// The rectified geometry of an image resampled from the calibration's size to `size`: pixel centres map as
// u' = (u + 0.5) * size.width / image_size.width - 0.5 (likewise v), which both cv::resize (INTER_AREA) and a
// JPEG decoder's DCT scaling follow. Metric quantities (baseline, rotations) are unchanged.
RectifiedGeometry scaled_geometry(const RectifiedGeometry& geometry, cv::Size size);
// The calibration of the same rig seen at `size` (camera matrices scaled as above, distortion unchanged).
StereoCalibration scaled_calibration(const StereoCalibration& calibration, cv::Size size);

class Rectifier {
 public:
  explicit Rectifier(const StereoCalibration& calibration);
  // Rectifies images of processing_size (the camera's images resampled to it) into scaled_geometry().
  Rectifier(const StereoCalibration& calibration, cv::Size processing_size);

  const RectifiedGeometry& geometry() const { return geometry_; }
  // Remaps one captured pair into the rectified frames; outputs are reused when already allocated.
  void rectify(const cv::Mat& left, const cv::Mat& right, cv::Mat& left_rectified, cv::Mat& right_rectified) const;
  void rectify_left(const cv::Mat& left, cv::Mat& left_rectified) const;
  // Remaps only the pixels of region (clipped to the image) of the right eye, for region-of-interest stereo;
  // right_rectified is allocated at the image size when it is not, and left as it is outside the region.
  void rectify_right_region(const cv::Mat& right, const cv::Rect& region, cv::Mat& right_rectified) const;

 private:
  RectifiedGeometry geometry_;
  cv::Mat left_map_xy_, left_map_fraction_;
  cv::Mat right_map_xy_, right_map_fraction_;
};

}  // namespace smc::stereo
