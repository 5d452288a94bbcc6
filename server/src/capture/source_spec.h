// The --source SPEC of DESIGN section 2: `recording:PATH` (no PATH: the bundled recording), `synthetic:SCENARIO`,
// `uvc[:VID:PID[:SERIAL]]` (one side-by-side UVC stereo camera), `uvc-pair:VID:PID[:SERIAL],VID:PID[:SERIAL]`
// (two UVC cameras, left then right), `v4l2:/dev/videoN` (OpenCV V4L2 fallback). Parsing checks the shape and
// names the spec in its errors; opening a recording and a camera is done here, the synthetic renderer is opened
// by the caller (synth/ depends on capture/). Thread-safety: stateless functions.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "capture/frame_convert.h"
#include "capture/reconnecting_source.h"
#include "capture/stereo_source.h"
#include "capture/uvc_camera.h"

namespace smc::capture {

enum class SourceKind { kRecording, kSynthetic, kUvc, kUvcPair, kV4l2 };

struct SourceSpec {
  SourceKind kind = SourceKind::kRecording;
  std::string text;                 // as given, for messages
  std::filesystem::path recording;  // kRecording
  std::string scenario;             // kSynthetic
  std::string device;               // kUvc ("VID:PID[:SERIAL]" or empty), kUvcPair ("A,B"), kV4l2 (/dev/videoN)
  UvcSelector uvc, uvc_right;       // kUvc (uvc), kUvcPair (uvc left, uvc_right right)

  bool is_camera() const {
    return kind == SourceKind::kUvc || kind == SourceKind::kUvcPair || kind == SourceKind::kV4l2;
  }
};

// Throws core::InputError naming the spec.
SourceSpec parse_source_spec(std::string_view text, const std::filesystem::path& default_recording);

// A looping real-time player for kRecording; throws core::InputError for another kind and for a missing or
// malformed recording (naming its file).
std::unique_ptr<StereoSource> open_recording_source(const SourceSpec& spec);

// How a camera is asked to stream: `--size WxH` (one eye), `--fps`, `--format`.
struct CameraSettings {
  cv::Size eye_size{640, 480};
  double fps = 30.0;
  std::optional<PixelFormat> format;  // UVC only; nullopt: MJPEG when offered, else YUYV
  ColorMode color = ColorMode::kGray;
};

// A reconnecting camera source for kUvc, kUvcPair and kV4l2: it never fails to open; while the camera is absent
// it reports `disconnected` through health and waits for it. Throws core::InputError for other kinds.
std::unique_ptr<ReconnectingSource> open_camera_source(const SourceSpec& spec, const CameraSettings& settings,
                                                       std::shared_ptr<SourceHealth> health);

// "mjpeg" or "yuyv"; throws core::InputError naming --format.
PixelFormat parse_pixel_format(std::string_view text);

}  // namespace smc::capture
