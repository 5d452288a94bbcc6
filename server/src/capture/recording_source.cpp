#include "capture/recording_source.h"

#include <algorithm>

#include <turbojpeg.h>

#include "core/check.h"

namespace smc::capture {
namespace {

constexpr std::size_t kPoolSize = 6;  // frames in flight: capture queue, processing, previews

// The scaling denominator (2, 4 or 8) that decodes a frame of `recorded` eye size at `wanted`, else 1.
int scale_denominator(cv::Size recorded, cv::Size wanted) {
  if (wanted.area() <= 0 || wanted == recorded) return 1;
  for (const int denominator : {2, 4, 8}) {
    // TurboJPEG rounds scaled sizes up: TJSCALED(dimension, 1/denominator).
    const int width = (2 * recorded.width + denominator - 1) / denominator;
    const int height = (recorded.height + denominator - 1) / denominator;
    if (width == 2 * wanted.width && height == wanted.height) return denominator;
  }
  return 1;
}

}  // namespace

RecordingSource::Decompressor::Decompressor() : handle(tjInitDecompress()) {
  SMC_CHECK(handle != nullptr, "TurboJPEG: " << tjGetErrorStr2(nullptr));
}

RecordingSource::Decompressor::~Decompressor() { tjDestroy(handle); }

RecordingSource::RecordingSource(const std::filesystem::path& folder, RecordingSourceOptions options)
    : folder_(folder), options_(options), info_(load_recording_info(folder)), timestamps_(load_timestamps(folder)) {
  open_video();
  scale_denominator_ = scale_denominator(info_.eye_size, options_.decode_size);
  output_eye_size_ = scale_denominator_ == 1 ? info_.eye_size : options_.decode_size;
}

cv::Mat& RecordingSource::free_buffer(cv::Size size, int type) {
  // A buffer is free when only the pool refers to it (every frame cut from it has been released).
  for (cv::Mat& buffer : pool_) {
    if (buffer.u != nullptr && buffer.u->refcount == 1 && buffer.size() == size && buffer.type() == type) return buffer;
  }
  if (pool_.size() < kPoolSize) return pool_.emplace_back(size, type);
  for (cv::Mat& buffer : pool_) {
    if (buffer.u == nullptr || buffer.u->refcount == 1) {
      buffer.create(size, type);
      return buffer;
    }
  }
  // All held downstream (a consumer keeps frames): a fresh buffer replaces the oldest slot's reference.
  pool_.front() = cv::Mat(size, type);
  std::rotate(pool_.begin(), pool_.begin() + 1, pool_.end());
  return pool_.back();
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

core::StereoFrame RecordingSource::decode(const std::vector<unsigned char>& jpeg, std::int64_t index, double time_s) {
  const auto fail = [&](const std::string& what) {
    return core::InputError((folder_ / info_.video).string() + ": frame " + std::to_string(index) + " " + what);
  };
  int width = 0, height = 0, subsampling = 0, colourspace = 0;
  if (tjDecompressHeader3(decompressor_.handle, jpeg.data(), static_cast<unsigned long>(jpeg.size()), &width, &height,
                          &subsampling, &colourspace) != 0) {
    throw fail("is not a decodable JPEG");
  }
  if (width != 2 * info_.eye_size.width || height != info_.eye_size.height) throw fail("has the wrong size");
  const bool grey = options_.decode == DecodeMode::kGray;
  const cv::Size size(2 * output_eye_size_.width, output_eye_size_.height);
  cv::Mat& side_by_side = free_buffer(size, grey ? CV_8UC1 : CV_8UC3);
  if (tjDecompress2(decompressor_.handle, jpeg.data(), static_cast<unsigned long>(jpeg.size()), side_by_side.data,
                    size.width, static_cast<int>(side_by_side.step), size.height, grey ? TJPF_GRAY : TJPF_BGR,
                    0) != 0 &&  // accurate IDCT and fancy upsampling, as OpenCV's imdecode
      tjGetErrorCode(decompressor_.handle) == TJERR_FATAL) {
    throw fail("is not a decodable JPEG: " + std::string(tjGetErrorStr2(decompressor_.handle)));
  }
  const int w = output_eye_size_.width;
  core::StereoFrame frame;
  frame.index = index;
  frame.time_s = time_s;
  frame.left = side_by_side(cv::Rect(0, 0, w, size.height));
  frame.right = side_by_side(cv::Rect(w, 0, w, size.height));
  // The packet as read, for raw recorders: a replay then decodes exactly these bytes (issue 5).
  frame.jpeg = std::make_shared<const std::vector<unsigned char>>(jpeg);
  return frame;
}

std::optional<core::StereoFrame> RecordingSource::next() {
  std::int64_t index = 0;
  double time_s = 0.0;
  if (!next_packet(jpeg_, index, time_s)) return std::nullopt;
  return decode(jpeg_, index, time_s);
}

}  // namespace smc::capture
