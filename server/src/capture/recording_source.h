// Plays a recording folder (DESIGN section 3) as a StereoSource: reads the side-by-side MJPEG AVI packet by
// packet through OpenCV's FFmpeg backend and decodes each JPEG with TurboJPEG (grey when the pipeline only needs
// grey, which skips chroma work; at 1/2, 1/4 or 1/8 scale in the DCT when that gives the processing size the
// caller asked for, issue 7), splitting it into left and right. Decoded images come from a small pool of
// buffers that are reused once every frame handed out from them has been released, so that steady-state
// playback does not allocate. Timestamps come from timestamps.csv when
// present, else frame / fps. Optionally loops (the server's default source). Thread-safety: not thread-safe.
#pragma once

#include <opencv2/videoio.hpp>

#include <filesystem>
#include <vector>

#include "capture/recording_format.h"
#include "capture/stereo_source.h"

namespace smc::capture {

enum class DecodeMode { kColor, kGray };

struct RecordingSourceOptions {
  DecodeMode decode = DecodeMode::kColor;
  bool loop = false;  // start again at the end; time keeps increasing across loops
  // The size one eye is wanted at (0 x 0: as recorded). Honoured when a JPEG scaling factor gives it exactly;
  // otherwise frames come at the recorded size and the caller resamples them.
  cv::Size decode_size;
};

class RecordingSource final : public StereoSource {
 public:
  // Opens and checks the recording; throws core::InputError naming the file and what is wrong.
  explicit RecordingSource(const std::filesystem::path& folder, RecordingSourceOptions options = {});

  SourceInfo info() const override;
  std::optional<core::StereoFrame> next() override;

  const RecordingInfo& recording() const { return info_; }
  const std::filesystem::path& folder() const { return folder_; }
  // Reads the next packet's JPEG bytes without decoding (for benchmarks and copying); false at the end.
  bool next_packet(std::vector<unsigned char>& jpeg, std::int64_t& index, double& time_s);
  // Decodes one packet and splits it into the two eyes.
  core::StereoFrame decode(const std::vector<unsigned char>& jpeg, std::int64_t index, double time_s);
  // The size of one eye as next() delivers it.
  cv::Size output_eye_size() const { return output_eye_size_; }
  void rewind();

 private:
  void open_video();
  double time_of(std::int64_t index) const;
  cv::Mat& free_buffer(cv::Size size, int type);

  struct Decompressor {
    Decompressor();
    ~Decompressor();
    Decompressor(const Decompressor&) = delete;
    Decompressor& operator=(const Decompressor&) = delete;
    void* handle = nullptr;  // tjhandle
  };

  std::filesystem::path folder_;
  RecordingSourceOptions options_;
  RecordingInfo info_;
  std::vector<double> timestamps_;
  cv::VideoCapture capture_;
  cv::Mat packet_;
  std::vector<unsigned char> jpeg_;
  Decompressor decompressor_;
  int scale_denominator_ = 1;  // TurboJPEG scaling 1/scale_denominator_
  cv::Size output_eye_size_;
  std::vector<cv::Mat> pool_;
  std::int64_t next_index_ = 0;      // index within the current pass of the file
  std::int64_t frames_in_file_ = 0;  // known after the first full pass
  std::int64_t loops_ = 0;
};

}  // namespace smc::capture
