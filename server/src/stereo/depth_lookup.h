// Metric 3D for individual pixels (report 3.3, "Individual Coordinates", and eq. 2.3): the disparity of a
// pixel when it has one, else the average of the valid disparities in a square region of interest around
// it (grown step by step up to a limit), optionally restricted to a mask (the person's silhouette, so that
// background disparities are not averaged in). Counts how often each source was needed, as report 4.3 does.
// Thread-safety: not thread-safe (counters, the band's scratch buffer, also from const members); cheap to
// construct per frame, and without heap allocation when the caller lends it the scratch buffer.
#pragma once

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

#include "core/result.h"
#include "stereo/rectification.h"
#include "stereo/stereo_options.h"

namespace smc::stereo {

struct DepthSample {
  double disparity_px = 0.0;
  core::DepthSource source = core::DepthSource::kNone;
};

// Interquartile mean in pixels of fixed-point disparities (sorted in place): robust like a median, but not stepping
// in the matcher's 1/16 px quanta. values16 must not be empty.
double interquartile_mean_px(std::vector<short>& values16);

class DepthLookup {
 public:
  // disparity16: CV_16S fixed point from Matcher; mask: optional CV_8U, non-zero where samples may come from.
  // scratch: optional buffer for band_disparity() and strip_disparity(), owned by a caller that constructs a lookup
  // every frame, so that its capacity outlives the lookup (issue 7: no per-frame allocation); it must outlive the
  // lookup and not be shared with a lookup used at the same time. Without it the lookup uses a buffer of its own.
  DepthLookup(const cv::Mat& disparity16, const RectifiedGeometry& geometry, const StereoOptions& options,
              const cv::Mat& mask = cv::Mat(), std::vector<short>* scratch = nullptr);

  // Disparity at a pixel: direct, else ROI average; nullopt when the largest ROI holds no valid disparity.
  std::optional<DepthSample> disparity_at(const cv::Point2d& pixel);
  // 3D point of a pixel in the rectified left camera frame; nullopt as above.
  std::optional<cv::Point3d> point_at(const cv::Point2d& pixel, core::DepthSource* source = nullptr);
  // Mean valid disparity in a square of half size radius (mask-aware); nullopt when none.
  std::optional<double> roi_average(const cv::Point2d& pixel, int radius_px) const;
  // Interquartile mean (sub-pixel) of the valid disparities of a band of rows from `from` to `to`: in each row
  // the mask run (without a mask: the run of valid disparities) through the segment's point, only its middle
  // inner_fraction, since the SAD window fattens the silhouette's edges. Many interior pixels of one body part:
  // far steadier than one pixel. nullopt when the band holds no valid disparity.
  std::optional<double> band_disparity(const cv::Point2d& from, const cv::Point2d& to, double inner_fraction) const;
  // The same over a strip of the segment's rows: in each, the valid disparities within half_width_px of the
  // segment's point (mask-aware). For one limb where a row's run spans two: seen from the front the legs merge in the
  // mask, and the middle of their run lies between them, where the SAD window mixes both legs' depths.
  std::optional<double> strip_disparity(const cv::Point2d& from, const cv::Point2d& to, int half_width_px) const;

  // Median of the valid disparities in region that lie outside the mask (the surface behind or beside the person);
  // nullopt with fewer than min_count of them.
  std::optional<double> median_outside_mask(const cv::Rect& region, int min_count) const;

  const RectifiedGeometry& geometry() const { return geometry_; }
  const StereoOptions& options() const { return options_; }
  const cv::Mat& disparity16() const { return disparity16_; }  // the matcher's map it reads (CV_16S, 1/16 px)
  // Whether a fixed-point disparity of that map is one (not StereoBM's invalid mark, nor 0, "at infinity").
  bool valid(short value16) const { return value16 >= min_valid_; }
  const core::DepthLookupStats& stats() const { return stats_; }
  void count_body_depth_fallback() { ++stats_.body_depth; }
  void count_body_part_depth() { ++stats_.body_part; }

 private:
  bool valid_at(int x, int y) const;
  bool in_run(int x, int y) const;  // inside the mask, or (no mask) a valid disparity
  // The interquartile mean over the rows from `from` to `to` of the columns each reads: the middle inner_fraction of
  // its run (half_width_px < 0), else within half_width_px of the segment's point.
  std::optional<double> rows_disparity(const cv::Point2d& from, const cv::Point2d& to, double inner_fraction,
                                       int half_width_px) const;
  // Resolved at each use rather than stored as one pointer, so that a copied lookup does not point into another.
  std::vector<short>& band_values() const { return scratch_ != nullptr ? *scratch_ : own_scratch_; }

  const cv::Mat& disparity16_;
  const RectifiedGeometry& geometry_;
  StereoOptions options_;
  cv::Mat mask_;
  int min_valid_ = 0;
  core::DepthLookupStats stats_;
  std::vector<short>* scratch_ = nullptr;   // the caller's, or nullptr
  mutable std::vector<short> own_scratch_;  // band_disparity's values when the caller lends none
};

}  // namespace smc::stereo
