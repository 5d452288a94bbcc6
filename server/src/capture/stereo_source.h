// The interface every source of stereo frames implements: a recording player, the synthetic renderer, a
// live UVC or V4L2 camera (DESIGN section 6), so that the pipeline cannot tell live from recorded data.
// Thread-safety: a source is used by one thread at a time (the capture thread), except interrupt().
#pragma once

#include <opencv2/core.hpp>

#include <optional>
#include <string>

#include "core/frame.h"

namespace smc::capture {

struct SourceInfo {
  std::string description;       // "recording:/path", "synthetic:walk-left-right", ...
  double fps = 30.0;             // native frame rate
  cv::Size eye_size;             // size of one eye's image
  std::int64_t frame_count = 0;  // 0 when unbounded (live)
};

class StereoSource {
 public:
  virtual ~StereoSource() = default;
  StereoSource() = default;
  StereoSource(const StereoSource&) = delete;
  StereoSource& operator=(const StereoSource&) = delete;

  virtual SourceInfo info() const = 0;
  // The next frame, or nullopt at the end of a bounded source. Throws core::InputError on corrupt data.
  virtual std::optional<core::StereoFrame> next() = 0;
  // Makes a next() that waits for a live camera return nullopt soon, and every later call too (shutdown).
  // Safe to call from any thread; sources that never wait need not override it.
  virtual void interrupt() {}
};

}  // namespace smc::capture
