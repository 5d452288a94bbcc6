#include "capture/source_spec.h"

#include <regex>

#include "capture/recording_source.h"
#include "capture/uvc_pair_camera.h"
#include "capture/v4l2_camera.h"
#include "core/check.h"

namespace smc::capture {
namespace {

constexpr const char* kExpected =
    "expected recording[:PATH], synthetic:SCENARIO, uvc[:VID:PID[:SERIAL]], uvc-pair:VID:PID[:SERIAL],VID:PID[:SERIAL] "
    "or v4l2:/dev/videoN";

core::InputError spec_error(std::string_view text, const std::string& what) {
  return core::InputError("--source \"" + std::string(text) + "\": " + what);
}

// "VID:PID" or "VID:PID:SERIAL", 4 hex digits each; nullopt when malformed.
std::optional<UvcSelector> parse_selector(const std::string& text) {
  static const std::regex kSelector("([0-9a-fA-F]{4}):([0-9a-fA-F]{4})(:([^,:]+))?");
  std::smatch match;
  if (!std::regex_match(text, match, kSelector)) return std::nullopt;
  return UvcSelector{std::stoi(match[1].str(), nullptr, 16), std::stoi(match[2].str(), nullptr, 16),
                     match[4].matched ? match[4].str() : std::string()};
}

}  // namespace

SourceSpec parse_source_spec(std::string_view text, const std::filesystem::path& default_recording) {
  SourceSpec spec;
  spec.text = std::string(text);
  const std::size_t colon = text.find(':');
  const std::string_view kind = text.substr(0, colon);
  const std::string_view rest = colon == std::string_view::npos ? std::string_view() : text.substr(colon + 1);
  spec.device = std::string(rest);
  if (kind == "recording") {
    spec.kind = SourceKind::kRecording;
    spec.recording = rest.empty() ? default_recording : std::filesystem::path(rest);
  } else if (kind == "synthetic") {
    spec.kind = SourceKind::kSynthetic;
    if (rest.empty()) throw spec_error(text, "a scenario name is required (synthetic:SCENARIO)");
    spec.scenario = std::string(rest);
  } else if (kind == "uvc") {
    spec.kind = SourceKind::kUvc;
    if (!rest.empty()) {
      const std::optional<UvcSelector> selector = parse_selector(spec.device);
      if (!selector) throw spec_error(text, "expected uvc or uvc:VID:PID[:SERIAL] with 4 hex digits each");
      spec.uvc = *selector;
    }
  } else if (kind == "uvc-pair") {
    spec.kind = SourceKind::kUvcPair;
    const std::size_t comma = spec.device.find(',');
    const std::optional<UvcSelector> left =
        comma == std::string::npos ? std::nullopt : parse_selector(spec.device.substr(0, comma));
    const std::optional<UvcSelector> right =
        comma == std::string::npos ? std::nullopt : parse_selector(spec.device.substr(comma + 1));
    if (!left || !right) {
      throw spec_error(text, "expected uvc-pair:VID:PID[:SERIAL],VID:PID[:SERIAL] (left camera, right camera)");
    }
    if (left->vendor_id == right->vendor_id && left->product_id == right->product_id && left->serial == right->serial) {
      throw spec_error(text, "the two cameras must differ; give their serials (see `stereomocap devices`)");
    }
    spec.uvc = *left;
    spec.uvc_right = *right;
  } else if (kind == "v4l2") {
    spec.kind = SourceKind::kV4l2;
    if (rest.empty()) throw spec_error(text, "a device is required (v4l2:/dev/videoN)");
  } else {
    throw spec_error(text, "unknown source kind \"" + std::string(kind) + "\"; " + kExpected);
  }
  return spec;
}

std::unique_ptr<StereoSource> open_recording_source(const SourceSpec& spec) {
  if (spec.kind != SourceKind::kRecording) throw spec_error(spec.text, "not a recording");
  // Grey decoding: the pipeline works on grey images, and the previews show the rectified grey left image.
  return std::make_unique<RecordingSource>(
      spec.recording, RecordingSourceOptions{.decode = DecodeMode::kGray, .loop = true, .decode_size = {}});
}

PixelFormat parse_pixel_format(std::string_view text) {
  if (text == "mjpeg") return PixelFormat::kMjpeg;
  if (text == "yuyv") return PixelFormat::kYuyv;
  throw core::InputError("--format must be mjpeg or yuyv, got \"" + std::string(text) + "\"");
}

std::unique_ptr<ReconnectingSource> open_camera_source(const SourceSpec& spec, const CameraSettings& settings,
                                                       std::shared_ptr<SourceHealth> health) {
  if (settings.eye_size.width <= 0 || settings.eye_size.height <= 0 || settings.eye_size.width % 2 != 0) {
    throw core::InputError("--size must be a positive even width and a height, got " +
                           std::to_string(settings.eye_size.width) + "x" + std::to_string(settings.eye_size.height));
  }
  if (!(settings.fps > 0 && settings.fps <= 1000)) {
    throw core::InputError("--fps must be in (0, 1000], got " + std::to_string(settings.fps));
  }
  UvcCameraOptions uvc{spec.uvc, settings.eye_size, settings.fps, settings.format, settings.color};
  std::unique_ptr<CameraDevice> device;
  switch (spec.kind) {
    case SourceKind::kUvc:
      device = std::make_unique<UvcCamera>(uvc);
      break;
    case SourceKind::kUvcPair:
      device = std::make_unique<UvcPairCamera>(spec.uvc, spec.uvc_right, uvc);
      break;
    case SourceKind::kV4l2:
      device =
          std::make_unique<V4l2Camera>(V4l2CameraOptions{spec.device, settings.eye_size, settings.fps, settings.color});
      break;
    default:
      throw spec_error(spec.text, "not a camera");
  }
  ReconnectOptions options;
  options.expected = {settings.eye_size, settings.fps};
  return std::make_unique<ReconnectingSource>(std::move(device), options, std::move(health));
}

}  // namespace smc::capture
