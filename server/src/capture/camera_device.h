// A live camera as the reconnecting source drives it (DESIGN section 6): open, grab frames with a timeout,
// close. Implemented by the UVC (libuvc), UVC pair and V4L2 (OpenCV) cameras, and by fakes in tests. Faults are
// DeviceError with a typed code; kDisconnected and kNotFound make the reconnecting source wait for the camera
// to come back. Thread-safety: one thread uses a device at a time, except interrupt() (any thread).
#pragma once

#include <opencv2/core.hpp>

#include <chrono>
#include <optional>
#include <string>

#include "capture/timestamp_pairer.h"
#include "core/frame.h"

namespace smc::capture {

struct CameraMode {
  cv::Size eye_size;  // one eye; a side-by-side frame is twice as wide
  double fps = 30.0;
};

class CameraDevice {
 public:
  virtual ~CameraDevice() = default;
  CameraDevice() = default;
  CameraDevice(const CameraDevice&) = delete;
  CameraDevice& operator=(const CameraDevice&) = delete;

  virtual std::string description() const = 0;
  // Opens the camera and starts streaming in the negotiated mode; throws DeviceError.
  virtual CameraMode open() = 0;
  // Stops streaming and releases the camera; idempotent, never throws.
  virtual void close() = 0;
  // The next frame (index and time from the camera's own counting, times in seconds since open), or nullopt
  // when none came within timeout or interrupt() was called; throws DeviceError (kDisconnected when unplugged).
  virtual std::optional<core::StereoFrame> grab(std::chrono::milliseconds timeout) = 0;
  // Wakes a grab() in progress (shutdown).
  virtual void interrupt() {}
  // For a camera made of two (uvc-pair): how well the frames are paired.
  virtual std::optional<PairingStats> pairing() const { return std::nullopt; }
};

}  // namespace smc::capture
