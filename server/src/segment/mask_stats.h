// Count, bounding box and centre of mass (eq. 3.1, 3.2) of a binary mask in one pass that skips empty runs
// eight pixels at a time: cheaper than countNonZero + boundingRect + moments, which each read the mask.
// Thread-safety: stateless.
#pragma once

#include <opencv2/core.hpp>

namespace smc::segment {

struct MaskStats {
  int count = 0;
  cv::Rect bbox;       // image coordinates; empty when count is 0
  cv::Point2d com_px;  // centre of mass, image coordinates
};

// Statistics of the non-zero pixels of mask (CV_8U) inside roi.
MaskStats mask_stats(const cv::Mat& mask, const cv::Rect& roi);

}  // namespace smc::segment
