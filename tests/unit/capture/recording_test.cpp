#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "capture/recording_format.h"
#include "capture/recording_source.h"
#include "capture/recording_writer.h"
#include "core/check.h"

namespace smc::capture {
namespace {

using ::testing::HasSubstr;

class RecordingFolder : public ::testing::Test {
 protected:
  std::filesystem::path folder_ =
      std::filesystem::temp_directory_path() /
      ("smc_recording_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  void SetUp() override { std::filesystem::remove_all(folder_); }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  // Frames with a distinct flat colour per eye and frame, so that the split can be checked after JPEG.
  static core::StereoFrame make_frame(int index, cv::Size size, double time_s) {
    core::StereoFrame frame;
    frame.index = index;
    frame.time_s = time_s;
    frame.left = cv::Mat(size, CV_8UC3, cv::Scalar(20 + 10 * index, 60, 200));
    frame.right = cv::Mat(size, CV_8UC3, cv::Scalar(220, 40 + 10 * index, 30));
    return frame;
  }

  void write_recording(int frames, bool jittered_times) {
    RecordingWriter writer(folder_, {30.0, {64, 48}, "test"});
    for (int i = 0; i < frames; ++i) {
      const double t = i / 30.0 + (jittered_times && i % 2 == 1 ? 0.004 : 0.0);
      writer.write(make_frame(i, {64, 48}, t));
    }
    writer.finish();
  }

  std::string open_error() {
    try {
      RecordingSource source(folder_);
    } catch (const core::InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(RecordingFolder, WriterAndSourceRoundTripFramesAndSplitTheEyes) {
  write_recording(5, false);
  RecordingSource source(folder_);
  EXPECT_EQ(source.info().eye_size, cv::Size(64, 48));
  EXPECT_EQ(source.info().frame_count, 5);
  int count = 0;
  while (std::optional<core::StereoFrame> frame = source.next()) {
    const cv::Scalar left = cv::mean(frame->left), right = cv::mean(frame->right);
    EXPECT_NEAR(left[0], 20 + 10 * count, 3) << count;
    EXPECT_NEAR(right[0], 220, 3) << count;
    EXPECT_NEAR(right[1], 40 + 10 * count, 3) << count;
    EXPECT_DOUBLE_EQ(frame->time_s, count / 30.0);
    EXPECT_EQ(frame->index, count);
    ++count;
  }
  EXPECT_EQ(count, 5);
  EXPECT_FALSE(std::filesystem::exists(RecordingPaths{folder_}.timestamps())) << "uniform times need no file";
}

TEST_F(RecordingFolder, NonUniformTimestampsAreWrittenAndReadBack) {
  write_recording(4, true);
  ASSERT_TRUE(std::filesystem::exists(RecordingPaths{folder_}.timestamps()));
  RecordingSource source(folder_);
  source.next();
  const std::optional<core::StereoFrame> second = source.next();
  ASSERT_TRUE(second);
  EXPECT_NEAR(second->time_s, 1 / 30.0 + 0.004, 1e-6);
}

TEST_F(RecordingFolder, LoopingKeepsTimeIncreasing) {
  write_recording(3, false);
  RecordingSource source(folder_, {DecodeMode::kGray, true, {}});
  double last_time = -1;
  for (int i = 0; i < 8; ++i) {
    const std::optional<core::StereoFrame> frame = source.next();
    ASSERT_TRUE(frame);
    EXPECT_EQ(frame->index, i);
    EXPECT_GT(frame->time_s, last_time);
    EXPECT_EQ(frame->left.channels(), 1);
    last_time = frame->time_s;
  }
}

TEST_F(RecordingFolder, MissingFolderIsNamed) { EXPECT_THAT(open_error(), HasSubstr("recording folder not found")); }

TEST_F(RecordingFolder, MalformedJsonNamesTheFile) {
  std::filesystem::create_directories(folder_);
  std::ofstream(folder_ / "recording.json") << "{\"version\": 1, \"fps\": ";
  EXPECT_THAT(open_error(), HasSubstr("recording.json: not valid JSON"));
}

TEST_F(RecordingFolder, WrongFieldTypeAndRangeAreNamed) {
  write_recording(2, false);
  std::ofstream(folder_ / "recording.json")
      << R"({"version":1,"fps":"thirty","width":64,"height":48,"layout":"side-by-side","video":"stereo.avi"})";
  EXPECT_THAT(open_error(), HasSubstr("field \"fps\" has the wrong type"));
  std::ofstream(folder_ / "recording.json")
      << R"({"version":1,"fps":-3,"width":64,"height":48,"layout":"side-by-side","video":"stereo.avi"})";
  EXPECT_THAT(open_error(), HasSubstr("fps must be in (0, 1000]"));
  std::ofstream(folder_ / "recording.json")
      << R"({"version":1,"fps":30,"width":64,"height":48,"layout":"top-bottom","video":"stereo.avi"})";
  EXPECT_THAT(open_error(), HasSubstr("layout must be \"side-by-side\""));
  std::ofstream(folder_ / "recording.json")
      << R"({"version":1,"fps":30,"width":64,"height":48,"layout":"side-by-side","video":"../x.avi"})";
  EXPECT_THAT(open_error(), HasSubstr("video must name a file inside the recording folder"));
}

TEST_F(RecordingFolder, SizeDisagreeingWithTheVideoIsReported) {
  write_recording(2, false);
  std::ofstream(folder_ / "recording.json")
      << R"({"version":1,"fps":30,"width":80,"height":48,"layout":"side-by-side","video":"stereo.avi"})";
  EXPECT_THAT(open_error(), HasSubstr("frames are 128x48 but recording.json says two eyes of 80x48"));
}

TEST_F(RecordingFolder, CorruptVideoIsAnInputError) {
  write_recording(2, false);
  std::ofstream(folder_ / "stereo.avi", std::ios::trunc) << "not a video at all";
  EXPECT_THAT(open_error(), HasSubstr("stereo.avi"));
}

TEST_F(RecordingFolder, BadTimestampsNameTheLine) {
  write_recording(3, true);
  std::ofstream(folder_ / "timestamps.csv") << "frame,time_s\n0,0.0\n1,0.5\n2,0.1\n";
  EXPECT_THAT(open_error(), HasSubstr("timestamps.csv:4: time_s must not decrease"));
}

}  // namespace
}  // namespace smc::capture
