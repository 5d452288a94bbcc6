// The live pipeline's threading with a hand-made source and processor: real-time pacing from timestamps,
// fan-out to subscribers, drop-oldest under a slow processor, previews only for watched channels and at the
// watched rate, config changes between frames, and a stop that ends every thread promptly.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <optional>
#include <thread>

#include "pipeline/live_pipeline.h"

namespace smc::pipeline {
namespace {

using namespace std::chrono_literals;

class CountingSource final : public capture::StereoSource {
 public:
  CountingSource(double fps, std::int64_t frames) : fps_(fps), frames_(frames) {}
  capture::SourceInfo info() const override { return {"test:counting", fps_, {32, 24}, frames_}; }
  std::optional<core::StereoFrame> next() override {
    if (frames_ > 0 && index_ >= frames_) return std::nullopt;
    core::StereoFrame frame;
    frame.index = index_;
    frame.time_s = static_cast<double>(index_) / fps_;
    frame.left = cv::Mat(24, 32, CV_8U, cv::Scalar(static_cast<int>(index_ % 256)));
    frame.right = frame.left.clone();
    ++index_;
    return frame;
  }

 private:
  double fps_;
  std::int64_t frames_;
  std::int64_t index_ = 0;
};

struct ProcessorLog {
  std::atomic<int> built{0};
  std::atomic<int> last_model_level{-1};
  std::atomic<int> preview_requests{0};
};

class FakeProcessor final : public FrameProcessor {
 public:
  FakeProcessor(const Config& config, ProcessorLog& log, std::chrono::milliseconds work)
      : model_level_(config.pose.model_level), log_(log), work_(work) {
    ++log_.built;
  }
  std::vector<core::FrameResult> process(const core::StereoFrame& frame) override {
    if (work_ > 0ms) std::this_thread::sleep_for(work_);  // stands in for vision work
    log_.last_model_level = model_level_;
    core::FrameResult result;
    result.index = frame.index;
    result.time_s = frame.time_s;
    last_ = frame.left;
    return {result};
  }
  preview::PreviewSources preview_sources(ChannelSet wanted) const override {
    ++log_.preview_requests;
    preview::PreviewSources sources;
    if (wanted.any()) sources.left_grey = last_.clone();
    return sources;
  }

