#include "core/validation.h"
#include "segment/segmenter.h"

namespace smc::segment {

std::vector<std::string> SegmentOptions::validate() const {
  core::Validator v("segment");
  v.in_range("difference_threshold", difference_threshold, 1, 254);
  v.in_range("min_motion_fraction", min_motion_fraction, 0.0, 0.5);
  v.in_range("max_motion_fraction", max_motion_fraction, min_motion_fraction, 1.0);
  v.in_range("depth_band_m", depth_band_m, 0.05, 5.0);
  v.in_range("search_margin", search_margin, 0.0, 2.0);
  v.in_range("floor_margin_m", floor_margin_m, 0.0, 0.5);
  v.in_range("floor_refresh_frames", floor_refresh_frames, 1, 1000);
  v.odd_in_range("close_kernel_px", close_kernel_px, 1, 31);
  v.in_range("min_person_fraction", min_person_fraction, 0.0, 0.5);
  v.in_range("memory_frames", memory_frames, 0, 100000);
  v.in_range("background_peak_fraction", background_peak_fraction, 0.0, 1.0);
  v.in_range("still_person_interval_frames", still_person_interval_frames, 1, 100000);
  v.in_range("still_person_min_score", still_person_min_score, -10.0, 10.0);
  return v.take();
}

}  // namespace smc::segment
