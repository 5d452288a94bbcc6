// Disparity filtering (report 3.2 step 4): inside a search window, keep the pixels whose disparity lies in a
// band around the person's disparity (their depth +- depth_band_m), drop those within floor_margin_m of the
// fitted floor plane or within kFloorNoiseSigmas of its measured disparity noise (whichever is more: a noisy
// floor would otherwise survive in speckles that join the feet), then clean up with a 3x3 opening (isolated floor and
// speckle survivors) and a closing (holes of the SAD disparity), both with square kernels so that open-then-close is
// erode 3, dilate 3 + k - 1, erode k (the two dilations compose). Works on the window only; buffers are image-size and
// reused. Thread-safety: not thread-safe (owns the buffers).
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "segment/binary_morphology.h"
#include "segment/floor_plane.h"
#include "stereo/rectification.h"

namespace smc::segment {

// Inclusive disparity range in OpenCV's fixed point (pixels * 16).
struct DisparityBand {
  int low16 = 1;
  int high16 = 0;
  bool contains(int disparity16) const { return disparity16 >= low16 && disparity16 <= high16; }
  bool empty() const { return high16 < low16; }
};

// Disparities of the depths depth(disparity_px) +- depth_band_m (eq. 2.3); the near end is clamped to 0.1 m.
DisparityBand band_around(double disparity_px, double depth_band_m, const stereo::RectifiedGeometry& geometry);

inline constexpr double kFloorNoiseSigmas = 1.5;

// Report 5.1: the disparity filter fails when the person comes close to the background, which then lies in the
// band and joins the silhouette. Such a surface shows as a peak of the disparities in the window outside the
// person's box, at least kMinBackgroundGapM behind the person (person_px: the person's nearest surface); the
// band's far end is then moved in front of it: past the peak's spread, and at least halfway to the person.
// The floor is left out where it may reach the band (it spreads over many disparities but is removed anyway).
// Returns the band unchanged when no such peak holds min_peak_fraction of the window's valid disparities.
inline constexpr double kMinBackgroundGapM = 0.2;  // nearer surfaces cannot be told from the person's own depths
DisparityBand cut_before_background(const DisparityBand& band, double person_px, const cv::Mat& disparity16,
                                    const cv::Rect& window, const cv::Rect& person_box, const FloorPlane* floor,
                                    const stereo::RectifiedGeometry& geometry, double min_peak_fraction,
                                    std::vector<int>& histogram);

// The floor removal also takes the lowest part of a foot standing on the floor: near its contact the foot's
// disparity is the floor's, and the noise rule reaches kFloorNoiseSigmas * noise up from it (10-20 cm on a
// noisy floor: the whole foot). Restores it under each column of the person's mask, from the column's lowest
// pixel down to the floor's row at the column's own disparity at most: the pixels in the band that the
// floor_margin_m rule alone keeps and whose disparity is the column's own within kFloorNoiseSigmas of the
// floor's noise (the same surface: the floor seen under the crotch or a hand is much farther), across runs of
// up to max_gap_px pixels without a disparity. Writes 255 into feet_mask, which holds the person already (image
// size); returns the box of what it wrote (empty: nothing). bottoms: the caller's scratch, reused from frame to
// frame.
cv::Rect restore_floor_contact(const cv::Mat& disparity16, const cv::Mat& person_mask, const cv::Rect& person_box,
                               const DisparityBand& band, const FloorPlane& floor, double floor_margin_m,
                               int max_gap_px, cv::Mat& feet_mask, std::vector<int>& bottoms);

class DisparityFilter {
 public:
  explicit DisparityFilter(int close_kernel_px);

  // Returns the cleaned region (CV_8U 0/255, image size, zero outside region_rect()); valid until the next call.
  // floor: nullptr when the floor is not to be removed.
  const cv::Mat& filter(const cv::Mat& disparity16, const cv::Rect& window, const DisparityBand& band,
                        const FloorPlane* floor, double floor_margin_m);
  // Everything non-zero in the region lies inside this rectangle (empty when the region is empty).
  const cv::Rect& region_rect() const { return region_rect_; }

 private:
  void remove_floor(const cv::Mat& disparity16, const cv::Rect& window, const DisparityBand& band,
                    const FloorPlane& floor, double floor_margin_m);

  int close_radius_px_ = 0;
  int grow_px_ = 0;
  BinaryMorphology morphology_;
  cv::Mat band_;                        // zero outside written_
  cv::Mat eroded_, dilated_, cleaned_;  // zero outside region_rect_
  cv::Rect written_, region_rect_;
};

}  // namespace smc::segment
