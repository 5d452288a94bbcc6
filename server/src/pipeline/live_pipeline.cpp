#include "pipeline/live_pipeline.h"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "core/check.h"

namespace smc::pipeline {
namespace {

constexpr auto kFpsWindow = std::chrono::seconds(2);
// A frame due more than this in the past means the source or the machine stalled: pacing restarts from now
// rather than rushing through the backlog.
constexpr auto kMaxPacingLag = std::chrono::seconds(1);
// A preview is due when this fraction of its interval has passed, so a 10 frames/s cap on a 30 frames/s
// source takes every third frame despite timing jitter.
constexpr double kPreviewIntervalSlack = 0.9;

double ms_between(SteadyClock::time_point from, SteadyClock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

double percentile(std::vector<double>& sorted, double fraction) {
  if (sorted.empty()) return 0.0;
  const auto rank = static_cast<std::size_t>(fraction * static_cast<double>(sorted.size() - 1) + 0.5);
  return sorted[std::min(rank, sorted.size() - 1)];
}

}  // namespace

void LatencyWindow::add(double ms) {
  samples_.push_back(ms);
  if (samples_.size() > capacity_) samples_.pop_front();
}

LatencyPercentiles LatencyWindow::percentiles() const {
  std::vector<double> sorted(samples_.begin(), samples_.end());
  std::sort(sorted.begin(), sorted.end());
  LatencyPercentiles result;
  result.samples = sorted.size();
  result.p50_ms = percentile(sorted, 0.50);
  result.p90_ms = percentile(sorted, 0.90);
  result.p99_ms = percentile(sorted, 0.99);
  result.max_ms = sorted.empty() ? 0.0 : sorted.back();
  return result;
}

LivePipeline::LivePipeline(std::unique_ptr<capture::StereoSource> source, ProcessorFactory factory,
                           const Config& config, LiveOptions options)
    : source_(std::move(source)),
      source_info_(source_->info()),
      factory_(std::move(factory)),
      options_(options),
      processor_(factory_(config)),
      queue_(options.queue_capacity, OverflowPolicy::kDropOldest),
      config_(config),
      latency_(options.latency_samples) {}

LivePipeline::~LivePipeline() { stop(); }

void LivePipeline::start() {
  const std::lock_guard lock(mutex_);
  SMC_CHECK(!started_, "LivePipeline::start called twice");
  started_ = true;
  state_ = "running";
  capture_thread_ = std::jthread([this] { run_capture(); });
  processing_thread_ = std::jthread([this] { run_processing(); });
  preview_thread_ = std::jthread([this] { run_previews(); });
}

void LivePipeline::stop() {
  {
    const std::lock_guard lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
    if (state_ == "running" || state_ == "starting") state_ = "stopped";
  }
  wake_.notify_all();
  queue_.close();
  source_->interrupt();  // a live camera's next() may be waiting for the device
  for (std::jthread* thread : {&capture_thread_, &processing_thread_, &preview_thread_}) {
    if (thread->joinable()) thread->join();
  }
}

Subscription LivePipeline::tap_frames(FrameTap tap) {
  const std::lock_guard lock(tap_mutex_);
  SMC_CHECK(!tap_, "one frame tap at a time");
  tap_ = std::move(tap);
  return Subscription([this] {
    const std::lock_guard unlock(tap_mutex_);
    tap_ = nullptr;
  });
}

Subscription LivePipeline::watch(preview::Channel channel, double max_fps) {
  const std::lock_guard lock(mutex_);
  const std::uint64_t id = next_watch_id_++;
  watches_[preview::index_of(channel)][id] = std::max(max_fps, 0.0);
  return Subscription([this, channel, id] {
    const std::lock_guard unlock(mutex_);
    watches_[preview::index_of(channel)].erase(id);
  });
}

void LivePipeline::set_config(const Config& config) {
  const std::lock_guard lock(mutex_);
  pending_config_ = config;
  config_ = config;
}

Config LivePipeline::config() const {
  const std::lock_guard lock(mutex_);
  return config_;
}

LiveStatus LivePipeline::status() const {
  const std::lock_guard lock(mutex_);
  LiveStatus status;
  status.source = source_info_.description;
  status.state = state_;
  status.error = error_;
  const SteadyClock::time_point now = SteadyClock::now();
  std::size_t first = 0;
  while (first < recent_.size() && recent_[first] < now - kFpsWindow) ++first;
  const std::size_t count = recent_.size() - first;
  if (count >= 2) {
    const double span_s = std::chrono::duration<double>(recent_.back() - recent_[first]).count();
    if (span_s > 0) status.fps = static_cast<double>(count - 1) / span_s;
  }
  status.processing_latency = latency_.percentiles();
  status.frames_captured = captured_count_;
  status.frames_processed = processed_count_;
  status.frames_dropped = queue_.dropped();
  status.previews_encoded = previews_encoded_;
  return status;
}

bool LivePipeline::wait_until(SteadyClock::time_point deadline) {
  std::unique_lock lock(mutex_);
  wake_.wait_until(lock, deadline, [&] { return stopping_; });
  return !stopping_;
}

void LivePipeline::fail(const std::string& stage, const std::string& message) {
  spdlog::error("live pipeline: {} failed: {}", stage, message);
  const std::lock_guard lock(mutex_);
  state_ = "failed";
  error_ = stage + ": " + message;
}

void LivePipeline::run_capture() {
  std::optional<std::pair<SteadyClock::time_point, double>> origin;  // steady time of a frame time
  try {
    while (true) {
      std::optional<core::StereoFrame> frame = source_->next();
      if (!frame) {
        const std::lock_guard lock(mutex_);
        if (!stopping_) state_ = "finished";
        break;
      }
      if (options_.real_time) {
        const SteadyClock::time_point now = SteadyClock::now();
        if (!origin || frame->time_s < origin->second) origin = {now, frame->time_s};
        auto due = origin->first + std::chrono::duration_cast<SteadyClock::duration>(
                                       std::chrono::duration<double>(frame->time_s - origin->second));
        if (due < now - kMaxPacingLag) {
          origin = {now, frame->time_s};
          due = now;
        }
        if (!wait_until(due)) break;
      }
      {
        const std::lock_guard lock(mutex_);
        if (stopping_) break;
        ++captured_count_;
      }
      if (!queue_.push({std::move(*frame), SteadyClock::now()})) break;
    }
  } catch (const std::exception& e) {
    fail("capture", e.what());
  }
  queue_.close();
}

void LivePipeline::run_processing() {
  while (std::optional<Captured> captured = queue_.pop()) {
    try {
      process_one(*captured);
    } catch (const std::exception& e) {
      // Reported as the stage's state; the next frame is tried again (a device fault may pass).
      fail("processing", e.what());
    }
  }
}

void LivePipeline::process_one(Captured& captured) {
  std::optional<Config> new_config;
  {
    const std::lock_guard lock(mutex_);
    new_config.swap(pending_config_);
  }
  if (new_config) processor_ = factory_(*new_config);
  // A looping recording jumps back to its first frame: without a reset, the person's jump across the image
  // would count as motion and as a burst of speed.
  const std::int64_t loop_frames = options_.loop_frames;
  if (loop_frames > 0 && captured.frame.index > 0 && captured.frame.index % loop_frames == 0) processor_->reset();
  {
    const std::lock_guard tap_lock(tap_mutex_);
    if (tap_ && tap_(captured.frame)) processor_->reset();
  }

  // The previews this frame will feed are decided before processing, so the processor can prepare them.
  const ChannelSet channels = due_channels(SteadyClock::now());
  processor_->prepare(channels);
  std::vector<core::FrameResult> results = processor_->process(captured.frame);
  const SteadyClock::time_point done = SteadyClock::now();
  const double processing_ms = ms_between(captured.captured, done);
  {
    const std::lock_guard lock(mutex_);
    ++processed_count_;
    recent_.push_back(done);
    while (!recent_.empty() && recent_.front() < done - kFpsWindow) recent_.pop_front();
    latency_.add(processing_ms);
    if (state_ == "failed" || state_ == "starting") {
      state_ = "running";
      error_.clear();
    }
  }
  // The first frame after a reset comes with the second (FramePipeline::process); the previews show the last.
  std::shared_ptr<const core::FrameResult> result;
  for (core::FrameResult& completed : results) {
    result = std::make_shared<const core::FrameResult>(std::move(completed));
    frames_.publish(LiveFrame{result, captured.captured, processing_ms});
  }

  if (channels.none() || result == nullptr) return;
  PreviewJob job{result, captured.captured, channels, processor_->preview_sources(channels)};
  {
    const std::lock_guard lock(mutex_);
    preview_slot_ = std::move(job);  // latest wins: an older job not yet taken is dropped
  }
  wake_.notify_all();
}

ChannelSet LivePipeline::due_channels(SteadyClock::time_point now) {
  const std::lock_guard lock(mutex_);
  ChannelSet due;
  for (std::size_t c = 0; c < watches_.size(); ++c) {
    if (watches_[c].empty()) continue;
    double max_fps = 0.0;  // the fastest watcher sets the rate; 0 means every frame
    bool unlimited = false;
    for (const auto& [id, fps] : watches_[c]) {
      if (fps <= 0) unlimited = true;
      max_fps = std::max(max_fps, fps);
    }
    const double interval_ms = unlimited ? 0.0 : 1000.0 / max_fps;
    if (ms_between(last_preview_[c], now) >= kPreviewIntervalSlack * interval_ms) {
      due.set(c);
      last_preview_[c] = now;
    }
  }
  return due;
}

void LivePipeline::run_previews() {
  while (true) {
    PreviewJob job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || preview_slot_.has_value(); });
      if (stopping_) return;
      job = std::move(*preview_slot_);
      preview_slot_.reset();
    }
    for (std::size_t c = 0; c < job.channels.size(); ++c) {
      if (!job.channels[c]) continue;
      const auto channel = static_cast<preview::Channel>(c);
      try {
        std::string jpeg =
            preview::encode_jpeg(preview::render(channel, job.sources, *job.result), options_.jpeg_quality);
        if (jpeg.empty()) continue;
        {
          const std::lock_guard lock(mutex_);
          ++previews_encoded_[c];
        }
        previews_.publish(PreviewFrame{channel, job.result->index, job.captured,
                                       std::make_shared<const std::string>(std::move(jpeg))});
      } catch (const std::exception& e) {
        fail("preview", e.what());
      }
    }
  }
}

}  // namespace smc::pipeline