 private:
  int model_level_;
  ProcessorLog& log_;
  std::chrono::milliseconds work_;
  cv::Mat last_;
};

ProcessorFactory fake_factory(ProcessorLog& log, std::chrono::milliseconds work = 0ms) {
  return [&log, work](const Config& config) { return std::make_unique<FakeProcessor>(config, log, work); };
}

TEST(LatencyWindow, Percentiles) {
  LatencyWindow window(100);
  for (int i = 1; i <= 100; ++i) window.add(i);
  const LatencyPercentiles p = window.percentiles();
  EXPECT_NEAR(p.p50_ms, 50.5, 1.0);
  EXPECT_NEAR(p.p99_ms, 99.0, 1.0);
  EXPECT_EQ(p.max_ms, 100.0);
}

TEST(LivePipeline, PlaysInRealTimeAndPublishesEveryFrame) {
  ProcessorLog log;
  LivePipeline live(std::make_unique<CountingSource>(50.0, 25), fake_factory(log), Config{});
  std::mutex mutex;
  std::vector<std::int64_t> indices;
  std::vector<double> latencies;
  Subscription subscription = live.subscribe_frames([&](const LiveFrame& frame) {
    const std::lock_guard lock(mutex);
    indices.push_back(frame.result->index);
    latencies.push_back(frame.processing_ms);
  });
  const auto start = SteadyClock::now();
  live.start();
  while (live.status().state == "running" && SteadyClock::now() - start < 5s) std::this_thread::sleep_for(10ms);
  const double elapsed_s = std::chrono::duration<double>(SteadyClock::now() - start).count();
  live.stop();
  // 25 frames at 50 frames/s take about half a second: paced, not as fast as possible.
  EXPECT_GT(elapsed_s, 0.4);
  EXPECT_LT(elapsed_s, 3.0);
  const std::lock_guard lock(mutex);
  ASSERT_EQ(indices.size(), 25u);
  for (std::size_t i = 0; i < indices.size(); ++i) EXPECT_EQ(indices[i], static_cast<std::int64_t>(i));
  for (const double ms : latencies) EXPECT_GE(ms, 0.0);
  EXPECT_EQ(live.status().frames_dropped, 0u);
}

TEST(LivePipeline, SlowProcessingDropsOldestFramesInsteadOfQueueing) {
  ProcessorLog log;
  LivePipeline live(std::make_unique<CountingSource>(200.0, 100), fake_factory(log, 20ms), Config{});
  std::atomic<int> published{0};
  std::atomic<std::int64_t> last_index{-1};
  Subscription subscription = live.subscribe_frames([&](const LiveFrame& frame) {
    ++published;
    last_index = frame.result->index;
  });
  live.start();
  const auto start = SteadyClock::now();
  while (live.status().state == "running" && SteadyClock::now() - start < 5s) std::this_thread::sleep_for(10ms);
  live.stop();
  const LiveStatus status = live.status();
  EXPECT_GT(status.frames_dropped, 20u);
  EXPECT_EQ(static_cast<std::uint64_t>(published.load()) + status.frames_dropped, 100u);
  EXPECT_EQ(last_index.load(), 99);
}

TEST(LivePipeline, EncodesOnlyWatchedChannelsAtTheWatchedRate) {
  ProcessorLog log;
  LivePipeline live(std::make_unique<CountingSource>(100.0, 0), fake_factory(log), Config{});
  std::atomic<int> left{0}, overlay{0};
  Subscription previews = live.subscribe_previews([&](const PreviewFrame& frame) {
    EXPECT_FALSE(frame.jpeg->empty());
    EXPECT_EQ(static_cast<unsigned char>((*frame.jpeg)[0]), 0xFF);  // JPEG SOI marker
    (frame.channel == preview::Channel::kLeft ? left : overlay)++;
  });
  live.start();
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(left.load() + overlay.load(), 0);  // nobody watches: nothing is encoded
  EXPECT_EQ(log.preview_requests.load(), 0);
  {
    Subscription watch = live.watch(preview::Channel::kLeft, 10.0);
    std::this_thread::sleep_for(1000ms);
  }
  const int seen = left.load();
  std::this_thread::sleep_for(300ms);
  live.stop();
  EXPECT_GE(seen, 6);  // about 10 in one second
  EXPECT_LE(seen, 13);
  EXPECT_LE(left.load(), seen + 1);  // the watch ended: encoding stopped
  EXPECT_EQ(overlay.load(), 0);
}

TEST(LivePipeline, ConfigChangesApplyBetweenFrames) {
  ProcessorLog log;
  LivePipeline live(std::make_unique<CountingSource>(100.0, 0), fake_factory(log), Config{});
  live.start();
  Config config;
  config.pose.model_level = 3;
  live.set_config(config);
  const auto start = SteadyClock::now();
  while (log.last_model_level.load() != 3 && SteadyClock::now() - start < 2s) std::this_thread::sleep_for(5ms);
  live.stop();
  EXPECT_EQ(log.last_model_level.load(), 3);
  EXPECT_EQ(live.config().pose.model_level, 3);
  EXPECT_EQ(log.built.load(), 2);
}

TEST(LivePipeline, StopEndsPromptlyWhileAFrameIsDueLater) {
  ProcessorLog log;
  // One frame every 10 s: the capture thread waits on its pacing deadline when stop() comes.
  LivePipeline live(std::make_unique<CountingSource>(0.1, 0), fake_factory(log), Config{});
  live.start();
  std::this_thread::sleep_for(100ms);
  const auto start = SteadyClock::now();
  live.stop();
  EXPECT_LT(SteadyClock::now() - start, 500ms);
  EXPECT_EQ(live.status().state, "stopped");
}

TEST(LivePipeline, AProcessingFailureIsReportedAndTheServerGoesOn) {
  class Throwing final : public FrameProcessor {
   public:
    explicit Throwing(std::atomic<bool>& threw) : threw_(threw) {}
    std::vector<core::FrameResult> process(const core::StereoFrame& frame) override {
      if (frame.index == 2) {
        threw_ = true;
        throw core::CheckFailure("broken invariant on frame 2");
      }
      return {{frame.index, frame.time_s, {}, {}}};
    }
    preview::PreviewSources preview_sources(ChannelSet) const override { return {}; }

   private:
    std::atomic<bool>& threw_;
  };
  std::atomic<bool> threw{false};
  LivePipeline live(
      std::make_unique<CountingSource>(100.0, 6), [&threw](const Config&) { return std::make_unique<Throwing>(threw); },
      Config{});
  std::atomic<int> published{0};
  std::atomic<bool> after_failure{false}, failed_frame{false};
  Subscription subscription = live.subscribe_frames([&](const LiveFrame& frame) {
    ++published;
    if (frame.result->index > 2) after_failure = true;
    if (frame.result->index == 2) failed_frame = true;
  });
  live.start();
  const auto start = SteadyClock::now();
  while (live.status().state != "finished" && SteadyClock::now() - start < 3s) std::this_thread::sleep_for(10ms);
  live.stop();
  const LiveStatus status = live.status();
  // Every frame but the failed one is published, less those the drop-oldest queue let go on a loaded machine
  // (frame 2 itself among them, then nothing failed).
  EXPECT_TRUE(after_failure.load());
  EXPECT_FALSE(failed_frame.load());
  EXPECT_EQ(static_cast<std::uint64_t>(published.load()) + status.frames_dropped, threw.load() ? 5u : 6u);
  if (status.frames_dropped == 0) {
    EXPECT_TRUE(threw.load());
  }
}

}  // namespace
}  // namespace smc::pipeline

