#include "capture/raw_recorder.h"

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <charconv>
#include <fstream>

#include "capture/recording_format.h"
#include "core/check.h"

namespace smc::capture {
namespace {

std::filesystem::path created(const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw core::InputError(folder.string() + ": cannot create folder: " + error.message());
  return folder;
}

// The shortest text that reads back as the same double.
std::string exact(double value) {
  char text[32];
  const auto [end, error] = std::to_chars(text, text + sizeof text, value);
  return error == std::errc() ? std::string(text, end) : std::to_string(value);
}

}  // namespace

RawRecorder::RawRecorder(const std::filesystem::path& folder, RawRecorderOptions options)
    : folder_(created(folder)),
      options_(std::move(options)),
      video_(folder_ / "stereo.avi", {2 * options_.eye_size.width, options_.eye_size.height}, options_.fps) {
  SMC_CHECK(options_.buffer_frames > 0);
  writer_ = std::thread([this] { run_writer(); });
}

RawRecorder::~RawRecorder() {
  try {
    finish();
  } catch (const std::exception& e) {
    spdlog::error("raw recording {}: {}", folder_.string(), e.what());
  }
}

void RawRecorder::add(const core::StereoFrame& frame) {
  {
    const std::lock_guard lock(mutex_);
    if (closing_) return;
    if (buffer_.size() >= options_.buffer_frames) {
      ++counters_.frames_dropped;
      return;
    }
    buffer_.push_back(frame);
  }
  wake_.notify_one();
}

RawRecorderCounters RawRecorder::counters() const {
  const std::lock_guard lock(mutex_);
  return counters_;
}

void RawRecorder::run_writer() {
  while (true) {
    core::StereoFrame frame;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return closing_ || !buffer_.empty(); });
      if (buffer_.empty()) return;
      frame = std::move(buffer_.front());
      buffer_.pop_front();
    }
    try {
      write_one(frame);
    } catch (const std::exception& e) {
      const std::lock_guard lock(mutex_);
      if (error_.empty()) error_ = e.what();
      ++counters_.frames_dropped;
    }
  }
}

void RawRecorder::write_one(const core::StereoFrame& frame) {
  std::span<const unsigned char> jpeg;
  if (frame.jpeg) {
    jpeg = *frame.jpeg;  // passed through untouched
  } else {
    SMC_CHECK(frame.left.size() == options_.eye_size && frame.right.size() == options_.eye_size,
              "eye images " << frame.left.size() << " vs " << options_.eye_size);
    const int w = options_.eye_size.width;
    side_by_side_.create(options_.eye_size.height, 2 * w, frame.left.type());
    frame.left.copyTo(side_by_side_(cv::Rect(0, 0, w, options_.eye_size.height)));
    frame.right.copyTo(side_by_side_(cv::Rect(w, 0, w, options_.eye_size.height)));
    if (!cv::imencode(".jpg", side_by_side_, encoded_, {cv::IMWRITE_JPEG_QUALITY, options_.jpeg_quality})) {
      throw core::InputError("frame " + std::to_string(frame.index) + " cannot be encoded as JPEG");
    }
    jpeg = encoded_;
  }
  if (!video_.write(jpeg)) {
    const std::lock_guard lock(mutex_);
    ++counters_.frames_dropped;
    return;
  }
  if (!first_time_s_) first_time_s_ = frame.time_s;
  times_s_.push_back(frame.time_s - *first_time_s_);
  const std::lock_guard lock(mutex_);
  ++counters_.frames_written;
}

RawRecorderCounters RawRecorder::finish() {
  {
    const std::lock_guard lock(mutex_);
    if (finished_) return counters_;
    finished_ = true;
    closing_ = true;
  }
  wake_.notify_all();
  if (writer_.joinable()) writer_.join();
  video_.finish();
  write_metadata();
  if (!error_.empty()) spdlog::warn("raw recording {}: {}", folder_.string(), error_);
  return counters();
}

void RawRecorder::write_metadata() {
  const RawRecorderCounters counters = this->counters();
  RecordingInfo info;
  info.fps = options_.fps;
  info.eye_size = options_.eye_size;
  info.source = options_.source;
  info.frames = counters.frames_written;
  save_recording_info(info, folder_);
  // The fixed fields, then what a raw recording adds (readers ignore fields they do not know).
  const std::filesystem::path metadata = RecordingPaths{folder_}.metadata();
  nlohmann::json document;
  {
    std::ifstream in(metadata);
    in >> document;
  }
  document["frames_dropped"] = counters.frames_dropped;
  document["raw"] = true;
  std::ofstream(metadata) << document.dump(2) << "\n";

  std::ofstream times(RecordingPaths{folder_}.timestamps());
  times << "frame,time_s\n";
  for (std::size_t i = 0; i < times_s_.size(); ++i) times << i << "," << exact(times_s_[i]) << "\n";
  if (!times) throw core::InputError(RecordingPaths{folder_}.timestamps().string() + ": cannot be written");
  if (!options_.calibration.empty()) {
    std::error_code error;
    std::filesystem::copy_file(options_.calibration, RecordingPaths{folder_}.calibration(),
                               std::filesystem::copy_options::overwrite_existing, error);
    if (error) throw core::InputError(options_.calibration.string() + ": cannot be copied: " + error.message());
  }
}

}  // namespace smc::capture
