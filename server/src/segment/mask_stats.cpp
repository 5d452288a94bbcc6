#include "segment/mask_stats.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "core/check.h"

namespace smc::segment {

namespace {

// First index in [begin, end) whose byte is non-zero, end when none; skips zero words eight bytes at a time.
int first_set(const unsigned char* row, int begin, int end) {
  int i = begin;
  for (; i + 8 <= end; i += 8) {
    std::uint64_t word;
    std::memcpy(&word, row + i, sizeof word);
    if (word != 0) break;
  }
  for (; i < end; ++i) {
    if (row[i] != 0) return i;
  }
  return end;
}

}  // namespace

MaskStats mask_stats(const cv::Mat& mask, const cv::Rect& roi) {
  SMC_CHECK(mask.type() == CV_8UC1, "CV_8U mask expected, type " << mask.type());
  MaskStats stats;
  const cv::Rect r = roi & cv::Rect(0, 0, mask.cols, mask.rows);
  const int width = r.width;
  int x0 = width, x1 = -1, y0 = -1, y1 = -1;
  double sum_x = 0, sum_y = 0;
  for (int y = r.y; y < r.y + r.height; ++y) {
    const unsigned char* row = mask.ptr<unsigned char>(y) + r.x;
    const int first = first_set(row, 0, width);
    if (first == width) continue;
    int last = width - 1;
    while (row[last] == 0) --last;
    // Branch-free count and sum over the occupied span: the compiler vectorises it.
    int row_count = 0, row_sum_x = 0;
    for (int i = first; i <= last; ++i) {
      const int on = row[i] != 0 ? 1 : 0;
      row_count += on;
      row_sum_x += on * i;
    }
    x0 = std::min(x0, first);
    x1 = std::max(x1, last);
    if (y0 < 0) y0 = y;
    y1 = y;
    stats.count += row_count;
    sum_x += row_sum_x;
    sum_y += static_cast<double>(row_count) * y;
  }
  if (stats.count == 0) return stats;
  stats.bbox = cv::Rect(r.x + x0, y0, x1 - x0 + 1, y1 - y0 + 1);
  stats.com_px = {r.x + sum_x / stats.count, sum_y / stats.count};
  return stats;
}

}  // namespace smc::segment
