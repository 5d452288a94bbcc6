// Turns one frame as a UVC camera delivers it (packed YUYV 4:2:2 or MJPEG) into a core::StereoFrame: decodes
// to BGR or grey and splits a side-by-side frame (left eye in the left half, DESIGN section 3) into the two
// eyes. Pure functions with no libuvc dependency, so they are tested on frames built in memory; the UVC and
// V4L2 sources call them from their capture threads. MJPEG packets are kept in the frame untouched
// (StereoFrame::jpeg) so a raw recording stores exactly the bytes that were decoded.
// Thread-safety: stateless functions.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <span>
#include <string_view>

#include "core/frame.h"

namespace smc::capture {

enum class PixelFormat { kYuyv, kMjpeg };
enum class ColorMode { kColor, kGray };

std::string_view name_of(PixelFormat format);

// One frame as received: the whole sensor image (both eyes side by side), its pixel format and capture time.
struct RawFrame {
  PixelFormat format = PixelFormat::kYuyv;
  cv::Size size;                         // of the whole frame (2 * eye width x height)
  std::span<const unsigned char> bytes;  // not owned; valid for the call
  std::size_t stride = 0;                // bytes per row for YUYV (0: 2 * width)
  std::int64_t index = 0;
  double time_s = 0.0;
};

// YUYV (Y0 U Y1 V per two pixels, BT.601 limited range as UVC specifies) to BGR or grey (the Y plane).
// Throws DeviceError(kCorruptFrame) when the buffer is shorter than the frame or the width is odd.
cv::Mat yuyv_to_image(std::span<const unsigned char> bytes, cv::Size size, std::size_t stride, ColorMode mode);

// Decodes a JPEG; throws DeviceError(kCorruptFrame) when it does not decode to size (an empty size: any).
cv::Mat decode_jpeg(std::span<const unsigned char> bytes, cv::Size size, ColorMode mode);

// Splits a side-by-side image into left and right halves (views, no copy); the width must be even.
core::StereoFrame split_side_by_side(const cv::Mat& side_by_side, std::int64_t index, double time_s);

// Decodes and splits one raw frame; an MJPEG packet is copied into the result's jpeg field.
core::StereoFrame convert_raw_frame(const RawFrame& raw, ColorMode mode);

}  // namespace smc::capture
