#include "capture/reconnecting_source.h"

#include <spdlog/spdlog.h>

#include "capture/device_error.h"

namespace smc::capture {
namespace {

std::string size_text(cv::Size size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

}  // namespace

ReconnectingSource::ReconnectingSource(std::unique_ptr<CameraDevice> device, ReconnectOptions options,
                                       std::shared_ptr<SourceHealth> health)
    : device_(std::move(device)),
      options_(options),
      health_(health ? std::move(health) : std::make_shared<SourceHealth>()) {}

ReconnectingSource::~ReconnectingSource() { device_->close(); }

SourceInfo ReconnectingSource::info() const {
  return {device_->description(), options_.expected.fps, options_.expected.eye_size, 0};
}

void ReconnectingSource::interrupt() {
  {
    const std::lock_guard lock(mutex_);
    interrupted_ = true;
  }
  wake_.notify_all();
  device_->interrupt();
}

bool ReconnectingSource::wait_retry() {
  std::unique_lock lock(mutex_);
  wake_.wait_for(lock, options_.retry_interval, [&] { return interrupted_; });
  return !interrupted_;
}

void ReconnectingSource::lose(const std::string& why) {
  device_->close();
  open_ = false;
  health_->set_state(ConnectionState::kDisconnected, why);
  spdlog::warn("{}: {}", device_->description(), why);
}

bool ReconnectingSource::try_open() {
  try {
    const CameraMode mode = device_->open();
    if (mode.eye_size != options_.expected.eye_size) {
      device_->close();
      health_->set_state(ConnectionState::kDisconnected, "the camera opened at " + size_text(mode.eye_size) +
                                                             " per eye, the pipeline expects " +
                                                             size_text(options_.expected.eye_size));
      return false;
    }
  } catch (const DeviceError& e) {
    if (health_->snapshot().state != ConnectionState::kDisconnected || health_->snapshot().error != e.what()) {
      spdlog::warn("{}", e.what());
    }
    health_->set_state(ConnectionState::kDisconnected, e.what());
    return false;
  }
  open_ = true;
  open_offset_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  health_->set_state(ConnectionState::kConnected);
  spdlog::info("{}: connected", device_->description());
  return true;
}

std::optional<core::StereoFrame> ReconnectingSource::next() {
  while (true) {
    {
      const std::lock_guard lock(mutex_);
      if (interrupted_) return std::nullopt;
    }
    if (!open_ && !try_open()) {
      if (!wait_retry()) return std::nullopt;
      continue;
    }
    std::optional<core::StereoFrame> frame;
    try {
      frame = device_->grab(options_.frame_timeout);
    } catch (const DeviceError& e) {
      if (e.fault() == DeviceFault::kCorruptFrame) {
        health_->count_corrupt_frame(e.what());
        continue;
      }
      lose(e.what());
      continue;
    }
    if (!frame) {
      const std::lock_guard lock(mutex_);
      if (interrupted_) return std::nullopt;
    }
    if (!frame) {
      lose("no frame for " + std::to_string(options_.frame_timeout.count()) + " ms");
      continue;
    }
    if (frame->left.size() != options_.expected.eye_size) {
      health_->count_corrupt_frame("frame of " + size_text(frame->left.size()) + " per eye, expected " +
                                   size_text(options_.expected.eye_size));
      continue;
    }
    if (const std::optional<PairingStats> pairing = device_->pairing()) health_->set_pairing(*pairing);
    frame->index = next_index_++;
    frame->time_s = std::max(open_offset_s_ + frame->time_s, last_time_s_);  // never decreasing
    last_time_s_ = frame->time_s;
    return frame;
  }
}

}  // namespace smc::capture
