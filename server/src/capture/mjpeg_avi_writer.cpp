#include "capture/mjpeg_avi_writer.h"

#include <cmath>

#include "core/check.h"

namespace smc::capture {
namespace {

constexpr std::uint64_t kMaxFileBytes = 1ull << 30;
constexpr std::uint32_t kAvifHasIndex = 0x10;
constexpr std::uint32_t kAviifKeyframe = 0x10;
constexpr std::uint32_t kHeaderBytes = 224;  // RIFF..movi type, fixed below
constexpr std::uint32_t kFpsScale = 1000;

void put32(std::ostream& out, std::uint32_t value) {
  const char bytes[4] = {static_cast<char>(value & 0xff), static_cast<char>((value >> 8) & 0xff),
                         static_cast<char>((value >> 16) & 0xff), static_cast<char>((value >> 24) & 0xff)};
  out.write(bytes, 4);
}
void put16(std::ostream& out, std::uint16_t value) {
  const char bytes[2] = {static_cast<char>(value & 0xff), static_cast<char>((value >> 8) & 0xff)};
  out.write(bytes, 2);
}
void fourcc(std::ostream& out, const char (&code)[5]) { out.write(code, 4); }

}  // namespace

MjpegAviWriter::MjpegAviWriter(const std::filesystem::path& file, cv::Size frame_size, double fps)
    : file_(file), frame_size_(frame_size), fps_(fps), out_(file, std::ios::binary | std::ios::trunc) {
  SMC_CHECK(frame_size.width > 0 && frame_size.height > 0 && fps > 0);
  if (!out_) throw core::InputError(file.string() + ": cannot be written");
  write_headers();  // placeholders for the counts, rewritten by finish()
  movi_start_ = kHeaderBytes - 4;
}

MjpegAviWriter::~MjpegAviWriter() {
  try {
    finish();
  } catch (...) {
    // A destructor must not throw; call finish() to see errors.
  }
}

void MjpegAviWriter::write_headers() {
  const auto frames = static_cast<std::uint32_t>(index_.size());
  const auto rate = static_cast<std::uint32_t>(std::lround(fps_ * kFpsScale));
  const auto width = static_cast<std::uint32_t>(frame_size_.width);
  const auto height = static_cast<std::uint32_t>(frame_size_.height);
  const std::uint64_t end = out_.tellp() < 0 ? 0 : static_cast<std::uint64_t>(out_.tellp());
  std::uint32_t movi_bytes = 4;
  for (const IndexEntry& entry : index_) movi_bytes += 8 + entry.size + (entry.size & 1);
  const std::uint32_t riff_bytes = finished_ ? static_cast<std::uint32_t>(end - 8) : kHeaderBytes - 8 + movi_bytes - 4;
  out_.seekp(0);
  fourcc(out_, "RIFF");
  put32(out_, riff_bytes);
  fourcc(out_, "AVI ");
  fourcc(out_, "LIST");
  put32(out_, 192);  // hdrl: 4 + avih (8 + 56) + strl list (8 + 116)
  fourcc(out_, "hdrl");
  fourcc(out_, "avih");
  put32(out_, 56);
  put32(out_, static_cast<std::uint32_t>(std::lround(1e6 / fps_)));  // microseconds per frame
  put32(out_, static_cast<std::uint32_t>(max_frame_bytes_ * fps_));  // max bytes per second
  put32(out_, 0);                                                    // padding granularity
  put32(out_, kAvifHasIndex);
  put32(out_, frames);
  put32(out_, 0);  // initial frames
  put32(out_, 1);  // streams
  put32(out_, max_frame_bytes_);
  put32(out_, width);
  put32(out_, height);
  for (int i = 0; i < 4; ++i) put32(out_, 0);
  fourcc(out_, "LIST");
  put32(out_, 116);  // strl: 4 + strh (8 + 56) + strf (8 + 40)
  fourcc(out_, "strl");
  fourcc(out_, "strh");
  put32(out_, 56);
  fourcc(out_, "vids");
  fourcc(out_, "MJPG");
  put32(out_, 0);  // flags
  put16(out_, 0);  // priority
  put16(out_, 0);  // language
  put32(out_, 0);  // initial frames
  put32(out_, kFpsScale);
  put32(out_, rate);
  put32(out_, 0);  // start
  put32(out_, frames);
  put32(out_, max_frame_bytes_);
  put32(out_, 0xffffffff);  // quality: default
  put32(out_, 0);           // sample size: varies
  put16(out_, 0);
  put16(out_, 0);
  put16(out_, static_cast<std::uint16_t>(width));
  put16(out_, static_cast<std::uint16_t>(height));
  fourcc(out_, "strf");
  put32(out_, 40);  // BITMAPINFOHEADER
  put32(out_, 40);
  put32(out_, width);
  put32(out_, height);
  put16(out_, 1);   // planes
  put16(out_, 24);  // bits per pixel
  fourcc(out_, "MJPG");
  put32(out_, width * height * 3);
  for (int i = 0; i < 4; ++i) put32(out_, 0);
  fourcc(out_, "LIST");
  put32(out_, movi_bytes);
  fourcc(out_, "movi");
  SMC_CHECK(out_.tellp() == static_cast<std::streamoff>(kHeaderBytes), "AVI header is " << out_.tellp() << " bytes");
  if (end > kHeaderBytes) out_.seekp(static_cast<std::streamoff>(end));
}

bool MjpegAviWriter::write(std::span<const unsigned char> jpeg) {
  SMC_CHECK(!finished_, "write after finish");
  const auto size = static_cast<std::uint32_t>(jpeg.size());
  const auto position = static_cast<std::uint64_t>(out_.tellp());
  if (position + 8 + size + 1 + 16 * (index_.size() + 1) + 8 > kMaxFileBytes) return false;
  fourcc(out_, "00dc");
  put32(out_, size);
  out_.write(reinterpret_cast<const char*>(jpeg.data()), static_cast<std::streamsize>(size));
  if (size & 1) out_.put('\0');
  index_.push_back({static_cast<std::uint32_t>(position - movi_start_), size});
  max_frame_bytes_ = std::max(max_frame_bytes_, size);
  if (!out_) throw core::InputError(file_.string() + ": write failed");
  return true;
}

void MjpegAviWriter::finish() {
  if (finished_) return;
  fourcc(out_, "idx1");
  put32(out_, static_cast<std::uint32_t>(16 * index_.size()));
  for (const IndexEntry& entry : index_) {
    fourcc(out_, "00dc");
    put32(out_, kAviifKeyframe);
    put32(out_, entry.offset);
    put32(out_, entry.size);
  }
  finished_ = true;
  write_headers();
  out_.close();
  if (!out_) throw core::InputError(file_.string() + ": write failed");
}

}  // namespace smc::capture
