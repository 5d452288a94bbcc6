#include "capture/frame_convert.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <string>

#include "capture/device_error.h"

namespace smc::capture {
namespace {

std::string size_text(cv::Size size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

}  // namespace

std::string_view name_of(PixelFormat format) { return format == PixelFormat::kYuyv ? "yuyv" : "mjpeg"; }

cv::Mat yuyv_to_image(std::span<const unsigned char> bytes, cv::Size size, std::size_t stride, ColorMode mode) {
  if (size.width <= 0 || size.height <= 0 || size.width % 2 != 0) {
    throw DeviceError(DeviceFault::kCorruptFrame, "YUYV frame of " + size_text(size) + ": width must be even");
  }
  const std::size_t row_bytes = 2 * static_cast<std::size_t>(size.width);
  if (stride == 0) stride = row_bytes;
  const std::size_t needed = stride * static_cast<std::size_t>(size.height - 1) + row_bytes;
  if (stride < row_bytes || bytes.size() < needed) {
    throw DeviceError(DeviceFault::kCorruptFrame, "YUYV frame of " + size_text(size) + " needs " +
                                                      std::to_string(needed) + " bytes, got " +
                                                      std::to_string(bytes.size()));
  }
  // A view of the device buffer; cvtColor writes a new image, so the buffer may be reused after the call.
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-const-cast): OpenCV views need a non-const pointer; not written.
  const cv::Mat packed(size, CV_8UC2, const_cast<unsigned char*>(bytes.data()), stride);
  cv::Mat image;
  cv::cvtColor(packed, image, mode == ColorMode::kGray ? cv::COLOR_YUV2GRAY_YUYV : cv::COLOR_YUV2BGR_YUYV);
  return image;
}

cv::Mat decode_jpeg(std::span<const unsigned char> bytes, cv::Size size, ColorMode mode) {
  if (bytes.empty()) throw DeviceError(DeviceFault::kCorruptFrame, "empty MJPEG frame");
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-const-cast): imdecode only reads the buffer.
  const cv::Mat packet(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<unsigned char*>(bytes.data()));
  cv::Mat image = cv::imdecode(packet, mode == ColorMode::kGray ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR);
  if (image.empty()) {
    throw DeviceError(DeviceFault::kCorruptFrame,
                      "MJPEG frame of " + std::to_string(bytes.size()) + " bytes is not a decodable JPEG");
  }
  if (!size.empty() && image.size() != size) {
    throw DeviceError(DeviceFault::kCorruptFrame,
                      "MJPEG frame decodes to " + size_text(image.size()) + ", expected " + size_text(size));
  }
  return image;
}

core::StereoFrame split_side_by_side(const cv::Mat& side_by_side, std::int64_t index, double time_s) {
  if (side_by_side.empty() || side_by_side.cols % 2 != 0) {
    throw DeviceError(DeviceFault::kCorruptFrame,
                      "a side-by-side frame needs an even width, got " + size_text(side_by_side.size()));
  }
  const int eye_width = side_by_side.cols / 2;
  core::StereoFrame frame;
  frame.index = index;
  frame.time_s = time_s;
  frame.left = side_by_side(cv::Rect(0, 0, eye_width, side_by_side.rows));
  frame.right = side_by_side(cv::Rect(eye_width, 0, eye_width, side_by_side.rows));
  return frame;
}

core::StereoFrame convert_raw_frame(const RawFrame& raw, ColorMode mode) {
  if (raw.format == PixelFormat::kYuyv) {
    return split_side_by_side(yuyv_to_image(raw.bytes, raw.size, raw.stride, mode), raw.index, raw.time_s);
  }
  core::StereoFrame frame = split_side_by_side(decode_jpeg(raw.bytes, raw.size, mode), raw.index, raw.time_s);
  frame.jpeg = std::make_shared<const std::vector<unsigned char>>(raw.bytes.begin(), raw.bytes.end());
  return frame;
}

}  // namespace smc::capture
