#include "metrics/boxes.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "pose/moments.h"

namespace smc::metrics {
namespace {

constexpr double kLowPercentile = 0.02, kHighPercentile = 0.98;

// The value at fraction q of the sorted values (nth_element: linear time, reorders the buffer).
double percentile(std::vector<double>& values, double q) {
  const auto index = static_cast<std::ptrdiff_t>(std::lround(q * static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + index, values.end());
  return values[static_cast<std::size_t>(index)];
}

}  // namespace

core::RegionBoxes region_boxes(const cv::Mat& mask, const cv::Rect& roi, const core::PrincipalAxis& axis) {
  core::RegionBoxes boxes;
  if (roi.empty()) return boxes;
  const cv::Rect tight = cv::boundingRect(mask(roi)) + roi.tl();
  if (tight.empty()) return boxes;
  boxes.axis_aligned = cv::Rect2d(tight);
  const double angle_rad = axis.valid ? axis.angle_rad : 0.0;
  const cv::Point2d origin = axis.valid ? axis.centroid : cv::Point2d(tight.x, tight.y);
  const pose::AxisExtent e = pose::axis_extent(mask, tight, origin, angle_rad);
  if (!e.valid) return boxes;
  const cv::Point2d along = pose::axis_direction(angle_rad), across(-along.y, along.x);
  // Pixel centres span max - min; the middle of that span is the box centre in both directions.
  const cv::Point2d centre =
      origin + along * (0.5 * (e.min_along + e.max_along)) + across * (0.5 * (e.min_across + e.max_across));
  boxes.oriented =
      cv::RotatedRect(cv::Point2f(static_cast<float>(centre.x), static_cast<float>(centre.y)),
                      cv::Size2f(static_cast<float>(e.length_along()), static_cast<float>(e.length_across())),
                      static_cast<float>(angle_rad * 180.0 / CV_PI));
  boxes.valid = true;
  return boxes;
}

core::Box3d Box3dEstimator::estimate(const cv::Mat& mask, const cv::Rect& bbox, const stereo::DepthLookup& depth) {
  core::Box3d box;
  x_m_.clear();
  y_m_.clear();
  z_m_.clear();
  if (bbox.empty()) return box;
  const int stride = std::max(1, static_cast<int>(std::lround(std::sqrt(bbox.area() / (2.0 * kTargetSamples)))));
  const cv::Matx44d q(depth.geometry().Q);  // once, not per sample
  for (int y = bbox.y + stride / 2; y < bbox.y + bbox.height; y += stride) {
    const unsigned char* row = mask.ptr<unsigned char>(y);
    for (int x = bbox.x + stride / 2; x < bbox.x + bbox.width; x += stride) {
      if (row[x] == 0) continue;
      const cv::Point2d pixel(x, y);
      // A radius of 0 reads the pixel's own disparity, without counting it as a key point look-up.
      const std::optional<double> disparity_px = depth.roi_average(pixel, 0);
      if (!disparity_px) continue;
      const cv::Vec4d h = q * cv::Vec4d(x, y, *disparity_px, 1.0);  // as RectifiedGeometry::reproject
      x_m_.push_back(h[0] / h[3]);
      y_m_.push_back(h[1] / h[3]);
      z_m_.push_back(h[2] / h[3]);
    }
  }
  if (x_m_.size() < kMinSamples) return box;
  box.min_m = {percentile(x_m_, kLowPercentile), percentile(y_m_, kLowPercentile), percentile(z_m_, kLowPercentile)};
  box.max_m = {percentile(x_m_, kHighPercentile), percentile(y_m_, kHighPercentile), percentile(z_m_, kHighPercentile)};
  box.valid = true;
  return box;
}

}  // namespace smc::metrics
