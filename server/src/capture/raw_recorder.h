// Records the raw stereo frames of a live source into a recording folder (DESIGN section 3, 7: "the recorder
// wraps a live source with its own writer thread"): add() only puts the frame in a bounded buffer and never
// blocks capture; a writer thread writes stereo.avi, passing JPEG packets through untouched (StereoFrame::jpeg)
// and encoding other frames as JPEG; when the buffer is full the newest frame is dropped and counted.
// finish() drains the buffer and writes recording.json (with frames_dropped), timestamps.csv with every
// frame's time relative to the first recorded frame at full precision (so a replay reproduces time_s exactly),
// and copies the calibration. Thread-safety: add() from one producer thread, finish() from any thread.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "capture/mjpeg_avi_writer.h"
#include "core/frame.h"

namespace smc::capture {

struct RawRecorderOptions {
  double fps = 30.0;
  cv::Size eye_size;
  std::string source;                 // recorded in recording.json
  std::filesystem::path calibration;  // copied as calibration.yml when set
  std::size_t buffer_frames = 90;     // 3 s at 30 frames/s
  int jpeg_quality = 95;              // for frames that arrive uncompressed
};

struct RawRecorderCounters {
  std::int64_t frames_written = 0;
  std::int64_t frames_dropped = 0;  // buffer full, or the 1 GiB file limit
};

class RawRecorder {
 public:
  // Creates the folder and the video file; throws core::InputError when they cannot be written.
  RawRecorder(const std::filesystem::path& folder, RawRecorderOptions options);
  // Finishes the recording (errors are logged).
  ~RawRecorder();
  RawRecorder(const RawRecorder&) = delete;
  RawRecorder& operator=(const RawRecorder&) = delete;

  // Never blocks on the disk; the frame's pixels must not change afterwards (cv::Mat shares them).
  void add(const core::StereoFrame& frame);
  // Stops accepting frames, writes what is buffered and the metadata; idempotent. Throws core::InputError.
  RawRecorderCounters finish();
  RawRecorderCounters counters() const;
  const std::filesystem::path& folder() const { return folder_; }

 private:
  void run_writer();
  void write_one(const core::StereoFrame& frame);
  void write_metadata();

  const std::filesystem::path folder_;
  const RawRecorderOptions options_;
  MjpegAviWriter video_;  // writer thread only (until joined)
  std::vector<double> times_s_;
  std::optional<double> first_time_s_;
  cv::Mat side_by_side_;
  std::vector<unsigned char> encoded_;
  std::string error_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<core::StereoFrame> buffer_;
  bool closing_ = false, finished_ = false;
  RawRecorderCounters counters_;
  std::thread writer_;
};

}  // namespace smc::capture
