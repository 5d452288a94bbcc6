// Two separate UVC cameras as one stereo camera (`uvc-pair:A,B`, issue 5): A is the left eye, B the right.
// Both stream at once; frames are paired by nearest capture timestamp (capture/timestamp_pairer.h, both cameras
// timed on one host clock origin), and the pairing error (mean, max) is reported through pairing().
// Thread-safety: as CameraDevice.
#pragma once

#include <memory>

#include "capture/camera_device.h"
#include "capture/timestamp_pairer.h"
#include "capture/uvc_camera.h"

namespace smc::capture {

class UvcPairCamera final : public CameraDevice {
 public:
  // options.selector is ignored; left and right name the cameras. Pairs further apart than half a frame
  // period are not made.
  UvcPairCamera(UvcSelector left, UvcSelector right, UvcCameraOptions options);

  std::string description() const override;
  CameraMode open() override;
  void close() override;
  std::optional<core::StereoFrame> grab(std::chrono::milliseconds timeout) override;
  void interrupt() override;
  std::optional<PairingStats> pairing() const override;

 private:
  std::unique_ptr<UvcCamera> left_, right_;
  double fps_;
  std::unique_ptr<TimestampPairer<core::StereoFrame>> pairer_;
  std::int64_t next_index_ = 0;
};

}  // namespace smc::capture
