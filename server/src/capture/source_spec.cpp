#include "capture/source_spec.h"

#include <regex>

#include "capture/recording_source.h"
#include "core/check.h"

namespace smc::capture {
namespace {

constexpr const char* kExpected = "expected recording[:PATH], synthetic:SCENARIO, uvc[:VID:PID] or v4l2:/dev/videoN";

core::InputError spec_error(std::string_view text, const std::string& what) {
  return core::InputError("--source \"" + std::string(text) + "\": " + what);
}

}  // namespace

SourceSpec parse_source_spec(std::string_view text, const std::filesystem::path& default_recording) {
  SourceSpec spec;
  spec.text = std::string(text);
  const std::size_t colon = text.find(':');
  const std::string_view kind = text.substr(0, colon);
  const std::string_view rest = colon == std::string_view::npos ? std::string_view() : text.substr(colon + 1);
  if (kind == "recording") {
    spec.kind = SourceKind::kRecording;
    spec.recording = rest.empty() ? default_recording : std::filesystem::path(rest);
  } else if (kind == "synthetic") {
    spec.kind = SourceKind::kSynthetic;
    if (rest.empty()) throw spec_error(text, "a scenario name is required (synthetic:SCENARIO)");
    spec.scenario = std::string(rest);
  } else if (kind == "uvc") {
    static const std::regex kVidPid("[0-9a-fA-F]{4}:[0-9a-fA-F]{4}");
    spec.kind = SourceKind::kUvc;
    spec.device = std::string(rest);
    if (!rest.empty() && !std::regex_match(spec.device, kVidPid)) {
      throw spec_error(text, "expected uvc or uvc:VID:PID with 4 hex digits each");
    }
  } else if (kind == "v4l2") {
    spec.kind = SourceKind::kV4l2;
    if (rest.empty()) throw spec_error(text, "a device is required (v4l2:/dev/videoN)");
    spec.device = std::string(rest);
  } else {
    throw spec_error(text, "unknown source kind \"" + std::string(kind) + "\"; " + kExpected);
  }
  return spec;
}

void refuse_unsupported(const SourceSpec& spec) {
  if (spec.kind == SourceKind::kUvc || spec.kind == SourceKind::kV4l2) {
    throw spec_error(spec.text,
                     "live cameras (uvc, v4l2) are not supported yet; use recording:PATH or synthetic:SCENARIO");
  }
}

std::unique_ptr<StereoSource> open_recording_source(const SourceSpec& spec) {
  refuse_unsupported(spec);
  if (spec.kind != SourceKind::kRecording) throw spec_error(spec.text, "not a recording");
  // Grey decoding: the pipeline works on grey images, and the previews show the rectified grey left image.
  return std::make_unique<RecordingSource>(spec.recording, RecordingSourceOptions{DecodeMode::kGray, true});
}

}  // namespace smc::capture
