// A live camera as a StereoSource that survives unplugging (issue 5, DESIGN section 7 "device faults ... shown
// to the user while the server stays up"). States: connecting -> connected -> disconnected -> connected ...
// While disconnected, next() retries opening the camera every retry interval and blocks; a grab timeout or a
// disconnect closes the camera and goes back to retrying; a corrupt frame is counted and skipped. Frame indices
// and times continue across reconnections (time from the source's start on the steady clock plus the camera's
// own frame times). interrupt() ends next() for shutdown. The state is published through SourceHealth.
// Thread-safety: next() on one thread; interrupt() and info() from any thread.
#pragma once

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>

#include "capture/camera_device.h"
#include "capture/source_health.h"
#include "capture/stereo_source.h"

namespace smc::capture {

struct ReconnectOptions {
  CameraMode expected;  // the mode the pipeline is built for; a camera opening in another mode is refused
  std::chrono::milliseconds retry_interval{500};
  std::chrono::milliseconds frame_timeout{2000};  // no frame for this long: the camera is treated as gone
};

class ReconnectingSource final : public StereoSource {
 public:
  ReconnectingSource(std::unique_ptr<CameraDevice> device, ReconnectOptions options,
                     std::shared_ptr<SourceHealth> health);
  ~ReconnectingSource() override;

  SourceInfo info() const override;
  std::optional<core::StereoFrame> next() override;
  void interrupt() override;

  const std::shared_ptr<SourceHealth>& health() const { return health_; }

 private:
  bool try_open();  // false when the camera could not be opened
  void lose(const std::string& why);
  bool wait_retry();  // false when interrupted

  std::unique_ptr<CameraDevice> device_;
  const ReconnectOptions options_;
  const std::shared_ptr<SourceHealth> health_;
  const std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  bool open_ = false;
  double open_offset_s_ = 0.0;  // source time at which the camera was (re)opened
  std::int64_t next_index_ = 0;
  double last_time_s_ = -1.0;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool interrupted_ = false;
};

}  // namespace smc::capture
