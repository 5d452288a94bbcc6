#include "app/live_source.h"

#include <regex>

#include "app/cli_support.h"
#include "capture/recording_format.h"
#include "capture/recording_source.h"
#include "core/check.h"
#include "synth/synth.h"

namespace smc::app {
namespace {

void check_size(const stereo::StereoCalibration& calibration, cv::Size eye, const std::string& where) {
  if (eye != calibration.image_size) {
    throw core::InputError(where + ": image_size " + std::to_string(calibration.image_size.width) + "x" +
                           std::to_string(calibration.image_size.height) + " does not match the source's " +
                           std::to_string(eye.width) + "x" + std::to_string(eye.height));
  }
}

}  // namespace

cv::Size parse_size_flag(const std::string& text, const std::string& flag) {
  static const std::regex kSize(R"((\d{1,5})x(\d{1,5}))");
  std::smatch match;
  if (!std::regex_match(text, match, kSize)) throw core::InputError(flag + " must be WxH, got \"" + text + "\"");
  return {std::stoi(match[1]), std::stoi(match[2])};
}

void add_camera_flags(CLI::App& command, CameraFlags& flags, bool with_calibration) {
  command.add_option("--size", flags.size, "Camera: size of one eye, WxH (a side-by-side camera sends 2W x H)")
      ->capture_default_str();
  command.add_option("--fps", flags.fps, "Camera: frame rate to ask for")->capture_default_str();
  command.add_option("--format", flags.format, "Camera (uvc): mjpeg or yuyv (default: mjpeg when offered)")
      ->check(CLI::IsMember({"mjpeg", "yuyv"}));
  if (with_calibration) {
    command.add_option("--calibration", flags.calibration, "Camera: calibration.yml (made by `stereomocap calibrate`)")
        ->check(CLI::ExistingFile);
  }
}

CaptureSource open_capture_source(const std::string& spec_text, const CameraFlags& flags, const OpenOptions& options) {
  const capture::SourceSpec spec = capture::parse_source_spec(spec_text, bundled_recording());
  CaptureSource opened;
  if (spec.kind == capture::SourceKind::kSynthetic) {
    synth::SynthOptions synth_options;
    synth_options.scenario = spec.scenario;
    auto synthetic = std::make_unique<synth::SyntheticSource>(synth_options, options.loop);
    opened.calibration = synthetic->calibration();
    opened.loop_frames = synthetic->frame_count();
    opened.source = std::move(synthetic);
    return opened;
  }
  if (spec.kind == capture::SourceKind::kRecording) {
    const capture::RecordingPaths paths{spec.recording};
    const capture::DecodeMode decode =
        options.color == capture::ColorMode::kGray ? capture::DecodeMode::kGray : capture::DecodeMode::kColor;
    opened.source = std::make_unique<capture::RecordingSource>(
        spec.recording, capture::RecordingSourceOptions{.decode = decode, .loop = options.loop, .decode_size = {}});
    opened.calibration_file = paths.calibration();
    opened.calibration = stereo::load_calibration(paths.calibration());
    check_size(*opened.calibration, opened.source->info().eye_size, paths.calibration().string());
    opened.loop_frames = capture::load_recording_info(spec.recording).frames;
    return opened;
  }
  capture::CameraSettings settings;
  settings.eye_size = parse_size_flag(flags.size, "--size");
  settings.fps = flags.fps;
  if (!flags.format.empty()) settings.format = capture::parse_pixel_format(flags.format);
  settings.color = options.color;
  if (flags.calibration) {
    opened.calibration_file = *flags.calibration;
    opened.calibration = stereo::load_calibration(*flags.calibration);
    check_size(*opened.calibration, settings.eye_size, flags.calibration->string());
  } else if (options.need_calibration) {
    throw core::InputError("--calibration FILE is required with --source " + spec.text +
                           " (make one with `stereomocap calibrate`)");
  }
  opened.health = std::make_shared<capture::SourceHealth>();
  opened.source = capture::open_camera_source(spec, settings, opened.health);
  opened.live = true;
  return opened;
}

}  // namespace smc::app
