#include "capture/uvc_camera.h"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace smc::capture {
namespace {

double now_epoch_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string hex4(int value) {
  char text[8];
  std::snprintf(text, sizeof text, "%04x", value & 0xffff);
  return text;
}

}  // namespace

std::string UvcSelector::text() const {
  if (vendor_id == 0 && product_id == 0 && serial.empty()) return "uvc";
  std::string text = "uvc:" + hex4(vendor_id) + ":" + hex4(product_id);
  if (!serial.empty()) text += ":" + serial;
  return text;
}

UvcCamera::UvcCamera(UvcCameraOptions options) : options_(std::move(options)) {}

UvcCamera::~UvcCamera() { close(); }

std::string UvcCamera::description() const { return options_.selector.text(); }

cv::Size UvcCamera::frame_size() const {
  const int eyes = options_.layout == UvcLayout::kSideBySide ? 2 : 1;
  return {eyes * options_.eye_size.width, options_.eye_size.height};
}

CameraMode UvcCamera::open() {
  close();
  if (!context_) context_ = uvc::open_context();
  const UvcSelector& s = options_.selector;
  uvc_device_t* raw_device = nullptr;
  uvc_error_t result = uvc_find_device(context_.get(), &raw_device, s.vendor_id, s.product_id,
                                       s.serial.empty() ? nullptr : s.serial.c_str());
  if (result != UVC_SUCCESS) {
    throw DeviceError(DeviceFault::kNotFound, description() + ": no such camera attached");
  }
  device_.reset(raw_device);
  uvc_device_handle_t* raw_handle = nullptr;
  result = uvc_open(device_.get(), &raw_handle);
  if (result != UVC_SUCCESS) throw uvc::error_of(result, description() + ": cannot open");
  handle_.reset(raw_handle);

  const cv::Size size = frame_size();
  const int fps = static_cast<int>(std::lround(options_.fps));
  std::vector<PixelFormat> formats = {PixelFormat::kMjpeg, PixelFormat::kYuyv};
  if (options_.format) formats = {*options_.format};
  uvc_stream_ctrl_t control{};
  result = UVC_ERROR_INVALID_MODE;
  for (const PixelFormat format : formats) {
    const uvc_frame_format uvc_format = format == PixelFormat::kMjpeg ? UVC_FRAME_FORMAT_MJPEG : UVC_FRAME_FORMAT_YUYV;
    result = uvc_get_stream_ctrl_format_size(handle_.get(), &control, uvc_format, size.width, size.height, fps);
    if (result == UVC_SUCCESS) {
      format_ = format;
      break;
    }
  }
  if (result != UVC_SUCCESS) {
    throw DeviceError(DeviceFault::kUnsupported, description() + ": no mode " + std::to_string(size.width) + "x" +
                                                     std::to_string(size.height) + " at " + std::to_string(fps) +
                                                     " frames/s (see `stereomocap devices`)");
  }
  {
    const std::lock_guard lock(mutex_);
    packets_.clear();
  }
  if (origin_epoch_s_ < 0) origin_epoch_s_ = now_epoch_s();
  result = uvc_start_streaming(handle_.get(), &control, &UvcCamera::on_frame, this, 0);
  if (result != UVC_SUCCESS) throw uvc::error_of(result, description() + ": cannot start streaming");
  streaming_ = true;
  return {options_.eye_size, options_.fps};
}

void UvcCamera::close() {
  if (streaming_) uvc_stop_streaming(handle_.get());  // joins libuvc's callback thread
  streaming_ = false;
  handle_.reset();
  device_.reset();
}

void UvcCamera::interrupt() {
  {
    const std::lock_guard lock(mutex_);
    interrupted_ = true;
  }
  arrived_.notify_all();
}

std::uint64_t UvcCamera::dropped() const {
  const std::lock_guard lock(mutex_);
  return dropped_;
}

void UvcCamera::on_frame(uvc_frame_t* frame, void* self) {
  if (frame != nullptr && frame->data != nullptr) static_cast<UvcCamera*>(self)->receive(*frame);
}

void UvcCamera::receive(const uvc_frame_t& frame) {
  const bool has_time = frame.capture_time.tv_sec != 0 || frame.capture_time.tv_usec != 0;
  const double epoch_s =
      has_time ? static_cast<double>(frame.capture_time.tv_sec) + 1e-6 * static_cast<double>(frame.capture_time.tv_usec)
               : now_epoch_s();
  const auto* data = static_cast<const unsigned char*>(frame.data);
  {
    const std::lock_guard lock(mutex_);
    std::vector<unsigned char> bytes;
    if (!spare_.empty()) {
      bytes = std::move(spare_.back());
      spare_.pop_back();
    }
    bytes.assign(data, data + frame.data_bytes);
    if (packets_.size() >= options_.buffer_frames) {
      spare_.push_back(std::move(packets_.front().bytes));
      packets_.pop_front();
      ++dropped_;
    }
    packets_.push_back({std::move(bytes), format_,
                        cv::Size(static_cast<int>(frame.width), static_cast<int>(frame.height)), frame.step,
                        frame.sequence, epoch_s});
  }
  arrived_.notify_one();
}

std::optional<core::StereoFrame> UvcCamera::grab(std::chrono::milliseconds timeout) {
  Packet packet;
  {
    std::unique_lock lock(mutex_);
    if (!arrived_.wait_for(lock, timeout, [&] { return interrupted_ || !packets_.empty(); })) return std::nullopt;
    if (interrupted_) return std::nullopt;
    packet = std::move(packets_.front());
    packets_.pop_front();
  }
  const RawFrame raw{packet.format,
                     packet.size,
                     packet.bytes,
                     packet.format == PixelFormat::kYuyv ? packet.stride : 0,
                     static_cast<std::int64_t>(packet.sequence),
                     packet.epoch_s - origin_epoch_s_};
  core::StereoFrame frame;
  if (options_.layout == UvcLayout::kSideBySide) {
    frame = convert_raw_frame(raw, options_.color);
  } else {
    frame.index = raw.index;
    frame.time_s = raw.time_s;
    frame.left = raw.format == PixelFormat::kYuyv ? yuyv_to_image(raw.bytes, raw.size, raw.stride, options_.color)
                                                  : decode_jpeg(raw.bytes, raw.size, options_.color);
  }
  {
    const std::lock_guard lock(mutex_);
    spare_.push_back(std::move(packet.bytes));
  }
  return frame;
}

}  // namespace smc::capture
