#include "capture/recording_source.h"

#include <opencv2/imgcodecs.hpp>

#include "core/check.h"

namespace smc::capture {

RecordingSource::RecordingSource(const std::filesystem::path& folder, RecordingSourceOptions options)
    : folder_(folder), options_(options), info_(load_recording_info(folder)), timestamps_(load_timestamps(folder)) {
  open_video();
}

void RecordingSource::open_video() {
  const std::filesystem::path video = folder_ / info_.video;
  if (!std::filesystem::exists(video)) throw core::InputError(video.string() + ": video file not found");
  capture_.open(video.string(), cv::CAP_FFMPEG);
  if (!capture_.isOpened()) throw core::InputError(video.string() + ": cannot be opened as a video");
  // Raw packets: each is one JPEG, decoded by us at the depth the pipeline needs.
  capture_.set(cv::CAP_PROP_FORMAT, -1);
  const int width = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH));
  const int height = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT));
  if (width != 2 * info_.eye_size.width || height != info_.eye_size.height) {
    throw core::InputError(video.string() + ": frames are " + std::to_string(width) + "x" + std::to_string(height) +
                           " but recording.json says two eyes of " + std::to_string(info_.eye_size.width) + "x" +
                           std::to_string(info_.eye_size.height) + " side by side");
  }
  next_index_ = 0;
}

SourceInfo RecordingSource::info() const {
  const std::int64_t frames = info_.frames > 0 ? info_.frames : static_cast<std::int64_t>(timestamps_.size());
  return {"recording:" + folder_.string(), info_.fps, info_.eye_size, options_.loop ? 0 : frames};
}

double RecordingSource::time_of(std::int64_t index) const {
  if (index < static_cast<std::int64_t>(timestamps_.size())) return timestamps_[static_cast<std::size_t>(index)];
  return static_cast<double>(index) / info_.fps;
}

void RecordingSource::rewind() { open_video(); }

bool RecordingSource::next_packet(std::vector<unsigned char>& jpeg, std::int64_t& index, double& time_s) {
  if (!capture_.read(packet_) || packet_.empty()) {
    if (!options_.loop || next_index_ == 0) return false;
    frames_in_file_ = next_index_;
    ++loops_;
    rewind();
    if (!capture_.read(packet_) || packet_.empty()) return false;
  }
  SMC_CHECK(packet_.isContinuous(), "raw packet must be contiguous");
  jpeg.assign(packet_.data, packet_.data + packet_.total() * packet_.elemSize());
  const double period_s = frames_in_file_ > 0 ? time_of(frames_in_file_ - 1) + 1.0 / info_.fps : 0.0;
  index = loops_ * frames_in_file_ + next_index_;
  time_s = static_cast<double>(loops_) * period_s + time_of(next_index_);
  ++next_index_;
  return true;
}

core::StereoFrame RecordingSource::decode(const std::vector<unsigned char>& jpeg, std::int64_t index,
                                          double time_s) const {
  const int flags = options_.decode == DecodeMode::kGray ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR;
  const cv::Mat side_by_side = cv::imdecode(jpeg, flags);
  if (side_by_side.empty()) {
    throw core::InputError((folder_ / info_.video).string() + ": frame " + std::to_string(index) +
                           " is not a decodable JPEG");
  }
  if (side_by_side.cols != 2 * info_.eye_size.width || side_by_side.rows != info_.eye_size.height) {
    throw core::InputError((folder_ / info_.video).string() + ": frame " + std::to_string(index) +
                           " has the wrong size");
  }
  const int w = info_.eye_size.width;
  core::StereoFrame frame;
  frame.index = index;
  frame.time_s = time_s;
  frame.left = side_by_side(cv::Rect(0, 0, w, side_by_side.rows));
  frame.right = side_by_side(cv::Rect(w, 0, w, side_by_side.rows));
  return frame;
}

std::optional<core::StereoFrame> RecordingSource::next() {
  std::int64_t index = 0;
  double time_s = 0.0;
  if (!next_packet(jpeg_, index, time_s)) return std::nullopt;
  return decode(jpeg_, index, time_s);
}

}  // namespace smc::capture
