#include "segment/silhouette.h"

#include <algorithm>

#include "core/check.h"
#include "core/result.h"
#include "segment/mask_stats.h"
#include "stereo/matcher.h"

namespace smc::segment {

void describe_mask(const cv::Mat& mask, const cv::Rect& roi, Silhouette& silhouette) {
  const MaskStats stats = mask_stats(mask, roi);  // eq. 3.1, 3.2 on the binary mask
  silhouette.found = stats.count > 0;
  silhouette.area_px = stats.count;
  silhouette.bbox = stats.bbox;
  silhouette.com_px = stats.com_px;
}

std::optional<double> robust_disparity(const cv::Mat& disparity16, const cv::Mat& mask, const cv::Rect& roi,
                                       const DisparityBand& band, std::vector<int>& histogram) {
  if (band.empty() || roi.empty()) return std::nullopt;
  histogram.assign(static_cast<std::size_t>(band.high16 - band.low16 + 1), 0);
  int count = 0;
  for (int y = roi.y; y < roi.y + roi.height; ++y) {
    const short* d_row = disparity16.ptr<short>(y);
    const unsigned char* m_row = mask.ptr<unsigned char>(y);
    for (int x = roi.x; x < roi.x + roi.width; ++x) {
      if (m_row[x] == 0 || !band.contains(d_row[x])) continue;
      ++histogram[static_cast<std::size_t>(d_row[x] - band.low16)];
      ++count;
    }
  }
  if (count == 0) return std::nullopt;
  // Mean of the values ranked in [count/4, 3 count/4): each bin contributes the part of it in that range.
  const double from = 0.25 * count, to = 0.75 * count;
  double seen = 0, sum = 0, weight = 0;
  for (std::size_t i = 0; i < histogram.size() && seen < to; ++i) {
    const double n = histogram[i];
    const double taken = std::max(0.0, std::min(seen + n, to) - std::max(seen, from));
    sum += taken * (static_cast<double>(i) + band.low16);
    weight += taken;
    seen += n;
  }
  if (weight <= 0) return static_cast<double>(band.low16) / stereo::kDisparityScale;  // unreachable for count > 0
  return sum / weight / stereo::kDisparityScale;
}

double silhouette_height_m(const Silhouette& silhouette, const stereo::RectifiedGeometry& geometry) {
  if (!(silhouette.depth_m > 0) || geometry.focal_px <= 0) return core::kNaN;
  return silhouette.bbox.height * silhouette.depth_m / geometry.focal_px;
}

Silhouette silhouette_from_mask(const cv::Mat& mask, double disparity_px, const stereo::RectifiedGeometry& geometry) {
  SMC_CHECK(mask.type() == CV_8UC1, "CV_8U mask expected, type " << mask.type());
  Silhouette silhouette;
  describe_mask(mask, cv::Rect(0, 0, mask.cols, mask.rows), silhouette);
  silhouette.mask = cv::Mat::zeros(mask.size(), CV_8UC1);
  silhouette.mask.setTo(255, mask);
  silhouette.disparity_px = disparity_px;
  silhouette.depth_m = disparity_px > 0 ? geometry.depth_at_disparity(disparity_px) : 0.0;
  return silhouette;
}

}  // namespace smc::segment
