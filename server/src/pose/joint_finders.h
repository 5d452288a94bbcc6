// The key-point searches of report 3.4 on a silhouette mask (image y grows downward):
// - march_to_edge: walk from a point along a direction to the silhouette's edge ("the pixel with the highest
//   y component that follows the angle of the principal axis originating from the centre of mass" for the
//   head; the scan orthogonal to the principal axis for the hips), tolerating holes of a few pixels;
// - farthest_lower_pixels: eq. 3.8 and 3.9, the pixels farthest from the centre of mass below it, one with
//   x <= x_com and one with x >= x_com;
// - local_centroid: centroid of the silhouette near a point (moves a foot from the toe tip to the foot).
// Thread-safety: stateless functions.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <optional>

namespace smc::pose {

bool inside(const cv::Mat& mask, const cv::Point2d& p);
// True when p or one of its 8 neighbours is inside the mask.
bool near_inside(const cv::Mat& mask, const cv::Point2d& p);

// Last point (on the ray) inside the silhouette walking from `from` along the unit vector `direction` in
// half-pixel steps; the
// walk ends after max_gap_px of consecutive background once inside, or after max_start_px when it never
// entered the silhouette (the start may lie outside it, e.g. a centre of mass between spread legs).
std::optional<cv::Point2d> march_to_edge(const cv::Mat& mask, const cv::Point2d& from, const cv::Point2d& direction,
                                         double max_gap_px, double max_start_px = 0.0);

// The silhouette's edge lies up to the SAD window's half width outside the body (stereo fattens the foreground),
// the image's own intensity edge does not: the point within max_inset_px of from along the unit vector inward
// (from one pixel outside) where the grey level steps the most, the step a mean over the pixels half_band_px
// either side across inward; nullopt when no step reaches min_step grey levels.
std::optional<cv::Point2d> intensity_edge_along(const cv::Mat& gray, const cv::Point2d& from, const cv::Point2d& inward,
                                                int half_band_px, int max_inset_px, double min_step);

// Eq. 3.8 (index 0: x <= x_com) and 3.9 (index 1: x >= x_com) over the rows from first_row on (the lower body).
std::array<std::optional<cv::Point>, 2> farthest_lower_pixels(const cv::Mat& mask, const cv::Rect& bbox,
                                                              const cv::Point2d& com, int first_row);

// Whether both tips lie within kOneFootSpanRatio body heights of each other, i.e. on one foot (false when either
// is missing).
bool tips_on_one_foot(const std::array<std::optional<cv::Point>, 2>& tips, double height_px);

// Eq. 3.8/3.9 miss a lifted foot on the planted foot's side of x_com: the planted foot, lower, is farther from
// the centre of mass on both sides, so both tips fall on it. When the tips lie within kOneFootSpanRatio body
// heights of each other, the lower (planted) tip stays and the other becomes the pixel of the feet's band (the
// kFeetBandRatio rows above the planted tip) farthest from it, if that lies beyond the planted foot (farther than
// the other tip by kBeyondFootRatio); else (feet together, a frontal stance) the tips are kept. Index 0 stays at
// the smaller x.
std::array<std::optional<cv::Point>, 2> separate_feet(const cv::Mat& mask, const cv::Rect& bbox,
                                                      const std::array<std::optional<cv::Point>, 2>& tips,
                                                      double height_px);

// Seen from the front the legs stand side by side, and the far foot, higher in the image, is nearer the centre of
// mass than the near foot's inner edge: eq. 3.8/3.9 put both tips on the near foot. Here the legs are split at the
// gap between them (its median column over the rows of the lowest quarter of the body from first_row on) and
// followed down from the lowest row the gap separates them, each through its own pixels: a leg's tip is the middle
// of its last row (where the feet touch, each keeps its side of the gap). None when fewer than 3 rows show a gap
// (the legs overlap). Index 0 is the leg at smaller x.
std::optional<std::array<std::optional<cv::Point>, 2>> frontal_leg_tips(const cv::Mat& mask, const cv::Rect& bbox,
                                                                        int first_row, double height_px);

// Centroid of the mask's pixels within radius_px of p (p itself when none), only those at first_row or below.
cv::Point2d local_centroid(const cv::Mat& mask, const cv::Point& p, double radius_px, int first_row = 0);

// True when p lies on the outermost pixel ring of the image: a point there may be cut off by the frame.
bool on_image_border(const cv::Mat& mask, const cv::Point& p);

}  // namespace smc::pose
