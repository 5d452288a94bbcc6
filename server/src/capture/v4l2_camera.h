// A stereo camera through OpenCV's V4L2 back end (`v4l2:/dev/videoN`, issue 5): the fallback for cameras libuvc
// cannot open (a kernel driver already bound, or not UVC). Asks for the side-by-side size, rate and MJPEG,
// splits each frame into the eyes; times come from the V4L2 buffer timestamps OpenCV reports, else arrival.
// A failed read means the camera went away. Thread-safety: as CameraDevice (interrupt() is a no-op: a read
// returns within a frame period).
#pragma once

#include <opencv2/videoio.hpp>

#include <filesystem>

#include "capture/camera_device.h"
#include "capture/frame_convert.h"

namespace smc::capture {

struct V4l2CameraOptions {
  std::filesystem::path device = "/dev/video0";
  cv::Size eye_size{640, 480};
  double fps = 30.0;
  ColorMode color = ColorMode::kGray;
};

class V4l2Camera final : public CameraDevice {
 public:
  explicit V4l2Camera(V4l2CameraOptions options) : options_(std::move(options)) {}
  ~V4l2Camera() override { close(); }

  std::string description() const override { return "v4l2:" + options_.device.string(); }
  CameraMode open() override;
  void close() override { capture_.release(); }
  std::optional<core::StereoFrame> grab(std::chrono::milliseconds timeout) override;

 private:
  const V4l2CameraOptions options_;
  cv::VideoCapture capture_;
  cv::Mat image_;
  std::chrono::steady_clock::time_point opened_;
  double first_msec_ = -1.0;
  std::int64_t next_index_ = 0;
};

}  // namespace smc::capture
