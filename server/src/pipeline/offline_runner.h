// Runs the pipeline over a whole recording as fast as the CPU allows (`process`, `evaluate`, `bench`):
// decoding on its own thread feeding a small blocking queue (no frame is lost), processing on the caller's
// thread in frame order. With threads = 1 everything runs on the caller's thread and OpenCV is kept to one
// thread, for single-core measurements. Thread-safety: each call is independent.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include "pipeline/config.h"
#include "pipeline/frame_pipeline.h"

namespace smc::pipeline {

struct OfflineOptions {
  int threads = 0;                 // 0: all cores; 1: single-threaded
  std::int64_t max_frames = 0;     // 0: the whole recording
  std::size_t queue_capacity = 4;  // decoded frames waiting for processing (threads > 1)
};

struct OfflineStats {
  std::int64_t frames = 0;
  double wall_s = 0.0;
  std::vector<double> latency_ms;  // per frame: decoding started -> the sink returned
  double fps() const { return wall_s > 0 ? static_cast<double>(frames) / wall_s : 0.0; }
};

// Called for every processed frame in order, with the pipeline (for its artifacts and stage times) and the
// time spent decoding that frame.
using FrameSink = std::function<void(const core::FrameResult&, const FramePipeline&, double decode_ms)>;

// Throws core::InputError for a missing or malformed recording or calibration.
OfflineStats process_recording(const std::filesystem::path& recording, const Config& config,
                               const OfflineOptions& options, const FrameSink& sink);

}  // namespace smc::pipeline
