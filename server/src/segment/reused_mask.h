// The segmentation's image-size CV_8U buffers are reused from frame to frame (issue 7: no allocation per frame) and
// kept zero outside what the last frame wrote, so that only that needs clearing.
// Thread-safety: stateless.
#pragma once

#include <opencv2/core.hpp>

namespace smc::segment {

// Makes buffer an image-size zero mask again: allocated when its size is not `size`, else zeroed inside `written`
// (what the previous frame may have written; empty: nothing).
inline void clear_written(cv::Mat& buffer, const cv::Size& size, const cv::Rect& written) {
  if (buffer.size() != size) {
    buffer = cv::Mat::zeros(size, CV_8UC1);
  } else if (!written.empty()) {
    buffer(written).setTo(0);
  }
}

}  // namespace smc::segment
