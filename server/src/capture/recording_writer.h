// Writes the pixels and metadata of a recording folder (DESIGN section 3): stereo.avi as side-by-side MJPEG
// through OpenCV's FFmpeg writer (deterministic: the same frames give the same bytes; OpenCV's own MJPEG
// encoder is not used because libjpeg finds about 3 % of its frames truncated, OpenCV issue 24171),
// recording.json, and timestamps.csv when the times are not uniform. Calibration and ground truth are
// written by their owners (stereo/, synth/). RAII: the destructor finishes the files.
// Thread-safety: not thread-safe.
#pragma once

#include <opencv2/videoio.hpp>

#include <filesystem>
#include <vector>

#include "capture/recording_format.h"
#include "core/frame.h"

namespace smc::capture {

struct RecordingWriterOptions {
  double fps = 30.0;
  cv::Size eye_size;
  std::string source;  // recorded in recording.json
};

class RecordingWriter {
 public:
  // Creates the folder if needed; throws core::InputError when it cannot be written.
  RecordingWriter(const std::filesystem::path& folder, RecordingWriterOptions options);
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  // Appends one stereo frame (BGR, both eyes of eye_size).
  void write(const core::StereoFrame& frame);
  // Flushes the video and writes recording.json (and timestamps.csv); idempotent.
  void finish();
  std::int64_t frames_written() const { return static_cast<std::int64_t>(times_s_.size()); }

 private:
  std::filesystem::path folder_;
  RecordingWriterOptions options_;
  cv::VideoWriter video_;
  cv::Mat side_by_side_;
  std::vector<double> times_s_;
  bool finished_ = false;
};

}  // namespace smc::capture
