// The connection state of a live source, shared between the capture thread (which updates it) and the status
// endpoint and WebSocket (which read it and are told of changes): connecting, connected, disconnected, with the
// last fault and the number of reconnections. Recordings and the synthetic source are always "connected".
// Thread-safety: safe from any thread; the listener runs on the updating thread and must be quick.
#pragma once

#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "capture/timestamp_pairer.h"

namespace smc::capture {

enum class ConnectionState { kConnecting, kConnected, kDisconnected };

constexpr std::string_view name_of(ConnectionState state) {
  switch (state) {
    case ConnectionState::kConnecting:
      return "connecting";
    case ConnectionState::kConnected:
      return "connected";
    case ConnectionState::kDisconnected:
      return "disconnected";
  }
  return "disconnected";
}

struct HealthSnapshot {
  ConnectionState state = ConnectionState::kConnecting;
  std::string error;             // the last fault, empty when none
  std::uint64_t reconnects = 0;  // connected again after a disconnection
  std::uint64_t corrupt_frames = 0;
  std::optional<PairingStats> pairing;  // uvc-pair only
};

class SourceHealth {
 public:
  using Listener = std::function<void(const HealthSnapshot&)>;

  HealthSnapshot snapshot() const {
    const std::lock_guard lock(mutex_);
    return snapshot_;
  }
  // Called with each change of state (not for counters alone); replaces the previous listener.
  void set_listener(Listener listener) {
    const std::lock_guard lock(mutex_);
    listener_ = std::move(listener);
  }
  void set_state(ConnectionState state, std::string error = {}) {
    const std::lock_guard lock(mutex_);
    const bool changed = state != snapshot_.state;
    if (state == ConnectionState::kConnected && snapshot_.state == ConnectionState::kDisconnected && ever_connected_) {
      ++snapshot_.reconnects;
    }
    if (state == ConnectionState::kConnected) ever_connected_ = true;
    snapshot_.state = state;
    if (!error.empty() || state == ConnectionState::kConnected) snapshot_.error = std::move(error);
    if (changed && listener_) listener_(snapshot_);
  }
  void set_pairing(const PairingStats& pairing) {
    const std::lock_guard lock(mutex_);
    snapshot_.pairing = pairing;
  }
  void count_corrupt_frame(std::string error) {
    const std::lock_guard lock(mutex_);
    ++snapshot_.corrupt_frames;
    snapshot_.error = std::move(error);
  }

 private:
  mutable std::mutex mutex_;
  HealthSnapshot snapshot_;
  bool ever_connected_ = false;
  Listener listener_;
};

}  // namespace smc::capture
