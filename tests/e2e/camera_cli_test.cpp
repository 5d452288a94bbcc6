// Issue 5 on the command line: `record` copies a recording's JPEG packets untouched with exact timestamps, so
// `process` on the copy gives the original's CSV byte for byte; `calibrate` on the opencv-doc chessboard pairs
// meets the issue's bounds and refuses bad input with exit 2 naming the flag; `devices` exits 0 with or without
// cameras; camera sources need --calibration. Runs the real binary.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "capture/recording_format.h"
#include "capture/recording_source.h"
#include "e2e/run_command.h"

namespace smc::e2e {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

const std::string kDocData = "/usr/share/doc/opencv-doc/examples/data";

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::vector<unsigned char>> packets_of(const std::filesystem::path& folder) {
  capture::RecordingSource source(folder);
  std::vector<std::vector<unsigned char>> packets;
  std::vector<unsigned char> packet;
  std::int64_t index = 0;
  double time_s = 0;
  while (source.next_packet(packet, index, time_s)) packets.push_back(packet);
  return packets;
}

class RecordRoundTrip : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new TempFolder("smc_record_e2e");
    const CommandResult synth = run_stereomocap({"synth", "--scenario", "walk-left-right", "--seed", "4", "--frames",
                                                 "75", "--out", (folder_->path() / "original").string()});
    ASSERT_EQ(synth.exit_code, 0) << synth.err;
  }
  static void TearDownTestSuite() {
    delete folder_;
    folder_ = nullptr;
  }
  static std::filesystem::path path(const std::string& name) { return folder_->path() / name; }
  static TempFolder* folder_;
};
TempFolder* RecordRoundTrip::folder_ = nullptr;

TEST_F(RecordRoundTrip, ProcessingTheCopyGivesTheOriginalsCsv) {
  const CommandResult record =
      run_stereomocap({"record", "--source", "recording:" + path("original").string(), "--out", path("copy").string()});
  ASSERT_EQ(record.exit_code, 0) << record.err;
  EXPECT_THAT(record.out, HasSubstr("recorded 75 of 75 frames"));

  std::ifstream metadata(path("copy") / "recording.json");
  const json info = json::parse(metadata);
  EXPECT_EQ(info["frames"], 75);
  EXPECT_EQ(info["frames_dropped"], 0);
  EXPECT_EQ(info["raw"], true);
  EXPECT_EQ(packets_of(path("copy")), packets_of(path("original"))) << "JPEG packets pass through untouched";
  EXPECT_EQ(read_file(path("copy") / "calibration.yml"), read_file(path("original") / "calibration.yml"));

  ASSERT_EQ(run_stereomocap({"process", path("original").string(), "--csv", path("original.csv").string()}).exit_code,
            0);
  ASSERT_EQ(run_stereomocap({"process", path("copy").string(), "--csv", path("copy.csv").string()}).exit_code, 0);
  const std::string original = read_file(path("original.csv")), copy = read_file(path("copy.csv"));
  EXPECT_GT(std::count(original.begin(), original.end(), '\n'), 60);
  EXPECT_EQ(copy, original) << "the replay is deterministic";
}

TEST_F(RecordRoundTrip, SecondsLimitsTheRecordingAndTimesRoundTripExactly) {
  const CommandResult record = run_stereomocap({"record", "--source", "recording:" + path("original").string(), "--out",
                                                path("short").string(), "--seconds", "1"});
  ASSERT_EQ(record.exit_code, 0) << record.err;
  const std::vector<double> times = capture::load_timestamps(path("short"));
  ASSERT_EQ(times.size(), 30u) << "one second at 30 frames/s";
  for (std::size_t i = 0; i < times.size(); ++i) EXPECT_EQ(times[i], static_cast<double>(i) / 30.0) << i;
}

