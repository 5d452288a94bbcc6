// Measurements of a segmented person's mask (report 3.2 step 5 and eq. 3.1, 3.2): bounding box, area,
// centre of mass, and the person's disparity as the interquartile mean of the mask's valid disparities (robust
// to the background that the SAD window bleeds over the silhouette's edge, like a median, but not stepping in
// the 1/16 px quanta of the matcher, which at 3.5 m are 2.6 cm of depth) with its depth (eq. 2.3).
// Thread-safety: stateless functions.
#pragma once

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

#include "segment/disparity_filter.h"
#include "segment/segmenter.h"
#include "stereo/rectification.h"

namespace smc::segment {

// Fills found, bbox, com_px and area_px of `silhouette` from `mask` (CV_8U, non-zero inside; only the
// pixels inside `roi` are read). found is false for an empty mask.
void describe_mask(const cv::Mat& mask, const cv::Rect& roi, Silhouette& silhouette);

// Interquartile mean disparity (pixels) of the mask's pixels inside roi whose disparity lies in band; nullopt
// when none. histogram: scratch buffer, reused between calls.
std::optional<double> robust_disparity(const cv::Mat& disparity16, const cv::Mat& mask, const cv::Rect& roi,
                                       const DisparityBand& band, std::vector<int>& histogram);

// The silhouette's height in metres at its depth (its box's rows); NaN without a depth.
double silhouette_height_m(const Silhouette& silhouette, const stereo::RectifiedGeometry& geometry);

// A silhouette from a hand-made or externally segmented mask with a known disparity (tests, tools).
Silhouette silhouette_from_mask(const cv::Mat& mask, double disparity_px, const stereo::RectifiedGeometry& geometry);

}  // namespace smc::segment
