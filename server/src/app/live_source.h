// Opening the --source SPEC of the verbs that capture (serve, record, calibrate --source): recordings,
// the synthetic renderer and live cameras (uvc, uvc-pair, v4l2, with --size, --fps, --format), with the
// calibration that goes with each: a recording's own calibration.yml, the renderer's rig, or for a camera
// --calibration FILE. Errors are core::InputError naming the flag or file. Thread-safety: stateless.
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "capture/source_health.h"
#include "capture/source_spec.h"
#include "capture/stereo_source.h"
#include "stereo/calibration.h"

namespace smc::app {

struct CameraFlags {
  std::string size = "640x480";  // one eye
  double fps = 30.0;
  std::string format;  // "", "mjpeg" or "yuyv"
  std::optional<std::filesystem::path> calibration;
};

// Adds --size, --fps, --format (and --calibration when with_calibration) to a verb.
void add_camera_flags(CLI::App& command, CameraFlags& flags, bool with_calibration);

struct CaptureSource {
  std::unique_ptr<capture::StereoSource> source;
  std::shared_ptr<capture::SourceHealth> health;          // live cameras only
  std::optional<std::filesystem::path> calibration_file;  // to copy into a recording
  std::optional<stereo::StereoCalibration> calibration;   // loaded, checked against the eye size
  bool live = false;                                      // a camera: not paced, unbounded
  std::int64_t loop_frames = 0;                           // frames per pass of a looping source
};

struct OpenOptions {
  bool loop = false;              // recordings and synthetic scenes repeat
  bool need_calibration = false;  // refuse a camera without --calibration
  capture::ColorMode color = capture::ColorMode::kGray;
};

CaptureSource open_capture_source(const std::string& spec_text, const CameraFlags& flags, const OpenOptions& options);

// "WxH"; throws core::InputError naming flag.
cv::Size parse_size_flag(const std::string& text, const std::string& flag);

}  // namespace smc::app
