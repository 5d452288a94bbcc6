#include "stereo/matcher.h"

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>

#include "core/check.h"

namespace smc::stereo {
namespace {

constexpr int kPrefilterSize = 9;

// Grows [begin, end) to a multiple of quantum within [0, limit), first to the far side, then to the near one.
void quantize(int& begin, int& end, int quantum, int limit) {
  const int wanted = std::min(limit, (end - begin + quantum - 1) / quantum * quantum);
  end = std::min(limit, begin + wanted);
  begin = std::max(0, end - wanted);
}

cv::Ptr<cv::StereoMatcher> create_matcher(const StereoOptions& options) {
  if (options.matcher == MatcherKind::kBlockMatching) {
    cv::Ptr<cv::StereoBM> bm = cv::StereoBM::create(options.num_disparities, options.block_size);
    bm->setPreFilterType(cv::StereoBM::PREFILTER_NORMALIZED_RESPONSE);
    bm->setPreFilterSize(kPrefilterSize);
    bm->setPreFilterCap(options.prefilter_cap);
    bm->setMinDisparity(options.min_disparity);
    bm->setTextureThreshold(options.texture_threshold);
    bm->setUniquenessRatio(options.uniqueness_ratio);
    bm->setSpeckleWindowSize(options.speckle_window_size);
    bm->setSpeckleRange(options.speckle_range * kDisparityScale);
    bm->setDisp12MaxDiff(-1);
    return bm;
  }
  const int channels = 1;
  const int p1 = 8 * channels * options.block_size * options.block_size;
  cv::Ptr<cv::StereoSGBM> sgbm =
      cv::StereoSGBM::create(options.min_disparity, options.num_disparities, options.block_size, p1, 4 * p1, -1,
                             options.prefilter_cap, options.uniqueness_ratio, options.speckle_window_size,
                             options.speckle_range * kDisparityScale, cv::StereoSGBM::MODE_SGBM);
  return sgbm;
}

}  // namespace

Matcher::Matcher(const StereoOptions& options) : options_(options) {
  matchers_[0] = create_matcher(options);
  // The second band's matcher only where bands are used.
  if (supports_regions() && options.band_split) matchers_[1] = create_matcher(options);
}

void Matcher::compute(const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity16) {
  SMC_CHECK(left.type() == CV_8UC1 && right.type() == CV_8UC1, "grey 8-bit images expected");
  SMC_CHECK(left.size() == right.size(), left.size() << " vs " << right.size());
  match_padded(0, left, right, disparity16);
}

int Matcher::left_padding_px() const {
  return largest_disparity_px(options_) + options_.block_size / 2 + kPrefilterSize / 2 + 1;
}

void Matcher::match_padded(int slot, const cv::Mat& left, const cv::Mat& right, cv::Mat& disparity16) {
  // The matcher gives nothing in its input's first (max disparity + block/2) columns. Beyond the image's left
  // edge both images are continued with their first column, so that those columns get the disparities whose
  // match lies inside the right image; a larger one meets the flat continuation, which does not match a
  // textured window (and fails the uniqueness test where the window is flat too).
  const auto index = static_cast<std::size_t>(slot);
  const int pad = left_padding_px();
  cv::copyMakeBorder(left, padded_left_[index], 0, 0, pad, 0, cv::BORDER_REPLICATE);
  cv::copyMakeBorder(right, padded_right_[index], 0, 0, pad, 0, cv::BORDER_REPLICATE);
  matchers_[index]->compute(padded_left_[index], padded_right_[index], padded_disparity_[index]);
  padded_disparity_[index](cv::Rect(pad, 0, left.cols, left.rows)).copyTo(disparity16);
  drop_matches_beyond_right_edge(disparity16);
}

void Matcher::drop_matches_beyond_right_edge(cv::Mat& disparity16) const {
  // A match whose window in the right image reaches the continuation compared the copies of one column, not
  // the right image (measured: floor pixels there kept a detached blob in shadow seed 101's silhouette).
  const short invalid = invalid_value();
  const int reach = options_.block_size / 2;
  const int columns = std::min(disparity16.cols, largest_disparity_px(options_) + 1 + reach);
  for (int y = 0; y < disparity16.rows; ++y) {
    short* row = disparity16.ptr<short>(y);
    for (int x = 0; x < columns; ++x) {
      if (row[x] > (x - reach) * kDisparityScale) row[x] = invalid;
    }
  }
}

cv::Rect Matcher::crop_for(const cv::Rect& region, cv::Size image) const {
  // A disparity at x reads the prefiltered right image down to x - (max disparity) - block/2, and the prefilter
  // reads prefilter/2 further; StereoBM marks the first (max disparity - 1) + block/2 columns, and block/2 rows
  // at the top and bottom, of its input as invalid.
  const int reach = options_.block_size / 2 + kPrefilterSize / 2 + 1;
  const int max_disparity = largest_disparity_px(options_);
  const int margin = reach + kSpeckleMarginPx;
  int x0 = region.x - margin - max_disparity, x1 = region.x + region.width + margin;
  int y0 = region.y - margin, y1 = region.y + region.height + margin;
  x0 = std::max(0, x0);
  y0 = std::max(0, y0);
  x1 = std::min(image.width, x1);
  y1 = std::min(image.height, y1);
  // StereoBM needs more columns than its disparity range and window to produce anything.
  const int min_width = std::min(image.width, max_disparity + options_.block_size + 2 * reach);
  if (x1 - x0 < min_width) x1 = std::min(image.width, x0 + min_width);
  if (x1 - x0 < min_width) x0 = std::max(0, x1 - min_width);
  quantize(x0, x1, kCropQuantumPx, image.width);
  quantize(y0, y1, kCropQuantumPx, image.height);
  return {x0, y0, x1 - x0, y1 - y0};
}

void Matcher::compute_region(const cv::Mat& left, const cv::Mat& right, const cv::Rect& region, cv::Mat& disparity16) {
  SMC_CHECK(supports_regions(), "the " << to_string(options_.matcher) << " matcher has no regions");
  SMC_CHECK(left.type() == CV_8UC1 && right.type() == CV_8UC1, "grey 8-bit images expected");
  SMC_CHECK(left.size() == right.size() && disparity16.size() == left.size() && disparity16.type() == CV_16SC1,
            left.size() << " " << right.size() << " " << disparity16.size());
  const cv::Rect inside = region & cv::Rect(0, 0, left.cols, left.rows);
  if (inside.empty()) return;
  const int bands = bands_for(inside, cv::getNumThreads());
  if (bands == 1) {
    match_crop(0, left, right, inside, disparity16);
    return;
  }
  // Each band writes only its own rows of disparity16 and uses only its own matcher and scratch.
  cv::parallel_for_(
      cv::Range(0, bands),
      [&](const cv::Range& range) {
        for (int band = range.start; band < range.end; ++band) {
          match_crop(band, left, right, band_of(inside, band, bands), disparity16);
        }
      },
      bands);
}

void Matcher::match_crop(int slot, const cv::Mat& left, const cv::Mat& right, const cv::Rect& region,
                         cv::Mat& disparity16) {
  const cv::Rect crop = crop_for(region, left.size());
  cv::Mat& scratch = crop_disparity_[static_cast<std::size_t>(slot)];
  // A crop at the image's left edge is continued beyond it as the full frame is, so that its disparities are
  // the full frame's; elsewhere the crop already holds the matcher's reach.
  if (crop.x == 0) {
    match_padded(slot, left(crop), right(crop), scratch);
  } else {
    matchers_[static_cast<std::size_t>(slot)]->compute(left(crop), right(crop), scratch);
  }
  scratch(region - crop.tl()).copyTo(disparity16(region));
}

int Matcher::bands_for(const cv::Rect& region, int threads) const {
  if (!options_.band_split || threads < 2 || !supports_regions()) return 1;
  return region.height >= kBands * kMinBandRows ? kBands : 1;
}

cv::Rect Matcher::band_of(const cv::Rect& region, int band, int bands) {
  const int top = region.y + region.height * band / bands, bottom = region.y + region.height * (band + 1) / bands;
  return {region.x, top, region.width, bottom - top};
}

}  // namespace smc::stereo
