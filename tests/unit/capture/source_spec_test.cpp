// The --source SPEC grammar of DESIGN section 2 and errors naming the spec.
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
    parse_source_spec(text, kBundled);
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

TEST(SourceSpec, CamerasParseTheirSelectors) {
  const SourceSpec uvc = parse_source_spec("uvc:1e4e:0110", kBundled);
  EXPECT_EQ(uvc.kind, SourceKind::kUvc);
  EXPECT_EQ(uvc.uvc.vendor_id, 0x1e4e);
  EXPECT_EQ(uvc.uvc.product_id, 0x0110);
  EXPECT_EQ(uvc.uvc.text(), "uvc:1e4e:0110");
  EXPECT_EQ(parse_source_spec("uvc:1e4e:0110:SN42", kBundled).uvc.serial, "SN42");
  EXPECT_EQ(parse_source_spec("uvc", kBundled).uvc.text(), "uvc");
  const SourceSpec pair = parse_source_spec("uvc-pair:046d:0825:A1,046d:0825:B2", kBundled);
  EXPECT_EQ(pair.kind, SourceKind::kUvcPair);
  EXPECT_EQ(pair.uvc.serial, "A1");
  EXPECT_EQ(pair.uvc_right.serial, "B2");
  EXPECT_TRUE(pair.is_camera());
  EXPECT_EQ(parse_source_spec("v4l2:/dev/video2", kBundled).device, "/dev/video2");
  EXPECT_THAT(error_of("uvc:12"), HasSubstr("VID:PID"));
  EXPECT_THAT(error_of("uvc-pair:046d:0825"), HasSubstr("--source \"uvc-pair:046d:0825\": expected uvc-pair:"));
  EXPECT_THAT(error_of("uvc-pair:046d:0825,046d:0825"), HasSubstr("serials"));
  EXPECT_THAT(error_of("v4l2"), HasSubstr("a device is required"));
}

TEST(SourceSpec, CameraSettingsAreCheckedNamingTheFlag) {
  const SourceSpec spec = parse_source_spec("v4l2:/dev/video99", kBundled);
  auto message = [&](CameraSettings settings) {
    try {
      open_camera_source(spec, settings, nullptr);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(message({{641, 480}, 30, std::nullopt, ColorMode::kGray}), HasSubstr("--size"));
  EXPECT_THAT(message({{640, 480}, -1, std::nullopt, ColorMode::kGray}), HasSubstr("--fps"));
  EXPECT_EQ(message({{640, 480}, 30, std::nullopt, ColorMode::kGray}), "") << "an absent camera is not an error";
  EXPECT_EQ(parse_pixel_format("yuyv"), PixelFormat::kYuyv);
  EXPECT_THROW(parse_pixel_format("h264"), core::InputError);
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
