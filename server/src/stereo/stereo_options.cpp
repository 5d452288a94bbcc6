#include "stereo/stereo_options.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "core/validation.h"

namespace smc::stereo {
namespace {

constexpr int kMinProcessSide = 64, kMaxProcessSide = 8192;

}  // namespace

std::vector<std::string> StereoOptions::validate() const {
  core::Validator v("stereo");
  v.positive_multiple_of("num_disparities", num_disparities, 16);
  v.in_range("num_disparities", num_disparities, 16, 512);
  v.in_range("nearest_depth_m", nearest_depth_m, 0.0, 100.0);
  v.in_range("min_disparity", min_disparity, -128, 128);
  v.odd_in_range("block_size", block_size, 5, 21);
  v.in_range("prefilter_cap", prefilter_cap, 1, 63);
  v.in_range("texture_threshold", texture_threshold, 0, 10000);
  v.in_range("uniqueness_ratio", uniqueness_ratio, 0, 100);
  v.in_range("speckle_window_size", speckle_window_size, 0, 10000);
  v.in_range("speckle_range", speckle_range, 0, 64);
  v.in_range("roi_radius_px", roi_radius_px, 0, 64);
  v.in_range("roi_max_radius_px", roi_max_radius_px, roi_radius_px, 128);
  v.in_range("roi_margin_px", roi_margin_px, 0, 1024);
  if (process_width != 0 || process_height != 0) {  // 0 x 0 is the camera's size
    v.in_range("process_width", process_width, kMinProcessSide, kMaxProcessSide);
    v.in_range("process_height", process_height, kMinProcessSide, kMaxProcessSide);
  }
  return v.take();
}

StereoOptions with_depth_range(const StereoOptions& options, double focal_baseline_px_m) {
  StereoOptions result = options;
  if (options.nearest_depth_m <= 0 || focal_baseline_px_m <= 0) return result;
  constexpr int kMultiple = 16, kMaxDisparities = 512;  // StereoBM's granularity; validate()'s upper bound
  const double nearest_px = focal_baseline_px_m / options.nearest_depth_m - options.min_disparity;
  const int wanted = static_cast<int>(std::ceil(nearest_px / kMultiple)) * kMultiple;
  result.num_disparities = std::min(kMaxDisparities, std::max(options.num_disparities, wanted));
  return result;
}

std::string to_string(MatcherKind kind) { return kind == MatcherKind::kBlockMatching ? "bm" : "sgbm"; }

MatcherKind matcher_kind_from_string(const std::string& text) {
  if (text == "bm") return MatcherKind::kBlockMatching;
  if (text == "sgbm") return MatcherKind::kSemiGlobal;
  throw core::InputError("stereo.matcher must be \"bm\" or \"sgbm\", got \"" + text + "\"");
}

int largest_disparity_px(const StereoOptions& options) {
  return std::max(0, options.min_disparity + options.num_disparities - 1);
}

cv::Rect matchable_area(const cv::Size& image_size, const StereoOptions& options, double surface_disparity_px) {
  const int half = options.block_size / 2;
  const double largest = largest_disparity_px(options);
  const int left = static_cast<int>(std::ceil(std::clamp(surface_disparity_px, 0.0, largest))) + half;
  return cv::Rect(left, half, image_size.width - half - left, image_size.height - 2 * half) &
         cv::Rect(0, 0, image_size.width, image_size.height);
}

}  // namespace smc::stereo
