#include "capture/uvc_pair_camera.h"

namespace smc::capture {
namespace {

UvcCameraOptions eye_options(UvcCameraOptions options, UvcSelector selector) {
  options.selector = std::move(selector);
  options.layout = UvcLayout::kSingleEye;
  return options;
}

}  // namespace

UvcPairCamera::UvcPairCamera(UvcSelector left, UvcSelector right, UvcCameraOptions options)
    : left_(std::make_unique<UvcCamera>(eye_options(options, std::move(left)))),
      right_(std::make_unique<UvcCamera>(eye_options(options, std::move(right)))),
      fps_(options.fps) {}

std::string UvcPairCamera::description() const {
  return "uvc-pair:" + left_->description().substr(4) + "," + right_->description().substr(4);
}

CameraMode UvcPairCamera::open() {
  const double origin = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  left_->set_time_origin(origin);
  right_->set_time_origin(origin);
  pairer_ = std::make_unique<TimestampPairer<core::StereoFrame>>(0.5 / fps_);
  const CameraMode mode = left_->open();
  try {
    right_->open();
  } catch (...) {
    left_->close();
    throw;
  }
  return mode;
}

void UvcPairCamera::close() {
  left_->close();
  right_->close();
}

void UvcPairCamera::interrupt() {
  left_->interrupt();
  right_->interrupt();
}

std::optional<PairingStats> UvcPairCamera::pairing() const {
  return pairer_ ? std::optional(pairer_->stats()) : std::nullopt;
}

std::optional<core::StereoFrame> UvcPairCamera::grab(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  bool left_turn = true;
  while (std::chrono::steady_clock::now() < deadline) {
    UvcCamera& camera = left_turn ? *left_ : *right_;
    const auto remaining =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    std::optional<core::StereoFrame> eye = camera.grab(std::max(remaining, std::chrono::milliseconds(1)));
    if (!eye) return std::nullopt;  // a camera delivered nothing in time (or interrupt)
    const double time_s = eye->time_s;
    auto pairs = pairer_->add(left_turn ? Side::kLeft : Side::kRight, time_s, std::move(*eye));
    left_turn = !left_turn;
    if (pairs.empty()) continue;
    FramePair<core::StereoFrame>& pair = pairs.back();  // the newest pair: the pipeline wants the latest
    core::StereoFrame frame;
    frame.index = next_index_++;
    frame.time_s = 0.5 * (pair.left.time_s + pair.right.time_s);
    frame.left = pair.left.frame.left;
    frame.right = pair.right.frame.left;
    return frame;
  }
  return std::nullopt;
}

}  // namespace smc::capture
