// A USB Video Class stereo camera driven through libuvc on libusb (issue 5; DESIGN section 6): finds the camera
// by VID:PID[:SERIAL] (or the first UVC camera), negotiates a mode (frame size, rate, MJPEG or YUYV; MJPEG
// first when not asked, as it needs less USB bandwidth), and streams. libuvc delivers frames on its own USB
// thread; the callback only copies the bytes into a small drop-oldest buffer, and grab() decodes and splits
// them (capture/frame_convert.h) on the caller's thread. Capture times are libuvc's estimate of when the device
// started capturing the frame (capture_time) where it gives one, else the arrival time.
// An unplugged camera stops delivering: grab() then times out and the reconnecting source reopens it.
// Thread-safety: grab/open/close on one thread; interrupt() from any thread.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "capture/camera_device.h"
#include "capture/frame_convert.h"
#include "capture/uvc_context.h"

namespace smc::capture {

struct UvcSelector {
  int vendor_id = 0;   // 0: any
  int product_id = 0;  // 0: any
  std::string serial;  // empty: any
  std::string text() const;
};

enum class UvcLayout { kSideBySide, kSingleEye };  // one stereo camera, or one camera of a pair

struct UvcCameraOptions {
  UvcSelector selector;
  cv::Size eye_size{640, 480};
  double fps = 30.0;
  std::optional<PixelFormat> format;  // nullopt: MJPEG, else YUYV
  ColorMode color = ColorMode::kGray;
  UvcLayout layout = UvcLayout::kSideBySide;
  std::size_t buffer_frames = 3;  // frames waiting for grab(); the oldest is dropped when full
};

class UvcCamera final : public CameraDevice {
 public:
  explicit UvcCamera(UvcCameraOptions options);
  ~UvcCamera() override;

  std::string description() const override;
  CameraMode open() override;
  void close() override;
  std::optional<core::StereoFrame> grab(std::chrono::milliseconds timeout) override;
  void interrupt() override;

  // Frames libuvc delivered that grab() never took (buffer full).
  std::uint64_t dropped() const;
  // Times are seconds since this wall-clock instant (seconds since the Unix epoch); a pair shares one origin.
  void set_time_origin(double epoch_s) { origin_epoch_s_ = epoch_s; }

 private:
  struct Packet {
    std::vector<unsigned char> bytes;
    PixelFormat format = PixelFormat::kMjpeg;
    cv::Size size;
    std::size_t stride = 0;
    std::uint32_t sequence = 0;
    double epoch_s = 0.0;
  };
  static void on_frame(uvc_frame_t* frame, void* self);
  void receive(const uvc_frame_t& frame);
  cv::Size frame_size() const;

  const UvcCameraOptions options_;
  uvc::Context context_;
  uvc::Device device_;
  uvc::Handle handle_;
  bool streaming_ = false;
  PixelFormat format_ = PixelFormat::kMjpeg;
  double origin_epoch_s_ = -1.0;

  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<Packet> packets_;
  std::vector<std::vector<unsigned char>> spare_;  // reused buffers
  std::uint64_t dropped_ = 0;
  bool interrupted_ = false;
};

}  // namespace smc::capture
