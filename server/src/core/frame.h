// One stereo frame as a source delivers it: the left and right images as captured (not yet rectified) and
// the capture time. Plain value type; cv::Mat shares pixel buffers, so copies are cheap and not deep.
// Thread-safety: a value; do not mutate pixels that another thread reads.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace smc::core {

struct StereoFrame {
  std::int64_t index = 0;  // frame number from the start of the source, 0-based
  double time_s = 0.0;     // capture time in seconds from the start of the source
  cv::Mat left;            // BGR or grey, 8 bit, as captured (distorted)
  cv::Mat right;
  // The side-by-side frame exactly as the source received it when that was a JPEG (recording player, UVC
  // MJPEG), else null: a raw recording stores these bytes untouched, so its replay decodes the same pixels.
  std::shared_ptr<const std::vector<unsigned char>> jpeg;
};

}  // namespace smc::core
