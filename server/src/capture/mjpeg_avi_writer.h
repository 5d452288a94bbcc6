// Writes already-compressed JPEG frames into an MJPEG AVI (RIFF 'AVI ', one 'vids' stream, 'MJPG', an idx1
// index) without decoding or re-encoding them (issue 5): a raw recording keeps exactly the bytes the camera or
// the recording player delivered, so replaying it decodes the same pixels as the live pipeline did. The file is
// what RecordingSource reads (FFmpeg returns each chunk as one packet). Files over 1 GiB are refused rather
// than written as OpenDML. RAII: the destructor finishes the file. Thread-safety: not thread-safe.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <span>
#include <vector>

namespace smc::capture {

class MjpegAviWriter {
 public:
  // frame_size: of the whole (side-by-side) frame. Throws core::InputError when the file cannot be written.
  MjpegAviWriter(const std::filesystem::path& file, cv::Size frame_size, double fps);
  ~MjpegAviWriter();
  MjpegAviWriter(const MjpegAviWriter&) = delete;
  MjpegAviWriter& operator=(const MjpegAviWriter&) = delete;

  // Appends one JPEG; false (and nothing written) when the file would pass the 1 GiB limit.
  bool write(std::span<const unsigned char> jpeg);
  // Writes the index and the final headers; idempotent. Throws core::InputError on a write error.
  void finish();
  std::int64_t frames() const { return static_cast<std::int64_t>(index_.size()); }

 private:
  struct IndexEntry {
    std::uint32_t offset, size;
  };
  void write_headers();

  std::filesystem::path file_;
  cv::Size frame_size_;
  double fps_;
  std::ofstream out_;
  std::uint32_t movi_start_ = 0;  // file offset of the 'movi' list type
  std::uint32_t max_frame_bytes_ = 0;
  std::vector<IndexEntry> index_;
  bool finished_ = false;
};

}  // namespace smc::capture
