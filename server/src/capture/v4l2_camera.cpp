#include "capture/v4l2_camera.h"

#include <opencv2/imgproc.hpp>

#include "capture/device_error.h"

namespace smc::capture {

CameraMode V4l2Camera::open() {
  close();
  if (!std::filesystem::exists(options_.device)) {
    throw DeviceError(DeviceFault::kNotFound, description() + ": no such device");
  }
  if (!capture_.open(options_.device.string(), cv::CAP_V4L2)) {
    throw DeviceError(DeviceFault::kIo, description() + ": cannot be opened (permissions? see deploy/udev)");
  }
  capture_.set(cv::CAP_PROP_FOURCC, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'));
  capture_.set(cv::CAP_PROP_FRAME_WIDTH, 2 * options_.eye_size.width);
  capture_.set(cv::CAP_PROP_FRAME_HEIGHT, options_.eye_size.height);
  capture_.set(cv::CAP_PROP_FPS, options_.fps);
  const cv::Size size(static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH)),
                      static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT)));
  if (size != cv::Size(2 * options_.eye_size.width, options_.eye_size.height)) {
    capture_.release();
    throw DeviceError(DeviceFault::kUnsupported, description() + ": gives " + std::to_string(size.width) + "x" +
                                                     std::to_string(size.height) + ", not two eyes of " +
                                                     std::to_string(options_.eye_size.width) + "x" +
                                                     std::to_string(options_.eye_size.height) + " side by side");
  }
  opened_ = std::chrono::steady_clock::now();
  first_msec_ = -1.0;
  return {options_.eye_size, capture_.get(cv::CAP_PROP_FPS) > 0 ? capture_.get(cv::CAP_PROP_FPS) : options_.fps};
}

std::optional<core::StereoFrame> V4l2Camera::grab(std::chrono::milliseconds /*timeout*/) {
  if (!capture_.isOpened()) throw DeviceError(DeviceFault::kDisconnected, description() + ": not open");
  if (!capture_.read(image_) || image_.empty()) {
    throw DeviceError(DeviceFault::kDisconnected, description() + ": read failed (unplugged?)");
  }
  const double msec = capture_.get(cv::CAP_PROP_POS_MSEC);
  double time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - opened_).count();
  if (msec > 0) {
    if (first_msec_ < 0) first_msec_ = msec - 1000.0 * time_s;
    time_s = (msec - first_msec_) / 1000.0;
  }
  cv::Mat image = image_;
  if (options_.color == ColorMode::kGray && image.channels() == 3) cv::cvtColor(image_, image, cv::COLOR_BGR2GRAY);
  return split_side_by_side(image.clone(), next_index_++, time_s);
}

}  // namespace smc::capture
