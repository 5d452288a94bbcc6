// The --source SPEC grammar of DESIGN section 2, errors naming the spec, and live cameras refused for now.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "capture/source_spec.h"
#include "core/check.h"

namespace smc::capture {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kBundled = "/bundled/sample";

std::string error_of(const std::string& text) {
  try {
    refuse_unsupported(parse_source_spec(text, kBundled));
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SourceSpec, RecordingDefaultsToTheBundledOne) {
  EXPECT_EQ(parse_source_spec("recording", kBundled).recording, kBundled);
  EXPECT_EQ(parse_source_spec("recording:", kBundled).recording, kBundled);
  const SourceSpec spec = parse_source_spec("recording:/data/run1", kBundled);
  EXPECT_EQ(spec.kind, SourceKind::kRecording);
  EXPECT_EQ(spec.recording, "/data/run1");
}

TEST(SourceSpec, SyntheticNeedsAScenario) {
  const SourceSpec spec = parse_source_spec("synthetic:walk-left-right", kBundled);
  EXPECT_EQ(spec.kind, SourceKind::kSynthetic);
  EXPECT_EQ(spec.scenario, "walk-left-right");
  EXPECT_THAT(error_of("synthetic"), HasSubstr("--source \"synthetic\": a scenario name is required"));
}

TEST(SourceSpec, CamerasParseButAreNotSupportedYet) {
  EXPECT_EQ(parse_source_spec("uvc:1e4e:0110", kBundled).device, "1e4e:0110");
  EXPECT_EQ(parse_source_spec("v4l2:/dev/video2", kBundled).device, "/dev/video2");
  EXPECT_THAT(error_of("uvc"), HasSubstr("not supported yet"));
  EXPECT_THAT(error_of("v4l2:/dev/video0"), HasSubstr("--source \"v4l2:/dev/video0\": live cameras"));
  EXPECT_THAT(error_of("uvc:12"), HasSubstr("VID:PID"));
  EXPECT_THAT(error_of("v4l2"), HasSubstr("a device is required"));
}

TEST(SourceSpec, UnknownKindsNameTheSpecAndTheChoices) {
  const std::string message = error_of("camera:0");
  EXPECT_THAT(message, HasSubstr("--source \"camera:0\": unknown source kind \"camera\""));
  EXPECT_THAT(message, HasSubstr("synthetic:SCENARIO"));
}

TEST(SourceSpec, AMissingRecordingNamesItsFolder) {
  try {
    open_recording_source(parse_source_spec("recording:/nonexistent/rec", kBundled));
    FAIL() << "opened a missing recording";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/rec"));
  }
}

}  // namespace
}  // namespace smc::capture
