// The raw recorder and its MJPEG AVI writer (issue 5): JPEG packets come back from the recording player byte
// for byte (odd sizes included), times relative to the first frame round-trip exactly, uncompressed frames are
// encoded, and with a tiny buffer every frame is either written or counted as dropped in recording.json.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <fstream>

#include "capture/raw_recorder.h"
#include "capture/recording_format.h"
#include "capture/recording_source.h"

namespace smc::capture {
namespace {

class RawRecorderTest : public ::testing::Test {
 protected:
  std::filesystem::path folder_ =
      std::filesystem::temp_directory_path() /
      ("smc_raw_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  void SetUp() override { std::filesystem::remove_all(folder_); }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  static core::StereoFrame jpeg_frame(int i, double time_s) {
    cv::Mat image(48, 128, CV_8UC3, cv::Scalar(10 * i, 200 - 5 * i, 90));
    cv::circle(image, {20 + 3 * i, 24}, 6 + i % 5, {255, 255, 255}, -1);
    std::vector<unsigned char> jpeg;
    cv::imencode(".jpg", image, jpeg, {cv::IMWRITE_JPEG_QUALITY, 70 + i % 7});
    if (jpeg.size() % 2 == 0 && i % 2 == 0) jpeg.push_back(0);  // odd sizes too (a trailing byte is valid)
    core::StereoFrame frame;
    frame.index = 100 + i;
    frame.time_s = time_s;
    frame.left = image(cv::Rect(0, 0, 64, 48));
    frame.right = image(cv::Rect(64, 0, 64, 48));
    frame.jpeg = std::make_shared<const std::vector<unsigned char>>(std::move(jpeg));
    return frame;
  }
};

TEST_F(RawRecorderTest, JpegPacketsAndTimesRoundTripExactly) {
  std::vector<core::StereoFrame> frames;
  for (int i = 0; i < 12; ++i) frames.push_back(jpeg_frame(i, 1234.5 + 0.0333 * i + (i % 3) * 1e-7));
  {
    RawRecorder recorder(folder_, {30.0, {64, 48}, "test", {}, 64, 95});
    for (const core::StereoFrame& frame : frames) recorder.add(frame);
    const RawRecorderCounters counters = recorder.finish();
    EXPECT_EQ(counters.frames_written, 12);
    EXPECT_EQ(counters.frames_dropped, 0);
  }
  RecordingSource source(folder_);
  EXPECT_EQ(source.info().eye_size, cv::Size(64, 48));
  std::vector<unsigned char> packet;
  std::int64_t index = 0;
  double time_s = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    ASSERT_TRUE(source.next_packet(packet, index, time_s)) << i;
    EXPECT_EQ(packet, *frames[i].jpeg) << i;
    EXPECT_EQ(index, static_cast<std::int64_t>(i));
    EXPECT_EQ(time_s, frames[i].time_s - frames[0].time_s) << "bit for bit, frame " << i;
  }
  EXPECT_FALSE(source.next_packet(packet, index, time_s));
}

TEST_F(RawRecorderTest, UncompressedFramesAreEncoded) {
  {
    RawRecorder recorder(folder_, {25.0, {32, 24}, "test", {}, 8, 100});
    core::StereoFrame frame;
    frame.left = cv::Mat(24, 32, CV_8UC1, cv::Scalar(40));
    frame.right = cv::Mat(24, 32, CV_8UC1, cv::Scalar(200));
    recorder.add(frame);
    recorder.finish();
  }
  RecordingSource source(folder_, {DecodeMode::kGray, false, {}});
  const std::optional<core::StereoFrame> frame = source.next();
  ASSERT_TRUE(frame);
  EXPECT_NEAR(cv::mean(frame->left)[0], 40, 1.5);
  EXPECT_NEAR(cv::mean(frame->right)[0], 200, 1.5);
  EXPECT_DOUBLE_EQ(source.info().fps, 25.0);
}

TEST_F(RawRecorderTest, AFullBufferDropsAndCountsFramesWithoutBlocking) {
  const core::StereoFrame frame = jpeg_frame(3, 0.0);
  RawRecorderCounters counters;
  {
    RawRecorder recorder(folder_, {30.0, {64, 48}, "test", {}, 1, 95});
    for (int i = 0; i < 300; ++i) {
      core::StereoFrame copy = frame;
      copy.time_s = i / 30.0;
      recorder.add(copy);
    }
    counters = recorder.finish();
    recorder.add(frame);  // after finish: ignored
    EXPECT_EQ(recorder.counters().frames_written, counters.frames_written);
  }
  EXPECT_EQ(counters.frames_written + counters.frames_dropped, 300);
  EXPECT_GE(counters.frames_written, 1);
  std::ifstream in(RecordingPaths{folder_}.metadata());
  const nlohmann::json info = nlohmann::json::parse(in);
  EXPECT_EQ(info["frames"], counters.frames_written);
  EXPECT_EQ(info["frames_dropped"], counters.frames_dropped);
  EXPECT_EQ(load_timestamps(folder_).size(), static_cast<std::size_t>(counters.frames_written));
}

}  // namespace
}  // namespace smc::capture
