#include "pose/moments.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace smc::pose {
namespace {

// Raw moments of a sub-rectangle relative to `origin`, so that parts of one box can be added and subtracted.
struct RawMoments {
  double m00 = 0, m10 = 0, m01 = 0, m20 = 0, m11 = 0, m02 = 0;
};

// Sums per row, branch-free so that the compiler vectorises them (cv::moments on a binary image first makes
// a thresholded copy of it). Coordinates relative to roi's corner, as cv::moments on mask(roi).
RawMoments raw_moments(const cv::Mat& mask, const cv::Rect& roi) {
  RawMoments r;
  for (int y = 0; y < roi.height; ++y) {
    const unsigned char* row = mask.ptr<unsigned char>(roi.y + y) + roi.x;
    int first = 0, last = 0;
    if (!row_span(row, 0, roi.width, first, last)) continue;
    int count = 0, sum_x = 0, sum_xx = 0;  // at most 2^15 columns: sum_xx fits for any image OpenCV reads
    for (int x = first; x <= last; ++x) {
      const int on = row[x] != 0 ? 1 : 0;
      count += on;
      sum_x += on * x;
      sum_xx += on * x * x;
    }
    const double yd = y;
    r.m00 += count;
    r.m10 += sum_x;
    r.m01 += yd * count;
    r.m20 += sum_xx;
    r.m11 += yd * sum_x;
    r.m02 += yd * yd * count;
  }
  return r;
}

RawMoments minus(const RawMoments& a, const RawMoments& b) {
  return {a.m00 - b.m00, a.m10 - b.m10, a.m01 - b.m01, a.m20 - b.m20, a.m11 - b.m11, a.m02 - b.m02};
}

// Central moments and the image-coordinate centroid of raw moments measured from origin.
RegionMoments central(const RawMoments& r, const cv::Point& origin) {
  RegionMoments out;
  if (r.m00 <= 0.5) return out;  // no pixel (allow for rounding of the subtraction)
  const double cx = r.m10 / r.m00, cy = r.m01 / r.m00;
  out.area_px = std::round(r.m00);
  out.centroid = {cx + origin.x, cy + origin.y};
  out.mu20 = std::max(0.0, r.m20 - cx * r.m10);
  out.mu11 = r.m11 - cx * r.m01;
  out.mu02 = std::max(0.0, r.m02 - cy * r.m01);
  return out;
}

}  // namespace

RegionMoments region_moments(const cv::Mat& mask, const cv::Rect& roi) {
  return central(raw_moments(mask, roi), roi.tl());
}

core::PrincipalAxis principal_axis(const RegionMoments& m) {
  core::PrincipalAxis axis;
  if (m.area_px < 2) return axis;
  axis.centroid = m.centroid;
  axis.angle_rad = 0.5 * std::atan2(2.0 * m.mu11, m.mu20 - m.mu02);  // eq. 3.7
  // Eigenvalues of the inertia matrix [[mu20, mu11], [mu11, mu02]].
  const double mean = 0.5 * (m.mu20 + m.mu02);
  const double spread = std::hypot(0.5 * (m.mu20 - m.mu02), m.mu11);
  const double major = mean + spread, minor = mean - spread;
  if (major <= 0) return axis;  // a single point
  axis.elongation = minor > major / (kMaxElongation * kMaxElongation) ? std::sqrt(major / minor) : kMaxElongation;
  axis.valid = true;
  return axis;
}

cv::Point2d axis_direction(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }

BodyRegions body_regions(const cv::Mat& mask, const cv::Rect& bbox) {
  BodyRegions regions;
  regions.bbox = bbox;
  const RawMoments whole = raw_moments(mask, bbox);
  regions.whole = central(whole, bbox.tl());
  if (regions.whole.area_px <= 0) return regions;
  const int bottom = bbox.y + bbox.height;
  regions.split_row = std::clamp(static_cast<int>(std::ceil(regions.whole.centroid.y)), bbox.y, bottom);
  regions.upper_rect = cv::Rect(bbox.x, bbox.y, bbox.width, regions.split_row - bbox.y);
  regions.lower_rect = cv::Rect(bbox.x, regions.split_row, bbox.width, bottom - regions.split_row);
  const RawMoments upper = raw_moments(mask, regions.upper_rect);
  regions.upper = central(upper, bbox.tl());
  regions.lower = central(minus(whole, upper), bbox.tl());
  return regions;
}

bool row_span(const unsigned char* row, int begin, int end, int& first, int& last) {
  int i = begin;
  for (; i + 8 <= end; i += 8) {  // skip empty runs eight pixels at a time
    std::uint64_t word;
    std::memcpy(&word, row + i, sizeof word);
    if (word != 0) break;
  }
  while (i < end && row[i] == 0) ++i;
  if (i == end) return false;
  first = i;
  int j = end - 1;
  while (row[j] == 0) --j;
  last = j;
  return true;
}

AxisExtent axis_extent(const cv::Mat& mask, const cv::Rect& roi, const cv::Point2d& origin, double angle_rad) {
  AxisExtent e;
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  double min_a = std::numeric_limits<double>::max(), max_a = -min_a, min_c = min_a, max_c = -min_a;
  for (int y = roi.y; y < roi.y + roi.height; ++y) {
    int first = 0, last = 0;
    if (!row_span(mask.ptr<unsigned char>(y), roi.x, roi.x + roi.width, first, last)) continue;
    const double dy = y - origin.y;
    for (const int x : {first, last}) {  // both projections are linear in x: the row's ends bound them
      const double dx = x - origin.x;
      const double along = dx * c + dy * s, across = -dx * s + dy * c;
      min_a = std::min(min_a, along);
      max_a = std::max(max_a, along);
      min_c = std::min(min_c, across);
      max_c = std::max(max_c, across);
    }
  }
  if (max_a < min_a) return e;
  e = {true, min_a, max_a, min_c, max_c};
  return e;
}

}  // namespace smc::pose
