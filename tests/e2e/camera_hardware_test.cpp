// Issue 5 with a real camera (CTest label `hardware`): skipped where `stereomocap devices` lists no UVC camera.
// Records two seconds from the first camera and checks the recording is readable, with increasing timestamps.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "capture/recording_format.h"
#include "e2e/run_command.h"

namespace smc::e2e {
namespace {

TEST(Hardware, RecordsTwoSecondsFromTheFirstUvcCamera) {
  const CommandResult devices = run_stereomocap({"devices", "--json"});
  ASSERT_EQ(devices.exit_code, 0) << devices.err;
  const nlohmann::json list = nlohmann::json::parse(devices.out)["uvc"];
  if (list.empty() || list[0]["modes"].empty()) GTEST_SKIP() << "no UVC camera attached (or its modes unreadable)";
  const nlohmann::json mode = list[0]["modes"][0];
  const std::string eye =
      std::to_string(mode["width"].get<int>() / 2) + "x" + std::to_string(mode["height"].get<int>());
  const TempFolder folder("smc_hardware_record");
  const CommandResult record = run_stereomocap({"record", "--source", list[0]["spec"].get<std::string>(), "--size", eye,
                                                "--format", mode["format"] == "mjpeg" ? "mjpeg" : "yuyv", "--out",
                                                (folder.path() / "r").string(), "--seconds", "2"});
  ASSERT_EQ(record.exit_code, 0) << record.err;
  const std::vector<double> times = capture::load_timestamps(folder.path() / "r");
  ASSERT_GT(times.size(), 5u);
  for (std::size_t i = 1; i < times.size(); ++i) EXPECT_GE(times[i], times[i - 1]);
}

}  // namespace
}  // namespace smc::e2e
