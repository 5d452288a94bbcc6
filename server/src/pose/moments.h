// Moments of a binary region (report 3.4, eq. 3.1-3.7): area, centre of mass, second-order central moments
// and the principal axis (axis of least inertia) with its elongation; the split of a silhouette into upper
// and lower body at the centre of mass; the region's extent along and across an axis (level 2 bone, body
// height, principal-axis-aligned boxes of report 3.5). The split is by image rows: the upper body is the
// rows above the centre of mass, the lower body the row of the centre of mass and those below, as in the
// sum of eq. 3.10 (a person is upright, and rows keep the split cheap and the same as the cyclic area).
// Thread-safety: stateless functions.
#pragma once

#include <opencv2/core.hpp>

#include "core/result.h"

namespace smc::pose {

struct RegionMoments {
  double area_px = 0;                   // m00
  cv::Point2d centroid;                 // eq. 3.1, 3.2
  double mu20 = 0, mu11 = 0, mu02 = 0;  // eq. 3.4-3.6, central and not normalised
};

// Moments of the non-zero pixels of mask inside roi, in image coordinates.
RegionMoments region_moments(const cv::Mat& mask, const cv::Rect& roi);

// Eq. 3.7 solved with atan2 (theta = 0.5 atan2(2 mu11, mu20 - mu02), in (-pi/2, pi/2], measured from the image
// x axis toward +y); elongation sqrt(lambda1 / lambda2) of the inertia eigenvalues, capped at kMaxElongation for
// a region without width. Invalid for fewer than two pixels.
inline constexpr double kMaxElongation = 1000.0;
core::PrincipalAxis principal_axis(const RegionMoments& moments);

// Unit vector of an axis angle (cos, sin) in image coordinates.
cv::Point2d axis_direction(double angle_rad);

struct BodyRegions {
  cv::Rect bbox;                    // the whole silhouette
  int split_row = 0;                // first row of the lower body: ceil(y of the centre of mass)
  cv::Rect upper_rect, lower_rect;  // rows of bbox above split_row / from it on (may be empty)
  RegionMoments whole, upper, lower;
};

// bbox must contain every non-zero pixel of mask (Silhouette::bbox does).
BodyRegions body_regions(const cv::Mat& mask, const cv::Rect& bbox);

// Extent of the region's pixels (their centres) along direction (cos, sin of angle) and across it (the
// direction turned by +90 degrees), measured from origin. valid is false when roi holds no pixel.
struct AxisExtent {
  bool valid = false;
  double min_along = 0, max_along = 0;
  double min_across = 0, max_across = 0;
  double length_along() const { return max_along - min_along + 1.0; }  // + 1: each pixel is 1 px wide
  double length_across() const { return max_across - min_across + 1.0; }
};
AxisExtent axis_extent(const cv::Mat& mask, const cv::Rect& roi, const cv::Point2d& origin, double angle_rad);

// First and last non-zero column of row[begin, end); false when there is none. A linear function of x (the
// extent along an axis) and a convex one (the distance to a point) take their extremes over a row's pixels at
// these two, so the searches read each row's two ends instead of every pixel.
bool row_span(const unsigned char* row, int begin, int end, int& first, int& last);

}  // namespace smc::pose
