#include "segment/disparity_filter.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include "segment/mask_stats.h"
#include "segment/reused_mask.h"
#include "stereo/matcher.h"

namespace smc::segment {
namespace {

constexpr double kMinNearDepthM = 0.1;
// At 320 px wide (FloorPlane::disparity_tolerance_scale): a background surface's disparities lie within 0.5 px
// (SAD noise), and the cut at least 3/16 px in front of their peak. Both grow with the image's width, as the
// disparities and their scatter do: unscaled, a wall close behind the person at 640x480 spread its disparities over
// twice the run, no run held the peak's share, and the band kept the wall (near-wall-201: the waist 105 px off).
constexpr int kPeakWidth16 = 8;
constexpr int kMinPeakPx = 100;      // fewer pixels are no surface
constexpr double kPeakSigmas = 2.5;  // the cut lies this many of the peak's deviations in front of it
constexpr int kMinPeakMargin16 = 3;
constexpr int kPeakReachWidths = 4;  // the histogram reaches this many runs below the band

// Fixed-point disparity below which a pixel lies within margin_m of the floor: height = H (d - d_floor) / d.
struct FloorMarginRule {
  double scale16 = 0;  // kDisparityScale * H / (H - margin)
  FloorMarginRule(const FloorPlane& floor, double margin_m) {
    const double camera_height_m = floor.camera_height_m();
    scale16 = stereo::kDisparityScale * camera_height_m / (camera_height_m - std::min(margin_m, 0.5 * camera_height_m));
  }
  double threshold16(const FloorPlane& floor, int u, int v) const { return scale16 * floor.disparity_at(u, v); }
};

// The lowest row of each column of mask inside box (-1: none), index 0 at box.x.
void column_bottoms(const cv::Mat& mask, const cv::Rect& box, std::vector<int>& bottoms) {
  bottoms.assign(static_cast<std::size_t>(box.width), -1);
  for (int v = box.y; v < box.y + box.height; ++v) {
    const unsigned char* row = mask.ptr<unsigned char>(v) + box.x;
    for (int i = 0; i < box.width; ++i) {
      if (row[i] != 0) bottoms[static_cast<std::size_t>(i)] = v;
    }
  }
}

// The column's own disparity: the lowest valid one in the band among its max_gap_px + 1 lowest mask pixels
// (the closing fills holes of the SAD disparity, so the lowest pixel itself may have none).
std::optional<int> column_disparity16(const cv::Mat& disparity16, const cv::Mat& mask, int u, int bottom, int top,
                                      const DisparityBand& band, int max_gap_px) {
  for (int v = bottom; v >= std::max(top, bottom - max_gap_px); --v) {
    const short d = disparity16.at<short>(v, u);
    if (mask.at<unsigned char>(v, u) != 0 && band.contains(d)) return d;
  }
  return std::nullopt;
}

}  // namespace

cv::Rect restore_floor_contact(const cv::Mat& disparity16, const cv::Mat& person_mask, const cv::Rect& person_box,
                               const DisparityBand& band, const FloorPlane& floor, double floor_margin_m,
                               int max_gap_px, cv::Mat& feet_mask, std::vector<int>& bottoms) {
  const cv::Rect box = person_box & cv::Rect(0, 0, person_mask.cols, person_mask.rows);
  if (box.empty() || band.empty() || !floor.valid()) return {};
  const FloorMarginRule margin(floor, floor_margin_m);
  const double tolerance16 = stereo::kDisparityScale * kFloorNoiseSigmas * floor.noise_px();
  column_bottoms(person_mask, box, bottoms);
  int x0 = person_mask.cols, y0 = person_mask.rows, x1 = -1, y1 = -1;
  for (int i = 0; i < box.width; ++i) {
    const int u = box.x + i, bottom = bottoms[static_cast<std::size_t>(i)];
    if (bottom < 0) continue;
    const std::optional<int> own16 = column_disparity16(disparity16, person_mask, u, bottom, box.y, band, max_gap_px);
    if (!own16) continue;
    int last = bottom;  // the lowest pixel of the column so far
    // No lower than the floor's row at the column's own disparity: a surface at that depth cannot reach under
    // the floor, and the floor beyond it (whose disparities deviate smoothly from the plane, so that they pass
    // the margin rule in runs) is not taken for the foot.
    for (int v = bottom + 1; v < disparity16.rows && v - last <= max_gap_px + 1 &&
                             stereo::kDisparityScale * floor.disparity_at(u, v) <= *own16;
         ++v) {
      const short d = disparity16.at<short>(v, u);
      if (d <= 0) continue;  // no disparity: a gap, bridged when the surface goes on below it
      if (!band.contains(d) || d < margin.threshold16(floor, u, v) || std::abs(d - *own16) > tolerance16) break;
      for (int w = last + 1; w <= v; ++w) feet_mask.at<unsigned char>(w, u) = 255;
      last = v;
    }
    if (last == bottom) continue;
    x0 = std::min(x0, u), x1 = std::max(x1, u), y0 = std::min(y0, bottom + 1), y1 = std::max(y1, last);
  }
  return x1 < 0 ? cv::Rect() : cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
}

DisparityBand band_around(double disparity_px, double depth_band_m, const stereo::RectifiedGeometry& geometry) {
  DisparityBand band;
  if (!(disparity_px > 0)) return band;
  const double depth_m = geometry.depth_at_disparity(disparity_px);
  const double far_px = geometry.disparity_at_depth(depth_m + depth_band_m);
  const double near_px = geometry.disparity_at_depth(std::max(kMinNearDepthM, depth_m - depth_band_m));
  band.low16 = std::max(1, static_cast<int>(std::ceil(far_px * stereo::kDisparityScale)));
  band.high16 = static_cast<int>(std::min(32767.0, std::floor(near_px * stereo::kDisparityScale)));
  return band;
}

DisparityBand cut_before_background(const DisparityBand& band, double person_px, const cv::Mat& disparity16,
                                    const cv::Rect& window, const cv::Rect& person_box, const FloorPlane* floor,
                                    const stereo::RectifiedGeometry& geometry, double min_peak_fraction,
                                    std::vector<int>& histogram) {
  const cv::Rect area = window & cv::Rect(0, 0, disparity16.cols, disparity16.rows);
  if (band.empty() || area.empty() || !(person_px > 0)) return band;
  const double tolerance_scale = FloorPlane::disparity_tolerance_scale(disparity16.size());
  const int peak_width16 = static_cast<int>(std::lround(kPeakWidth16 * tolerance_scale));
  const double min_margin16 = kMinPeakMargin16 * tolerance_scale;
  const double person16 = person_px * stereo::kDisparityScale;
  const double gap_px = geometry.disparity_at_depth(geometry.depth_at_disparity(person_px) + kMinBackgroundGapM);
  const int top16 = std::min(band.high16 + 1, static_cast<int>(std::floor(gap_px * stereo::kDisparityScale)));
  // The histogram reaches below the band, so that a surface just beyond it is measured whole.
  const int low16 = std::max(1, band.low16 - kPeakReachWidths * peak_width16);
  if (top16 <= band.low16) return band;
  histogram.assign(static_cast<std::size_t>(top16 - low16), 0);
  const double band_low_px = static_cast<double>(band.low16) / stereo::kDisparityScale;
  int total = 0;
  for (int v = area.y; v < area.y + area.height; ++v) {
    const short* d_row = disparity16.ptr<short>(v);
    const bool row_in_box = v >= person_box.y && v < person_box.y + person_box.height;
    for (int u = area.x; u < area.x + area.width; ++u) {
      if (d_row[u] <= 0 || (row_in_box && u >= person_box.x && u < person_box.x + person_box.width)) continue;
      if (floor != nullptr && floor->valid() && floor->disparity_at(u, v) >= band_low_px) continue;
      ++total;
      if (d_row[u] >= low16 && d_row[u] < top16) ++histogram[static_cast<std::size_t>(d_row[u] - low16)];
    }
  }
  // The densest run of peak_width16 bins.
  const int bins = static_cast<int>(histogram.size());
  int best_sum = 0, best_start = 0, sum = 0;
  for (int i = 0; i < bins; ++i) {
    sum += histogram[static_cast<std::size_t>(i)];
    if (i >= peak_width16) sum -= histogram[static_cast<std::size_t>(i - peak_width16)];
    if (sum > best_sum) {
      best_sum = sum;
      best_start = std::max(0, i - peak_width16 + 1);
    }
  }
  if (best_sum < kMinPeakPx || best_sum < min_peak_fraction * total) return band;
  double mean = 0, square = 0;
  for (int i = best_start; i < std::min(bins, best_start + peak_width16); ++i) {
    const double n = histogram[static_cast<std::size_t>(i)];
    mean += n * i;
    square += n * i * i;
  }
  mean /= best_sum;
  const double sigma = std::sqrt(std::max(0.0, square / best_sum - mean * mean));
  const double peak16 = low16 + mean;
  const double margin16 = std::max(min_margin16, kPeakSigmas * sigma);
  const double halfway16 = 0.5 * (peak16 + person16);
  DisparityBand cut = band;
  cut.low16 = std::max(band.low16, static_cast<int>(std::ceil(std::min(peak16 + margin16, halfway16))));
  return cut;
}

DisparityFilter::DisparityFilter(int close_kernel_px)
    : close_radius_px_(close_kernel_px / 2), grow_px_(close_kernel_px / 2 + 1) {}

const cv::Mat& DisparityFilter::filter(const cv::Mat& disparity16, const cv::Rect& window, const DisparityBand& band,
                                       const FloorPlane* floor, double floor_margin_m) {
  const cv::Size size = disparity16.size();
  const cv::Rect image(0, 0, size.width, size.height);
  // Zero outside what this call writes, so that the clean-up on a sub-rectangle behaves as on the whole image.
  clear_written(band_, size, written_);
  for (cv::Mat* buffer : {&eroded_, &dilated_, &cleaned_}) clear_written(*buffer, size, region_rect_);
  written_ = window & image;
  region_rect_ = cv::Rect();
  if (written_.empty() || band.empty()) return cleaned_;

  cv::Mat band_window = band_(written_);
  cv::inRange(disparity16(written_), cv::Scalar(band.low16), cv::Scalar(band.high16), band_window);
  if (floor != nullptr && floor->valid()) remove_floor(disparity16, written_, band, *floor, floor_margin_m);
  // The clean-up only needs the box of what is left (mostly the person), grown by the kernels' reach.
  const cv::Rect left = mask_stats(band_, written_).bbox;
  if (left.empty()) return cleaned_;
  region_rect_ =
      cv::Rect(left.x - grow_px_, left.y - grow_px_, left.width + 2 * grow_px_, left.height + 2 * grow_px_) & image;

  // Opening (erode 3, dilate 3) then closing (dilate k, erode k), with the two dilations done as one.
  morphology_.erode(band_, eroded_, region_rect_, 1);
  morphology_.dilate(eroded_, dilated_, region_rect_, 1 + close_radius_px_);
  morphology_.erode(dilated_, cleaned_, region_rect_, close_radius_px_);
  return cleaned_;
}

void DisparityFilter::remove_floor(const cv::Mat& disparity16, const cv::Rect& window, const DisparityBand& band,
                                   const FloorPlane& floor, double floor_margin_m) {
  // height = H (d - d_floor) / d < margin  <=>  d < d_floor * H / (H - margin), H the camera height; and
  // d < d_floor + k sigma for the floor's noise. Both thresholds are linear in u along a row and compared with
  // the fixed-point disparity (vectorisable, no division).
  const double scale = FloorMarginRule(floor, floor_margin_m).scale16;
  const auto noise16 = static_cast<float>(stereo::kDisparityScale * kFloorNoiseSigmas * floor.noise_px());
  const double slope = floor.disparity_at(1, 0) - floor.disparity_at(0, 0);
  const auto step_margin = static_cast<float>(scale * slope);
  const auto step_noise = static_cast<float>(stereo::kDisparityScale * slope);
  const int width = window.width;  // a local: stores through unsigned char* could alias window.width
  const auto last = static_cast<float>(width - 1);
  for (int v = window.y; v < window.y + window.height; ++v) {
    unsigned char* m_row = band_.ptr<unsigned char>(v) + window.x;
    const double floor_px = floor.disparity_at(window.x, v);
    const auto start_margin = static_cast<float>(scale * floor_px);
    const auto start_noise = static_cast<float>(stereo::kDisparityScale * floor_px) + noise16;
    // The row's thresholds span [low, high]: rows whose threshold lies below the band (above the horizon, or
    // the floor farther than the person) keep every pixel; rows above it lose every pixel (at or under the floor).
    const float end_margin = start_margin + step_margin * last, end_noise = start_noise + step_noise * last;
    const float low = std::max(std::min(start_margin, end_margin), std::min(start_noise, end_noise));
    const float high = std::max({start_margin, end_margin, start_noise, end_noise});
    if (high < static_cast<float>(band.low16)) continue;
    if (low > static_cast<float>(band.high16)) {
      std::memset(m_row, 0, static_cast<std::size_t>(width));
      continue;
    }
    const short* d_row = disparity16.ptr<short>(v) + window.x;
    for (int i = 0; i < width; ++i) {
      const auto x = static_cast<float>(i);
      const float threshold = std::max(start_margin + step_margin * x, start_noise + step_noise * x);
      // Unconditional store: lets the compiler vectorise the row.
      m_row[i] = static_cast<float>(d_row[i]) < threshold ? 0 : m_row[i];
    }
  }
}

}  // namespace smc::segment
