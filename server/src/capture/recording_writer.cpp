#include "capture/recording_writer.h"

#include <cmath>

#include "core/check.h"

namespace smc::capture {

RecordingWriter::RecordingWriter(const std::filesystem::path& folder, RecordingWriterOptions options)
    : folder_(folder), options_(std::move(options)) {
  SMC_CHECK(options_.eye_size.width > 0 && options_.eye_size.height > 0);
  std::error_code error;
  std::filesystem::create_directories(folder_, error);
  if (error) throw core::InputError(folder_.string() + ": cannot create folder: " + error.message());
  const std::filesystem::path video = folder_ / "stereo.avi";
  const cv::Size frame_size(2 * options_.eye_size.width, options_.eye_size.height);
  // FFmpeg's MJPEG encoder is rate controlled by OpenCV at about one bit per pixel (PSNR about 41 dB on the
  // synthetic walker); OpenCV 4.6 exposes no quality setting for it.
  video_.open(video.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), options_.fps, frame_size,
              true);
  if (!video_.isOpened()) throw core::InputError(video.string() + ": cannot be written");
  side_by_side_.create(frame_size, CV_8UC3);
}

RecordingWriter::~RecordingWriter() {
  try {
    finish();
  } catch (...) {
    // A destructor must not throw; finish() is called explicitly by writers that want to see errors.
  }
}

void RecordingWriter::write(const core::StereoFrame& frame) {
  SMC_CHECK(!finished_, "write after finish");
  SMC_CHECK(frame.left.size() == options_.eye_size && frame.right.size() == options_.eye_size,
            "eye images " << frame.left.size() << " " << frame.right.size() << " vs " << options_.eye_size);
  SMC_CHECK(frame.left.type() == CV_8UC3 && frame.right.type() == CV_8UC3, "BGR images expected");
  const int w = options_.eye_size.width;
  frame.left.copyTo(side_by_side_(cv::Rect(0, 0, w, options_.eye_size.height)));
  frame.right.copyTo(side_by_side_(cv::Rect(w, 0, w, options_.eye_size.height)));
  video_.write(side_by_side_);
  times_s_.push_back(frame.time_s);
}

void RecordingWriter::finish() {
  if (finished_) return;
  finished_ = true;
  video_.release();
  RecordingInfo info;
  info.fps = options_.fps;
  info.eye_size = options_.eye_size;
  info.source = options_.source;
  info.frames = frames_written();
  save_recording_info(info, folder_);
  bool uniform = true;
  for (std::size_t i = 0; i < times_s_.size(); ++i) {
    if (std::abs(times_s_[i] - static_cast<double>(i) / options_.fps) > 1e-6) uniform = false;
  }
  if (!uniform) {
    save_timestamps(times_s_, folder_);
  } else {
    std::filesystem::remove(RecordingPaths{folder_}.timestamps());
  }
}

}  // namespace smc::capture
