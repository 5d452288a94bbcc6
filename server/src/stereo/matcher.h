// Correlation stereo on a rectified grey pair (report 2.1.1 eq. 2.4 SAD, 3.3): OpenCV's StereoBM, the same
// SAD block matching as the Bumblebee's Triclops, or StereoSGBM as an option. Output: CV_16S disparity in
// OpenCV's fixed point (pixels * 16), negative where there is none.
// Left edge: StereoBM gives nothing in its input's first (max disparity + block/2) columns. Both images are
// continued beyond their left edge by their first column, and a disparity whose window in the right image
// reaches that continuation is dropped, so a column has every disparity whose match the right image holds.
// Region-of-interest stereo (issue 7): compute_region() matches only a crop around a region, grown by the reach
// of the prefilter, the correlation window and the disparity range (plus a margin for the speckle filter), and
// copies the region's disparities into the full-size output, so that inside the region they are those of the
// full-frame match. StereoBM is local, so this holds pixel for pixel except for a speckle component cut by the
// crop's edge; SGBM aggregates along whole image paths and has no regions (supports_regions() is false).
// Band split (issue 7, both cores): with stereo.band_split and more than one OpenCV thread, a tall region is
// matched as two horizontal bands, each through its own StereoBM on its own thread (cv::parallel_for_); each
// band's crop reaches beyond the band as a region's crop does, so the disparities are those of the region's
// match except, again, for a speckle component cut by the crop's edge. (StereoBM splits only images whose
// width times disparities is large, never the crops of a person.)
// Thread-safety: not thread-safe (the matcher owns scratch buffers); use one per thread.
#pragma once

#include <opencv2/calib3d.hpp>

#include <array>

#include "stereo/stereo_options.h"

namespace smc::stereo {

inline constexpr int kDisparityScale = 16;  // OpenCV's fixed point: disparity * 16

class Matcher {
 public:
  explicit Matcher(const StereoOptions& options);

  // left/right: rectified 8-bit grey of equal size; disparity16 is reused when already allocated.
  void compute(const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity16);
  const StereoOptions& options() const { return options_; }

  bool supports_regions() const { return options_.matcher == MatcherKind::kBlockMatching; }
  // StereoBM's mark for "no disparity": (min_disparity - 1) * 16.
  short invalid_value() const { return static_cast<short>((options_.min_disparity - 1) * kDisparityScale); }
  // The rectangle of both images that compute_region() matches for a region, clipped to the image; the right
  // image must be rectified there.
  cv::Rect crop_for(const cv::Rect& region, cv::Size image) const;
  // Writes the disparities of region (clipped to the image) into disparity16, which must be CV_16S of the
  // images' size; pixels outside the region are left as they are. Needs supports_regions().
  void compute_region(const cv::Mat& left, const cv::Mat& right, const cv::Rect& region, cv::Mat& disparity16);

  // Extra pixels matched around a region so that a surface crossing its edge keeps enough of its extent for
  // the speckle filter (surface validation) to judge it as the full frame would.
  static constexpr int kSpeckleMarginPx = 8;
  // Crop sizes are rounded up to this so that StereoBM's buffers are reallocated rarely; 32 had added about a
  // quarter to a person's crop at 320x240, for no measurable saving.
  static constexpr int kCropQuantumPx = 16;
  static constexpr int kBands = 2;
  // A region is split only when each band keeps at least this many rows: below it, the rows both crops
  // match twice (their reach beyond the band) cost more than the second thread saves.
  static constexpr int kMinBandRows = 48;
  // The bands a region is matched as on this thread count (1: no split), and the band i of them.
  int bands_for(const cv::Rect& region, int threads) const;
  static cv::Rect band_of(const cv::Rect& region, int band, int bands);

 private:
  // Columns both images are continued by beyond their left edge: the matcher's blind stretch there.
  int left_padding_px() const;
  void match_padded(int slot, const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity16);
  // Drops the disparities whose correlation window in the right image reaches beyond its left edge.
  void drop_matches_beyond_right_edge(cv::Mat& disparity16) const;
  void match_crop(int slot, const cv::Mat& left, const cv::Mat& right, const cv::Rect& region, cv::Mat& disparity16);

  StereoOptions options_;
  // One StereoBM and one scratch crop per band: a StereoBM is not reentrant.
  std::array<cv::Ptr<cv::StereoMatcher>, kBands> matchers_;
  std::array<cv::Mat, kBands> crop_disparity_;
  std::array<cv::Mat, kBands> padded_left_, padded_right_, padded_disparity_;
};

}  // namespace smc::stereo
