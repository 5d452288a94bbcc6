// The live server's pipeline (DESIGN sections 6, 7; issue 3): a capture thread paces the source at its native
// rate from the frames' timestamps (a recording plays in real time) and stamps each frame with the steady
// clock; a drop-oldest queue of 2 (one in flight, one waiting) feeds one processing worker; each result is
// published to the frame subscribers (network, session recorder), and the images of watched preview channels
// go through a latest-wins slot to a preview thread that draws and JPEG-encodes only those channels, at most at
// the rate their watchers asked for. A config change is applied between frames. Neither the number nor the
// speed of subscribers changes the pipeline's rate: subscribers must return quickly.
// stop() wakes every wait and joins every thread. Thread-safety: safe to call from any thread.
#pragma once

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "capture/stereo_source.h"
#include "pipeline/bounded_queue.h"
#include "pipeline/config.h"
#include "pipeline/frame_processor.h"
#include "pipeline/subscribers.h"
#include "preview/channel.h"

namespace smc::pipeline {

using SteadyClock = std::chrono::steady_clock;

struct LiveOptions {
  bool real_time = true;           // pace by timestamps (recordings, synthetic); false for live cameras
  std::size_t queue_capacity = 2;  // capture -> processing
  int jpeg_quality = 80;
  std::size_t latency_samples = 512;  // window of the latency percentiles
  std::int64_t loop_frames = 0;       // frames per pass of a looping source: tracking restarts with each pass
};

// One processed frame as published.
struct LiveFrame {
  std::shared_ptr<const core::FrameResult> result;
  // When the capture thread handed the frame on, and from then until its result was ready; a first frame
  // held until the next (FramePipeline::process) carries the next one's.
  SteadyClock::time_point captured;
  double processing_ms = 0.0;
};

// One encoded preview image.
struct PreviewFrame {
  preview::Channel channel = preview::Channel::kLeft;
  std::int64_t index = 0;
  SteadyClock::time_point captured;
  std::shared_ptr<const std::string> jpeg;
};

struct LatencyPercentiles {
  double p50_ms = 0, p90_ms = 0, p99_ms = 0, max_ms = 0;
  std::size_t samples = 0;
};

// Milliseconds samples in a ring; percentiles on demand. Thread-safety: not thread-safe.
class LatencyWindow {
 public:
  explicit LatencyWindow(std::size_t capacity) : capacity_(capacity) {}
  void add(double ms);
  LatencyPercentiles percentiles() const;

 private:
  std::size_t capacity_;
  std::deque<double> samples_;
};

struct LiveStatus {
  std::string source;
  std::string state;  // "starting", "running", "finished" (a bounded source ended), "failed", "stopped"
  std::string error;  // why it failed
  double fps = 0.0;   // processed frames per second over the last two seconds
  LatencyPercentiles processing_latency;
  std::uint64_t frames_captured = 0, frames_processed = 0, frames_dropped = 0;
  std::array<std::uint64_t, preview::kChannelCount> previews_encoded{};
};

class LivePipeline {
 public:
  // Throws core::InputError when the processor cannot be built for config.
  LivePipeline(std::unique_ptr<capture::StereoSource> source, ProcessorFactory factory, const Config& config,
               LiveOptions options = {});
  ~LivePipeline();
  LivePipeline(const LivePipeline&) = delete;
  LivePipeline& operator=(const LivePipeline&) = delete;

  void start();
  // Idempotent; returns once every thread has ended.
  void stop();

  // Callbacks run on the processing (frames) and preview (previews) threads; the list outlives them.
  Subscription subscribe_frames(Subscribers<LiveFrame>::Callback callback) { return frames_.add(std::move(callback)); }
  // Raw-frame tap (issue 5, raw session recording): called on the processing thread with each frame about to be
  // processed; returning true resets the processor first, so what follows is processed from a clean state as a
  // replay of a recording starting there would be. One tap at a time; it must return quickly.
  using FrameTap = std::function<bool(const core::StereoFrame&)>;
  Subscription tap_frames(FrameTap tap);
  Subscription subscribe_previews(Subscribers<PreviewFrame>::Callback callback) {
    return previews_.add(std::move(callback));
  }
  // Asks for a channel to be encoded at up to max_fps (0: every frame) while the returned watch lives.
  Subscription watch(preview::Channel channel, double max_fps);

  // The config must be valid (apply_patch validates); it takes effect before the next frame.
  void set_config(const Config& config);
  Config config() const;
  const capture::SourceInfo& source_info() const { return source_info_; }
  LiveStatus status() const;

 private:
  struct Captured {
    core::StereoFrame frame;
    SteadyClock::time_point captured;
  };
  struct PreviewJob {
    std::shared_ptr<const core::FrameResult> result;
    SteadyClock::time_point captured;
    ChannelSet channels;
    preview::PreviewSources sources;
  };

  void run_capture();
  void run_processing();
  void run_previews();
  bool wait_until(SteadyClock::time_point deadline);  // false when stopping
  void process_one(Captured& captured);
  ChannelSet due_channels(SteadyClock::time_point now);
  void fail(const std::string& stage, const std::string& message);

  std::unique_ptr<capture::StereoSource> source_;
  const capture::SourceInfo source_info_;
  const ProcessorFactory factory_;
  const LiveOptions options_;
  std::unique_ptr<FrameProcessor> processor_;  // processing thread only (after start)

  BoundedQueue<Captured> queue_;
  Subscribers<LiveFrame> frames_;
  Subscribers<PreviewFrame> previews_;
  std::mutex tap_mutex_;  // guards tap_; held while it runs
  FrameTap tap_;

  mutable std::mutex mutex_;  // guards everything below
  std::condition_variable wake_;
  bool stopping_ = false;
  bool started_ = false;
  Config config_;
  std::optional<Config> pending_config_;
  std::string state_ = "starting", error_;
  std::uint64_t captured_count_ = 0, processed_count_ = 0;
  std::deque<SteadyClock::time_point> recent_;  // processing completions of the last two seconds
  LatencyWindow latency_;
  std::uint64_t next_watch_id_ = 0;
  std::array<std::map<std::uint64_t, double>, preview::kChannelCount> watches_;  // id -> max fps
  std::array<SteadyClock::time_point, preview::kChannelCount> last_preview_{};
  std::array<std::uint64_t, preview::kChannelCount> previews_encoded_{};
  std::optional<PreviewJob> preview_slot_;  // latest wins

  std::jthread capture_thread_, processing_thread_, preview_thread_;
};

}  // namespace smc::pipeline
