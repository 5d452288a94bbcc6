// The command line as a user drives it: errors exit 2 naming the input; synth -> process -> evaluate works
// end to end on a short scenario; disparity and bench produce what they promise.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <fstream>
#include <sstream>

#include "capture/groundtruth.h"
#include "capture/recording_format.h"
#include "e2e/run_command.h"

namespace smc::e2e {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(CommandLine, HelpExitsZeroAndListsTheVerbs) {
  const CommandResult result = run_stereomocap({"--help"});
  EXPECT_EQ(result.exit_code, 0);
  for (const char* verb : {"process", "evaluate", "synth", "disparity", "bench"})
    EXPECT_THAT(result.out, HasSubstr(verb));
}

TEST(CommandLine, UnknownFlagExitsTwoNamingIt) {
  const CommandResult result = run_stereomocap({"process", SMC_BUNDLED_RECORDING, "--frobnicate"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("--frobnicate"));
}

TEST(CommandLine, BadModelValueExitsTwoNamingIt) {
  const CommandResult result = run_stereomocap({"process", SMC_BUNDLED_RECORDING, "--model", "7"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("--model"));
}

TEST(CommandLine, MissingRecordingExitsTwoNamingThePath) {
  const CommandResult result = run_stereomocap({"process", "/nonexistent/recording"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("/nonexistent/recording: recording folder not found"));
}

TEST(CommandLine, MalformedRecordingJsonExitsTwoNamingFileAndField) {
  const TempFolder folder("bad_recording");
  std::ofstream(folder.path() / "recording.json") << R"({"version":1,"fps":-3,"width":320,"height":240})";
  const CommandResult result = run_stereomocap({"process", folder.path().string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("recording.json: fps must be in (0, 1000], got -3"));
}

TEST(CommandLine, BadConfigValueExitsTwoNamingTheField) {
  const TempFolder folder("bad_config");
  const std::filesystem::path config = folder.path() / "config.json";
  std::ofstream(config) << R"({"stereo": {"num_disparities": 50}})";
  const CommandResult result = run_stereomocap({"process", SMC_BUNDLED_RECORDING, "--config", config.string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("stereo.num_disparities must be a positive multiple of 16, got 50"));
}

TEST(CommandLine, UnknownScenarioListsTheKnownOnes) {
  const TempFolder folder("bad_scenario");
  const CommandResult result =
      run_stereomocap({"synth", "--scenario", "moonwalk", "--out", (folder.path() / "x").string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("moonwalk"));
  EXPECT_THAT(result.err, HasSubstr("walk-left-right"));
}

TEST(CommandLine, SynthListNamesEveryScenario) {
  const CommandResult result = run_stereomocap({"synth", "--list"});
  EXPECT_EQ(result.exit_code, 0);
  for (const char* name : {"walk-left-right", "walk-right-left", "walk-toward", "walk-away", "walk-diagonal", "turn",
                           "stand-wave", "clutter"}) {
    EXPECT_THAT(result.out, HasSubstr(name));
  }
}

class ShortWalk : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new TempFolder("short_walk");
    const CommandResult synth = run_stereomocap(
        {"synth", "--scenario", "walk-left-right", "--seed", "5", "--frames", "60", "--out", recording().string()});
    ASSERT_EQ(synth.exit_code, 0) << synth.err;
  }
  static void TearDownTestSuite() {
    delete folder_;
    folder_ = nullptr;
  }
  static std::filesystem::path recording() { return folder_->path() / "walk"; }
  static TempFolder* folder_;
};
TempFolder* ShortWalk::folder_ = nullptr;

TEST_F(ShortWalk, ProcessWritesTheCsvOfDesignSection4AndAJsonSummary) {
  const std::filesystem::path csv = folder_->path() / "frames.csv";
  const std::filesystem::path summary = folder_->path() / "summary.json";
  const CommandResult result =
      run_stereomocap({"process", recording().string(), "--csv", csv.string(), "--json", summary.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::vector<std::string> lines = lines_of(read_file(csv));
  ASSERT_GE(lines.size(), 40u);
  EXPECT_THAT(lines[0], ::testing::StartsWith("frame,time_s,person,model_level,direction,head_u,head_v,head_x,"));
  EXPECT_THAT(lines[0], HasSubstr(",com_x,com_y,com_z,speed_mps,accel_mps2,cyclic_area_px"));
  EXPECT_LE(lines.size() - 1, 60u);
  const json report = json::parse(read_file(summary));
  EXPECT_EQ(report["frames"], 60);
  EXPECT_GT(report["fps_processed"].get<double>(), 0.0);
  EXPECT_GT(report["levels"]["5"].get<int>(), 30);
  // The synthetic walker moves at 1.3 m/s (default); the report's speed over 5 frames must be close.
  EXPECT_NEAR(report["mean_speed_mps"].get<double>(), 1.3, 0.3);
  EXPECT_THAT(lines.back(), HasSubstr("left_to_right"));
}

TEST_F(ShortWalk, EvaluateJsonHasTheReportTableFields) {
  const CommandResult result = run_stereomocap({"evaluate", recording().string(), "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json report = json::parse(result.out);
  EXPECT_EQ(report["frames"], 60);
  for (const char* joint : {"head", "neck", "waist", "hip_any", "foot_any"}) {
    const json& j = report["joints"][joint];
    ASSERT_TRUE(j.contains("mean_px")) << joint;
    for (const char* field : {"mean_px", "min_px", "max_px", "std_px", "mean_mm"}) {
      EXPECT_TRUE(j[field].is_number()) << joint << "." << field;
    }
    EXPECT_LT(j["mean_px"].get<double>(), 15.0) << joint;
  }
  EXPECT_TRUE(report["speed"]["mean_abs_error_mps"].is_number());
}

TEST_F(ShortWalk, EvaluateTableFollowsTable4_1) {
  const CommandResult result = run_stereomocap({"evaluate", recording().string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* row : {"head", "neck", "waist", "Hip 1 *", "Foot 2 *", "Left foot", "Right foot"}) {
    EXPECT_THAT(result.out, HasSubstr(row));
  }
}

TEST_F(ShortWalk, EvaluateWithoutGroundTruthRowsExitsTwoNamingTheFile) {
  const std::filesystem::path copy = folder_->path() / "no_truth";
  std::filesystem::copy(recording(), copy, std::filesystem::copy_options::recursive);
  const std::string header = lines_of(read_file(copy / "groundtruth.csv")).front();
  std::ofstream(copy / "groundtruth.csv", std::ios::trunc) << header << "\n";
  const CommandResult result = run_stereomocap({"evaluate", copy.string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("groundtruth.csv: no ground-truth rows"));
}

TEST_F(ShortWalk, ForcedModelLevelIsRespected) {
  const std::filesystem::path csv = folder_->path() / "level2.csv";
  const CommandResult result =
      run_stereomocap({"process", recording().string(), "--model", "2", "--csv", csv.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::vector<std::string> lines = lines_of(read_file(csv));
  ASSERT_GT(lines.size(), 1u);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::istringstream row(lines[i]);
    std::string cell;
    for (int column = 0; column < 4; ++column) std::getline(row, cell, ',');
    EXPECT_LE(std::stoi(cell), 2) << lines[i];
  }
}

TEST_F(ShortWalk, DisparityOfOneRectifiedPairHasDenseValidPixels) {
  // Take frame 30 of the synthetic recording, split it, and run the stereo stage alone with --calib.
  cv::VideoCapture video((recording() / "stereo.avi").string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(video.isOpened());
  video.set(cv::CAP_PROP_POS_FRAMES, 30);
  cv::Mat frame;
  ASSERT_TRUE(video.read(frame));
  const int w = frame.cols / 2;
  const std::filesystem::path left = folder_->path() / "left.png", right = folder_->path() / "right.png";
  ASSERT_TRUE(cv::imwrite(left.string(), frame(cv::Rect(0, 0, w, frame.rows))));
  ASSERT_TRUE(cv::imwrite(right.string(), frame(cv::Rect(w, 0, w, frame.rows))));
  const std::filesystem::path out = folder_->path() / "disparity.png", view = folder_->path() / "view.png";
  const CommandResult result =
      run_stereomocap({"disparity", left.string(), right.string(), "--calib",
                       (recording() / "calibration.yml").string(), "--out", out.string(), "--view", view.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const cv::Mat disparity = cv::imread(out.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(disparity.type(), CV_16UC1);
  EXPECT_EQ(disparity.size(), cv::Size(w, frame.rows));
  // Textured scene: most pixels away from the left border (no match possible there) have a disparity.
  const cv::Mat inner = disparity(cv::Rect(40, 0, w - 40, frame.rows));
  EXPECT_GT(cv::countNonZero(inner), static_cast<int>(0.8 * static_cast<double>(inner.total())));
  EXPECT_EQ(cv::imread(view.string()).size(), cv::Size(w, frame.rows));
}

TEST_F(ShortWalk, BenchJsonReportsStagesAndFramesPerSecond) {
  const CommandResult result = run_stereomocap({"bench", recording().string(), "--json", "--frames", "30"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json report = json::parse(result.out);
  EXPECT_EQ(report["size"], "320x240");
  EXPECT_EQ(report["frames"], 30);
  EXPECT_GT(report["fps_single"].get<double>(), 0.0);
  EXPECT_GT(report["fps_all"].get<double>(), 0.0);
  for (const char* stage : {"decode", "rectify", "stereo", "segment", "pose", "metrics"}) {
    EXPECT_TRUE(report["stages_ms"][stage].is_number()) << stage;
  }
}

TEST(BundledRecording, IsValidAndProcesses) {
  const capture::RecordingInfo info = capture::load_recording_info(SMC_BUNDLED_RECORDING);
  EXPECT_EQ(info.eye_size, cv::Size(320, 240));
  EXPECT_GE(info.frames, 300) << "at least 10 s at 30 frames/s";
  const CommandResult result = run_stereomocap({"process", SMC_BUNDLED_RECORDING, "--json", "-"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json report = json::parse(result.out);
  EXPECT_EQ(report["frames"].get<std::int64_t>(), info.frames);
  // The tour walks out of view while turning: count the frames where the ground truth sees the waist.
  const std::vector<capture::GroundTruthRow> truth =
      capture::load_groundtruth(std::filesystem::path(SMC_BUNDLED_RECORDING) / "groundtruth.csv");
  const auto in_view = std::count_if(truth.begin(), truth.end(), [](const capture::GroundTruthRow& row) {
    return row[core::Keypoint::kWaist].visible;
  });
  EXPECT_GT(report["frames_with_person"].get<double>(), 0.9 * static_cast<double>(in_view));
}

}  // namespace
}  // namespace smc::e2e
