// Options of the stereo stage (report 3.3, "Disparity Map"), defaults from the report: SAD correlation with
// a 9x9 mask, texture and uniqueness validation off, surface validation (speckle removal) with size 255.
// Thread-safety: a value.
#pragma once

#include <opencv2/core/types.hpp>

#include <string>
#include <vector>

namespace smc::stereo {

enum class MatcherKind { kBlockMatching, kSemiGlobal };

struct StereoOptions {
  MatcherKind matcher = MatcherKind::kBlockMatching;  // "bm" = OpenCV StereoBM (SAD, as the report), "sgbm"
  int num_disparities = 32;  // disparity range searched, multiple of 16; 32 px covers 0.9 m..infinity at 320x240
  // Issue 7: the range searched is at least the disparity of this depth at the processing size, rounded up to a
  // multiple of 16 (with_depth_range), so a larger image still sees a person this near: 48 at 1280x720, where
  // 32 px stop at 3.6 m. The nearest distance the product supports; 0: num_disparities exactly.
  double nearest_depth_m = 2.5;
  int min_disparity = 0;          // 0: objects at infinity can be seen (report 3.3, "Disparity Range")
  int block_size = 9;             // correlation mask (report: 9x9)
  int prefilter_cap = 31;         // normalised-response prefilter, stands in for the Triclops edge option
  int texture_threshold = 0;      // texture validation, off as in the report
  int uniqueness_ratio = 0;       // uniqueness validation, off as in the report
  int speckle_window_size = 255;  // surface validation: components smaller than this are removed (report: 255)
  int speckle_range = 2;          // max disparity difference (pixels) inside one surface component
  int roi_radius_px = 4;          // ROI half size for the depth look-up (report 3.3, "Individual Coordinates")
  int roi_max_radius_px = 12;     // the ROI grows up to this half size before falling back to the body depth
  // Issue 7: match only where the segmentation reads disparity (around the motion, the tracked person and, on
  // the frames the floor is refitted, the floor's rows); the full frame when the disparity preview is watched.
  // false: the full frame on every frame, as the report's system did.
  bool region_of_interest = true;
  // The regions: the boxes of the motion and of the remembered person grown by roi_margin_px, or (with
  // roi_search_window) the segmenter's whole search windows, which keeps every result identical to full-frame
  // stereo; without it, only disparities far from the person (which the search window could still reach) differ.
  int roi_margin_px = 32;
  bool roi_search_window = false;
  // Issue 7, both cores: a tall stereo region is matched as two horizontal bands on two threads (when OpenCV
  // has more than one); false: one StereoBM call per region.
  bool band_split = true;
  // Issue 7: the size images are rectified, matched and segmented at (the camera's images resampled to it, the
  // calibration scaled accordingly); results are reported in the camera's rectified pixels. 0 x 0: the camera's.
  int process_width = 0;
  int process_height = 0;

  cv::Size process_size() const { return {process_width, process_height}; }

  std::vector<std::string> validate() const;
};

// options with num_disparities raised to cover nearest_depth_m for a rig of focal_px * baseline_m (pixel metres).
StereoOptions with_depth_range(const StereoOptions& options, double focal_baseline_px_m);

// The largest disparity the matcher searches, pixels (min_disparity + num_disparities - 1, at least 0).
int largest_disparity_px(const StereoOptions& options);

// The part of a left image of this size where the matcher can give a surface at this disparity (pixels) its
// disparity: left of it the surface's correlation window in the right image reaches beyond that image's left
// edge (stereo/matcher.h drops such matches), and the window needs its half size at every edge (at 320x240
// with a 9x9 window, a surface at disparity 10: columns 14..315, rows 4..235).
cv::Rect matchable_area(const cv::Size& image_size, const StereoOptions& options, double surface_disparity_px);

std::string to_string(MatcherKind kind);
// Parses "bm" or "sgbm"; throws core::InputError otherwise.
MatcherKind matcher_kind_from_string(const std::string& text);

}  // namespace smc::stereo
