#include "segment/binary_morphology.h"

#include <algorithm>
#include <cstring>

#include "core/check.h"

namespace smc::segment {
namespace {

template <bool kErode>
inline unsigned char combine(unsigned char a, unsigned char b) {
  if constexpr (kErode) {
    return std::min(a, b);
  } else {
    return std::max(a, b);
  }
}

}  // namespace

template <bool kErode>
void BinaryMorphology::apply(const cv::Mat& src, cv::Mat& dst, const cv::Rect& rect_in, int r) {
  SMC_CHECK(src.type() == CV_8UC1 && dst.type() == CV_8UC1 && src.size() == dst.size());
  SMC_CHECK(src.data != dst.data, "in-place morphology is not supported");
  const cv::Rect rect = rect_in & cv::Rect(0, 0, src.cols, src.rows);
  if (rect.empty()) return;
  const unsigned char neutral = kErode ? 255 : 0;  // what lies outside the image
  const int width = rect.width;
  const int y_begin = std::max(0, rect.y - r), y_end = std::min(src.rows, rect.y + rect.height + r);
  rows_.create(src.rows, width, CV_8UC1);  // row y of the horizontal pass; only [y_begin, y_end) used
  // The padded row: neutral where it reaches past the image, the source row elsewhere.
  line_.assign(static_cast<std::size_t>(width + 2 * r), neutral);
  const int copy_begin = std::max(0, rect.x - r), copy_end = std::min(src.cols, rect.x + width + r);

  // Horizontal pass: min/max over x-r..x+r of a padded copy of the source row.
  for (int y = y_begin; y < y_end; ++y) {
    unsigned char* line = line_.data();
    std::memcpy(line + (copy_begin - (rect.x - r)), src.ptr<unsigned char>(y) + copy_begin,
                static_cast<std::size_t>(copy_end - copy_begin));
    unsigned char* out = rows_.ptr<unsigned char>(y);
    std::memcpy(out, line, static_cast<std::size_t>(width));
    for (int k = 1; k <= 2 * r; ++k) {
      const unsigned char* shifted = line + k;
      for (int i = 0; i < width; ++i) out[i] = combine<kErode>(out[i], shifted[i]);
    }
  }
  // Vertical pass: min/max over the rows y-r..y+r that lie in the image.
  for (int y = rect.y; y < rect.y + rect.height; ++y) {
    unsigned char* out = dst.ptr<unsigned char>(y) + rect.x;
    const int from = std::max(y_begin, y - r), to = std::min(y_end, y + r + 1);
    std::memcpy(out, rows_.ptr<unsigned char>(from), static_cast<std::size_t>(width));
    for (int yy = from + 1; yy < to; ++yy) {
      const unsigned char* in = rows_.ptr<unsigned char>(yy);
      for (int i = 0; i < width; ++i) out[i] = combine<kErode>(out[i], in[i]);
    }
  }
}

void BinaryMorphology::erode(const cv::Mat& src, cv::Mat& dst, const cv::Rect& rect, int radius_px) {
  apply<true>(src, dst, rect, radius_px);
}

void BinaryMorphology::dilate(const cv::Mat& src, cv::Mat& dst, const cv::Rect& rect, int radius_px) {
  apply<false>(src, dst, rect, radius_px);
}

void BinaryMorphology::open(const cv::Mat& src, cv::Mat& dst, const cv::Rect& rect, int radius_px) {
  // The erosion must cover the pixels the dilation reads: rect grown by the radius.
  const cv::Rect grown(rect.x - radius_px, rect.y - radius_px, rect.width + 2 * radius_px, rect.height + 2 * radius_px);
  if (opened_.size() != src.size()) opened_ = cv::Mat::zeros(src.size(), CV_8UC1);
  erode(src, opened_, grown, radius_px);
  dilate(opened_, dst, rect, radius_px);
}

}  // namespace smc::segment
