// The disconnect/reconnect state machine of live cameras (issue 5) with a fake camera: absent at start,
// connected, unplugged mid-stream (a DeviceError or silence), back again; the source never ends or throws,
// reports each state through SourceHealth, keeps indices and times increasing, and interrupt() ends it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <deque>
#include <thread>

#include "capture/device_error.h"
#include "capture/reconnecting_source.h"

namespace smc::capture {
namespace {

using namespace std::chrono_literals;

// What the fake camera does at each call, scripted by the test.
enum class Step { kAbsent, kOpens, kFrame, kUnplug, kSilence, kCorrupt, kWrongSize };

class FakeCamera final : public CameraDevice {
 public:
  explicit FakeCamera(std::deque<Step> script) : script_(std::move(script)) {}
  std::string description() const override { return "fake"; }
  CameraMode open() override {
    ++opens;
    const Step step = take();
    if (step == Step::kWrongSize) return {{32, 24}, 30};
    if (step != Step::kOpens) throw DeviceError(DeviceFault::kNotFound, "fake: not attached");
    open_ = true;
    frame_ = 0;
    return {{16, 12}, 30};
  }
  void close() override {
    if (open_) ++closes;
    open_ = false;
  }
  std::optional<core::StereoFrame> grab(std::chrono::milliseconds) override {
    EXPECT_TRUE(open_) << "grab on a closed camera";
    const Step step = take();
    if (step == Step::kUnplug) throw DeviceError(DeviceFault::kDisconnected, "fake: unplugged");
    if (step == Step::kSilence) return std::nullopt;
    if (step == Step::kCorrupt) throw DeviceError(DeviceFault::kCorruptFrame, "fake: bad JPEG");
    core::StereoFrame frame;
    frame.index = frame_;
    frame.time_s = 0.001 * static_cast<double>(frame_++);  // camera time restarts at each open
    frame.left = cv::Mat(12, 16, CV_8UC1, cv::Scalar(static_cast<double>(frames_given)));
    frame.right = frame.left.clone();
    ++frames_given;
    return frame;
  }
  int opens = 0, closes = 0, frames_given = 0;

 private:
  Step take() {
    if (script_.empty()) return Step::kAbsent;
    const Step step = script_.front();
    script_.pop_front();
    return step;
  }
  std::deque<Step> script_;
  bool open_ = false;
  std::int64_t frame_ = 0;
};

ReconnectOptions fast() {
  ReconnectOptions options;
  options.expected = {{16, 12}, 30};
  options.retry_interval = 1ms;
  options.frame_timeout = 5ms;
  return options;
}

TEST(ReconnectingSource, SurvivesUnplugAndSilenceAndReportsEachState) {
  using S = Step;
  auto camera = std::make_unique<FakeCamera>(std::deque<Step>{S::kAbsent, S::kAbsent, S::kOpens, S::kFrame, S::kFrame,
                                                              S::kUnplug, S::kAbsent, S::kOpens, S::kCorrupt, S::kFrame,
                                                              S::kSilence, S::kOpens, S::kFrame});
  FakeCamera& fake = *camera;
  auto health = std::make_shared<SourceHealth>();
  std::vector<std::string> changes;
  health->set_listener([&](const HealthSnapshot& s) { changes.emplace_back(name_of(s.state)); });
  ReconnectingSource source(std::move(camera), fast(), health);
  EXPECT_EQ(source.info().frame_count, 0) << "a live source is unbounded";
  EXPECT_EQ(source.info().eye_size, cv::Size(16, 12));

  std::vector<core::StereoFrame> frames;
  for (int i = 0; i < 4; ++i) {
    std::optional<core::StereoFrame> frame = source.next();
    ASSERT_TRUE(frame) << i;
    frames.push_back(*frame);
    if (i == 0) {
      EXPECT_EQ(health->snapshot().state, ConnectionState::kConnected);
    }
  }
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].index, static_cast<std::int64_t>(i));
    EXPECT_EQ(static_cast<int>(frames[i].left.at<unsigned char>(0, 0)), static_cast<int>(i))
        << "every frame the camera gave, in order";
    if (i > 0) {
      EXPECT_GE(frames[i].time_s, frames[i - 1].time_s);
    }
  }
  EXPECT_GT(frames[2].time_s, frames[1].time_s) << "time continues across the reconnection";
  EXPECT_EQ(fake.opens, 6);
  EXPECT_EQ(health->snapshot().reconnects, 2u);
  EXPECT_EQ(health->snapshot().corrupt_frames, 1u);
  const std::vector<std::string> expected = {"disconnected", "connected",    "disconnected",
                                             "connected",    "disconnected", "connected"};
  EXPECT_EQ(changes, expected);
}

TEST(ReconnectingSource, ACameraInAnotherModeIsRefusedAndRetried) {
  auto camera = std::make_unique<FakeCamera>(std::deque<Step>{Step::kWrongSize, Step::kOpens, Step::kFrame});
  auto health = std::make_shared<SourceHealth>();
  ReconnectingSource source(std::move(camera), fast(), health);
  ASSERT_TRUE(source.next());
  EXPECT_EQ(health->snapshot().state, ConnectionState::kConnected);
  EXPECT_EQ(health->snapshot().reconnects, 0u) << "the first connection is not a reconnection";
}

TEST(ReconnectingSource, InterruptEndsAWaitForAnAbsentCamera) {
  ReconnectOptions options = fast();
  options.retry_interval = 10s;
  auto health = std::make_shared<SourceHealth>();
  ReconnectingSource source(std::make_unique<FakeCamera>(std::deque<Step>{}), options, health);
  std::optional<core::StereoFrame> result = core::StereoFrame{};
  const auto started = std::chrono::steady_clock::now();
  std::thread capture([&] { result = source.next(); });
  while (health->snapshot().state != ConnectionState::kDisconnected) std::this_thread::sleep_for(1ms);
  source.interrupt();
  capture.join();
  EXPECT_FALSE(result);
  EXPECT_LT(std::chrono::steady_clock::now() - started, 5s);
  EXPECT_THAT(health->snapshot().error, ::testing::HasSubstr("not attached"));
  EXPECT_FALSE(source.next()) << "stays ended";
}

}  // namespace
}  // namespace smc::capture
