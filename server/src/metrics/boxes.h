// Bounding boxes of report 3.5 ("Bounding Boxes"): for a region of the silhouette (whole, upper or lower
// body) the axis-aligned box and the box aligned with the region's principal axis (width along the axis,
// height across it, both the extents of the pixel squares); and the 3D box of the person from the 3D points
// of its valid disparities sampled on a grid, with robust (2nd/98th percentile) limits against the SAD
// window's bleeding over the silhouette's edge.
// Thread-safety: region_boxes is stateless; Box3dEstimator is not thread-safe (sample buffers).
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "core/result.h"
#include "stereo/depth_lookup.h"

namespace smc::metrics {

// Boxes of the non-zero pixels of mask inside roi; axis: the region's principal axis (an invalid one gives
// an unrotated box). Invalid when roi holds no pixel.
core::RegionBoxes region_boxes(const cv::Mat& mask, const cv::Rect& roi, const core::PrincipalAxis& axis);

class Box3dEstimator {
 public:
  // Samples mask pixels inside bbox on a grid (about kTargetSamples of them) and reprojects those with a valid
  // disparity in `depth` (which should be restricted to the silhouette). Invalid with fewer than kMinSamples.
  core::Box3d estimate(const cv::Mat& mask, const cv::Rect& bbox, const stereo::DepthLookup& depth);

  static constexpr int kTargetSamples = 400;
  static constexpr std::size_t kMinSamples = 10;

 private:
  std::vector<double> x_m_, y_m_, z_m_;
};

}  // namespace smc::metrics