TEST_F(RecordRoundTrip, BadArgumentsExitTwoNamingThem) {
  const CommandResult existing = run_stereomocap(
      {"record", "--source", "recording:" + path("original").string(), "--out", path("original").string()});
  EXPECT_EQ(existing.exit_code, 2);
  EXPECT_THAT(existing.err, HasSubstr("already holds a recording"));
  const CommandResult seconds = run_stereomocap(
      {"record", "--source", "recording:" + path("original").string(), "--out", path("x").string(), "--seconds", "-1"});
  EXPECT_EQ(seconds.exit_code, 2);
  EXPECT_THAT(seconds.err, HasSubstr("--seconds"));
  const CommandResult size =
      run_stereomocap({"record", "--source", "uvc", "--out", path("y").string(), "--size", "big"});
  EXPECT_EQ(size.exit_code, 2);
  EXPECT_THAT(size.err, HasSubstr("--size must be WxH"));
}

TEST(Calibrate, OpencvDocPairsMeetTheIssueBoundsAsJson) {
  const TempFolder folder("smc_calibrate_e2e");
  const std::filesystem::path out = folder.path() / "calibration.yml";
  const CommandResult result =
      run_stereomocap({"calibrate", "--left", kDocData + "/left[0-9]*.jpg", "--right", kDocData + "/right[0-9]*.jpg",
                       "--board", "9x6", "--square", "0.025", "--out", out.string(), "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json report = json::parse(result.out);
  EXPECT_EQ(report["images_used"], 13);
  EXPECT_LE(report["rms_px"].get<double>(), 0.5);
  EXPECT_LE(report["epipolar_error_px"].get<double>(), 0.3);
  EXPECT_NEAR(report["baseline_m"].get<double>(), 0.083, 0.01);
  // The file is the calibration of DESIGN section 3 that `disparity --calib` and recordings use.
  const CommandResult disparity =
      run_stereomocap({"disparity", kDocData + "/left01.jpg", kDocData + "/right01.jpg", "--calib", out.string(),
                       "--out", (folder.path() / "d.png").string()});
  EXPECT_EQ(disparity.exit_code, 0) << disparity.err;
}

TEST(Calibrate, BadInputExitsTwoNamingTheFlagOrFile) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--left", "/nonexistent/*.jpg", "--right", kDocData + "/right0*.jpg", "--board", "9x6"}, "--left"},
      {{"--left", kDocData + "/left0*.jpg", "--right", kDocData + "/right0*.jpg", "--board", "9by6"}, "--board"},
      {{"--left", kDocData + "/left0*.jpg", "--right", kDocData + "/right1*.jpg", "--board", "9x6"}, "--right matches"},
      {{"--left", kDocData + "/left0*.jpg", "--right", kDocData + "/right0*.jpg", "--board", "7x5"}, "7x5 board"},
  };
  for (const auto& [arguments, message] : cases) {
    std::vector<std::string> command = {"calibrate", "--square", "0.025", "--out", "/tmp/smc_unused.yml"};
    command.insert(command.end(), arguments.begin(), arguments.end());
    const CommandResult result = run_stereomocap(command);
    EXPECT_EQ(result.exit_code, 2) << message << ": " << result.err;
    EXPECT_THAT(result.err, HasSubstr(message));
  }
}

TEST(Devices, ListsOrSaysNoneAndExitsZero) {
  const CommandResult text = run_stereomocap({"devices"});
  EXPECT_EQ(text.exit_code, 0) << text.err;
  const CommandResult as_json = run_stereomocap({"devices", "--json"});
  ASSERT_EQ(as_json.exit_code, 0) << as_json.err;
  const json devices = json::parse(as_json.out);
  if (devices["uvc"].empty()) {
    EXPECT_THAT(text.out, HasSubstr("no UVC cameras attached"));
  } else {
    EXPECT_THAT(text.out, HasSubstr(devices["uvc"][0]["spec"].get<std::string>()));
  }
}

TEST(CameraSources, ServeNeedsACalibrationForACamera) {
  const TempFolder folder("smc_serve_camera_e2e");
  const CommandResult result = run_stereomocap({"serve", "--source", "uvc", "--data", folder.path().string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("--calibration FILE is required with --source uvc"));
}

}  // namespace
}  // namespace smc::e2e
