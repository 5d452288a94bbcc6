// The floor as a plane in disparity space, d = a*u + b*v + c (a plane of the scene maps to a plane of
// (u, v, d)), so that floor pixels inside the person's disparity band can be removed (report 3.2 step 4 keeps
// everything at the person's depth, and the floor at the feet is at that depth too). Fitted by RANSAC with a
// fixed-seed generator over a subsample of the valid disparities in the lower part of the image, refreshed
// every few frames and smoothed; rejected unless it slopes like a floor seen from above. A surface facing the
// camera that holds a large share of the samples at one disparity (a wall close behind the person, report 5.1) is
// left out of the fit first, with the rows it fills: with it, a plane through the wall and the floor's far end
// won. The fit also measures the disparity noise of the floor (SAD on a slanted, textured floor scatters by
// several tenths of a pixel), so that the floor can be removed with a margin that covers it.
// Thread-safety: not thread-safe (keeps the model and sample buffers).
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "stereo/rectification.h"

namespace smc::segment {

class FloorPlane {
 public:
  // Fits when the model is invalid or refresh_frames frames have passed since the last fit. Samples inside
  // `exclude` (the last person's box) are skipped. Returns valid().
  // A refit of a valid model at a width of kBandMinWidthPx or more collects its samples over the last
  // sample_bands() frames before it, one band of the lower part's rows per frame (the floor does not move), so
  // that region-of-interest stereo matches a third of the floor's rows on each of those frames rather than all
  // of them on one (issue 7: that frame's stereo had doubled, the tail of the latency). A first fit, and any
  // fit below that width, reads the whole lower part of its own frame.
  bool update(const cv::Mat& disparity16, const stereo::RectifiedGeometry& geometry, const cv::Rect& exclude,
              int refresh_frames);
  bool valid() const { return valid_; }
  void reset();
  // The rows whose disparity the next update() reads (a band, or the whole lower part), else empty.
  cv::Rect due_region(int refresh_frames, cv::Size image) const;
  // The rows a fit samples: the lower part of the image, full width.
  static cv::Rect sample_region(cv::Size image);
  // The bands a refit of a valid model collects its samples from, one per frame, and band `band` of them.
  static int sample_bands(cv::Size image, int refresh_frames);
  static cv::Rect sample_band(cv::Size image, int band, int bands);
  static constexpr int kBandMinWidthPx = 480;
  static constexpr int kBands = 3;
  // Factor on the fit's disparity tolerances (inlier bands, noise window) for an image of this size.
  static double disparity_tolerance_scale(cv::Size image);

  double disparity_at(double u, double v) const { return a_ * u + b_ * v + c_; }
  // Height of the camera above the floor, f*B / |n| with n = (a f, b f, a cx + b cy + c) the plane's normal in
  // the camera frame. A pixel with disparity d is camera_height_m() * (d - disparity_at(u, v)) / d above it.
  double camera_height_m() const { return camera_height_m_; }
  // Robust standard deviation (1.4826 MAD) of the floor's disparities about the plane, pixels.
  double noise_px() const { return noise_px_; }

 private:
  // The band of this refit cycle that update() collects on the frame frames_since_fit frames after the last
  // fit, or -1 on the frames that collect nothing.
  static int band_at(int frames_since_fit, int bands, int refresh_frames);
  // Adds the samples of rows (stride-aligned to the lower part's first row) outside exclude.
  void collect_samples(const cv::Mat& disparity16, const cv::Rect& rows, const cv::Rect& exclude);
  bool fit(const cv::Mat& disparity16, cv::Vec3d& plane, double& noise_px);
  void set_plane(const cv::Vec3d& plane, double noise_px, const stereo::RectifiedGeometry& geometry);

  bool valid_ = false;
  int frames_since_fit_ = 0;
  int fits_ = 0;
  double a_ = 0, b_ = 0, c_ = 0;
  double camera_height_m_ = 0;
  double noise_px_ = 0;
  std::vector<cv::Point3f> samples_;  // (u, v, d) reused between fits
  std::vector<float> residuals_;
  std::vector<cv::Point3f> by_row_;  // drop_frontal_surface's scratch
};

}  // namespace smc::segment
