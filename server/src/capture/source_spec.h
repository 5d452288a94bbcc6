// The --source SPEC of DESIGN section 2: `recording:PATH` (no PATH: the bundled recording), `synthetic:SCENARIO`,
// `uvc[:VID:PID]`, `v4l2:/dev/videoN`. Parsing checks the shape and names the spec in its errors; opening a
// recording is done here, the synthetic renderer is opened by the caller (synth/ depends on capture/), and UVC and
// V4L2 cameras are refused as not supported yet (a later issue). Thread-safety: stateless functions.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "capture/stereo_source.h"

namespace smc::capture {

enum class SourceKind { kRecording, kSynthetic, kUvc, kV4l2 };

struct SourceSpec {
  SourceKind kind = SourceKind::kRecording;
  std::string text;                 // as given, for messages
  std::filesystem::path recording;  // kRecording
  std::string scenario;             // kSynthetic
  std::string device;               // kUvc ("VID:PID" or empty), kV4l2 (/dev/videoN)
};

// Throws core::InputError naming the spec.
SourceSpec parse_source_spec(std::string_view text, const std::filesystem::path& default_recording);

// A looping real-time player for kRecording; throws core::InputError for UVC and V4L2 (not supported yet) and
// for a missing or malformed recording (naming its file).
std::unique_ptr<StereoSource> open_recording_source(const SourceSpec& spec);

// Throws core::InputError("--source uvc: live cameras are not supported yet ...") for kUvc and kV4l2.
void refuse_unsupported(const SourceSpec& spec);

}  // namespace smc::capture