namespace smc::pipeline {
namespace {

// FramePipeline returns the first frame after a reset with the second: both are published, in frame order.
TEST(LivePipeline, PublishesAHeldFirstFrameBeforeTheFrameThatCompletedIt) {
  class HoldingFirst final : public FrameProcessor {
   public:
    std::vector<core::FrameResult> process(const core::StereoFrame& frame) override {
      if (!held_) {
        held_ = core::FrameResult{frame.index, frame.time_s, {}, {}};
        return {};
      }
      std::vector<core::FrameResult> results;
      if (held_->index >= 0) results.push_back(*held_);
      held_->index = -1;
      results.push_back({frame.index, frame.time_s, {}, {}});
      return results;
    }
    preview::PreviewSources preview_sources(ChannelSet) const override { return {}; }

   private:
    std::optional<core::FrameResult> held_;
  };
  LivePipeline live(
      std::make_unique<CountingSource>(100.0, 12), [](const Config&) { return std::make_unique<HoldingFirst>(); },
      Config{});
  std::mutex mutex;
  std::vector<std::int64_t> indices;
  Subscription subscription = live.subscribe_frames([&](const LiveFrame& frame) {
    const std::lock_guard lock(mutex);
    indices.push_back(frame.result->index);
  });
  live.start();
  const auto start = SteadyClock::now();
  while (live.status().state == "running" && SteadyClock::now() - start < 3s) std::this_thread::sleep_for(10ms);
  live.stop();
  const std::lock_guard lock(mutex);
  ASSERT_EQ(indices.size(), 12u);
  for (std::size_t i = 0; i < indices.size(); ++i) EXPECT_EQ(indices[i], static_cast<std::int64_t>(i));
  EXPECT_EQ(live.status().frames_processed, 12u);
}

TEST(LivePipeline, ALoopingSourceResetsTheProcessorAtEachPass) {
  class ResetCounting final : public FrameProcessor {
   public:
    explicit ResetCounting(std::atomic<int>& resets) : resets_(resets) {}
    std::vector<core::FrameResult> process(const core::StereoFrame& frame) override {
      return {{frame.index, frame.time_s, {}, {}}};
    }
    void reset() override { ++resets_; }
    preview::PreviewSources preview_sources(ChannelSet) const override { return {}; }

   private:
    std::atomic<int>& resets_;
  };
  std::atomic<int> resets{0};
  LiveOptions options;
  options.loop_frames = 10;
  LivePipeline live(
      std::make_unique<CountingSource>(200.0, 35),
      [&resets](const Config&) { return std::make_unique<ResetCounting>(resets); }, Config{}, options);
  live.start();
  const auto start = SteadyClock::now();
  while (live.status().state == "running" && SteadyClock::now() - start < 3s) std::this_thread::sleep_for(10ms);
  live.stop();
  EXPECT_EQ(resets.load(), 3);  // at frames 10, 20 and 30
}

}  // namespace
}  // namespace smc::pipeline
