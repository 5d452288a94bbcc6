#include "stereo/depth_lookup.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/check.h"
#include "stereo/matcher.h"

namespace smc::stereo {

double interquartile_mean_px(std::vector<short>& values16) {
  SMC_CHECK(!values16.empty(), "no disparities to average");
  std::sort(values16.begin(), values16.end());
  const std::size_t lo = values16.size() / 4, hi = std::max(lo + 1, values16.size() - values16.size() / 4);
  long long sum = 0;
  for (std::size_t i = lo; i < hi; ++i) sum += values16[i];
  return static_cast<double>(sum) / static_cast<double>(hi - lo) / kDisparityScale;
}

DepthLookup::DepthLookup(const cv::Mat& disparity16, const RectifiedGeometry& geometry, const StereoOptions& options,
                         const cv::Mat& mask, std::vector<short>* scratch)
    : disparity16_(disparity16), geometry_(geometry), options_(options), mask_(mask), scratch_(scratch) {
  SMC_CHECK(disparity16.type() == CV_16SC1, "CV_16S disparity expected");
  SMC_CHECK(mask.empty() || (mask.type() == CV_8UC1 && mask.size() == disparity16.size()));
  // A disparity of 0 is "at infinity": no depth. Values at or below min_disparity are StereoBM's invalid marks.
  min_valid_ = std::max(1, options.min_disparity * kDisparityScale + 1);
}

bool DepthLookup::valid_at(int x, int y) const {
  if (disparity16_.at<short>(y, x) < min_valid_) return false;
  return mask_.empty() || mask_.at<unsigned char>(y, x) != 0;
}

std::optional<double> DepthLookup::roi_average(const cv::Point2d& pixel, int radius_px) const {
  const int cx = static_cast<int>(std::lround(pixel.x));
  const int cy = static_cast<int>(std::lround(pixel.y));
  const int x0 = std::max(0, cx - radius_px), x1 = std::min(disparity16_.cols - 1, cx + radius_px);
  const int y0 = std::max(0, cy - radius_px), y1 = std::min(disparity16_.rows - 1, cy + radius_px);
  long long sum = 0;
  int count = 0;
  for (int y = y0; y <= y1; ++y) {
    const short* row = disparity16_.ptr<short>(y);
    const unsigned char* mask_row = mask_.empty() ? nullptr : mask_.ptr<unsigned char>(y);
    for (int x = x0; x <= x1; ++x) {
      if (row[x] < min_valid_ || (mask_row != nullptr && mask_row[x] == 0)) continue;
      sum += row[x];
      ++count;
    }
  }
  if (count == 0) return std::nullopt;
  return static_cast<double>(sum) / count / kDisparityScale;
}

bool DepthLookup::in_run(int x, int y) const {
  return mask_.empty() ? disparity16_.at<short>(y, x) >= min_valid_ : mask_.at<unsigned char>(y, x) != 0;
}

std::optional<double> DepthLookup::band_disparity(const cv::Point2d& from, const cv::Point2d& to,
                                                  double inner_fraction) const {
  return rows_disparity(from, to, std::clamp(inner_fraction, 0.0, 1.0), -1);
}

std::optional<double> DepthLookup::strip_disparity(const cv::Point2d& from, const cv::Point2d& to,
                                                   int half_width_px) const {
  return rows_disparity(from, to, 1.0, std::max(0, half_width_px));
}

std::optional<double> DepthLookup::rows_disparity(const cv::Point2d& from, const cv::Point2d& to, double inner_fraction,
                                                  int half_width_px) const {
  const int y0 = std::max(0, static_cast<int>(std::lround(std::min(from.y, to.y))));
  const int y1 = std::min(disparity16_.rows - 1, static_cast<int>(std::lround(std::max(from.y, to.y))));
  const double dy = to.y - from.y;
  const double margin_fraction = 0.5 * (1.0 - inner_fraction);
  std::vector<short>& values = band_values();  // reused: called per joint per frame
  values.clear();
  for (int y = y0; y <= y1; ++y) {
    const double t = std::abs(dy) > 0 ? (y - from.y) / dy : 0.0;
    const int x = static_cast<int>(std::lround(from.x + t * (to.x - from.x)));
    if (x < 0 || x >= disparity16_.cols || (half_width_px < 0 && !in_run(x, y))) continue;
    int first = x, last = x;
    if (half_width_px >= 0) {
      first = std::max(0, x - half_width_px);
      last = std::min(disparity16_.cols - 1, x + half_width_px);
    } else {
      while (first > 0 && in_run(first - 1, y)) --first;
      while (last < disparity16_.cols - 1 && in_run(last + 1, y)) ++last;
      const int margin = static_cast<int>(std::floor(margin_fraction * (last - first + 1)));
      first += margin;
      last -= margin;
    }
    const short* row = disparity16_.ptr<short>(y);
    for (int c = first; c <= last; ++c) {
      if (valid_at(c, y)) values.push_back(row[c]);
    }
  }
  if (values.empty()) return std::nullopt;
  return interquartile_mean_px(values);
}

std::optional<double> DepthLookup::median_outside_mask(const cv::Rect& region, int min_count) const {
  const cv::Rect inside = region & cv::Rect(0, 0, disparity16_.cols, disparity16_.rows);
  std::vector<short>& values = band_values();
  values.clear();
  for (int y = inside.y; y < inside.y + inside.height; ++y) {
    const short* row = disparity16_.ptr<short>(y);
    const unsigned char* mask_row = mask_.empty() ? nullptr : mask_.ptr<unsigned char>(y);
    for (int x = inside.x; x < inside.x + inside.width; ++x) {
      if (row[x] >= min_valid_ && (mask_row == nullptr || mask_row[x] == 0)) values.push_back(row[x]);
    }
  }
  if (values.empty() || static_cast<int>(values.size()) < min_count) return std::nullopt;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return static_cast<double>(*middle) / kDisparityScale;
}

std::optional<DepthSample> DepthLookup::disparity_at(const cv::Point2d& pixel) {
  ++stats_.lookups;
  const int x = static_cast<int>(std::lround(pixel.x));
  const int y = static_cast<int>(std::lround(pixel.y));
  if (x >= 0 && y >= 0 && x < disparity16_.cols && y < disparity16_.rows && valid_at(x, y)) {
    ++stats_.direct;
    return DepthSample{static_cast<double>(disparity16_.at<short>(y, x)) / kDisparityScale, core::DepthSource::kDirect};
  }
  for (int radius = std::max(1, options_.roi_radius_px); radius <= options_.roi_max_radius_px;
       radius = radius * 3 / 2 + 1) {
    if (const std::optional<double> average = roi_average(pixel, radius)) {
      ++stats_.roi_average;
      return DepthSample{*average, core::DepthSource::kRoiAverage};
    }
  }
  ++stats_.failed;
  return std::nullopt;
}

std::optional<cv::Point3d> DepthLookup::point_at(const cv::Point2d& pixel, core::DepthSource* source) {
  const std::optional<DepthSample> sample = disparity_at(pixel);
  if (!sample) return std::nullopt;
  if (source != nullptr) *source = sample->source;
  return geometry_.reproject(pixel, sample->disparity_px);
}

}  // namespace smc::stereo
