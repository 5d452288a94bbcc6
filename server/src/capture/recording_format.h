// The recording folder of DESIGN section 3 (fixed format): recording.json, the side-by-side MJPEG AVI,
// calibration.yml, and optional timestamps.csv and groundtruth.csv. This header reads and writes the
// metadata; the pixels go through RecordingSource and RecordingWriter. Loading throws core::InputError
// naming the file and the field. Thread-safety: stateless functions.
#pragma once

#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace smc::capture {

inline constexpr int kRecordingFormatVersion = 1;

struct RecordingInfo {
  int version = kRecordingFormatVersion;
  double fps = 30.0;
  cv::Size eye_size;  // one eye; the video frame is 2*width x height
  std::string layout = "side-by-side";
  std::string video = "stereo.avi";
  std::string source;       // free text: what made the recording ("synth walk-left-right seed 1", "uvc ...")
  std::int64_t frames = 0;  // number of stereo frames, 0 when unknown
};

struct RecordingPaths {
  std::filesystem::path folder;
  std::filesystem::path metadata() const { return folder / "recording.json"; }
  std::filesystem::path calibration() const { return folder / "calibration.yml"; }
  std::filesystem::path timestamps() const { return folder / "timestamps.csv"; }
  std::filesystem::path groundtruth() const { return folder / "groundtruth.csv"; }
};

RecordingInfo load_recording_info(const std::filesystem::path& folder);
void save_recording_info(const RecordingInfo& info, const std::filesystem::path& folder);

// timestamps.csv: header "frame,time_s", one row per frame, times non-decreasing. Empty when the file is
// absent (uniform timestamps at fps).
std::vector<double> load_timestamps(const std::filesystem::path& folder);
void save_timestamps(const std::vector<double>& times_s, const std::filesystem::path& folder);

}  // namespace smc::capture
