#include "pipeline/offline_runner.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <thread>

#include "capture/recording_source.h"
#include "core/opencv_threads.h"
#include "pipeline/bounded_queue.h"
#include "stereo/calibration.h"

namespace smc::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

struct DecodedFrame {
  core::StereoFrame frame;
  double decode_ms = 0.0;
  Clock::time_point started;
};

double ms_since(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

std::optional<DecodedFrame> decode_next(capture::RecordingSource& source) {
  const auto start = Clock::now();
  std::optional<core::StereoFrame> frame = source.next();
  if (!frame) return std::nullopt;
  return DecodedFrame{std::move(*frame), ms_since(start), start};
}

bool within_limit(std::int64_t frames, const OfflineOptions& options) {
  return options.max_frames <= 0 || frames < options.max_frames;
}

}  // namespace

OfflineStats process_recording(const std::filesystem::path& recording, const Config& config,
                               const OfflineOptions& options, const FrameSink& sink) {
  // The source first: it checks the folder and recording.json, the errors a user meets first.
  // Decoded straight at the processing size when a JPEG scaling factor gives it (else FramePipeline resamples).
  capture::RecordingSource source(recording, {capture::DecodeMode::kGray, false, config.stereo.process_size()});
  const stereo::StereoCalibration calibration =
      stereo::load_calibration(capture::RecordingPaths{recording}.calibration());
  if (source.recording().eye_size != calibration.image_size) {
    throw core::InputError(capture::RecordingPaths{recording}.calibration().string() + ": image_size " +
                           std::to_string(calibration.image_size.width) + "x" +
                           std::to_string(calibration.image_size.height) + " does not match the video's " +
                           std::to_string(source.recording().eye_size.width) + "x" +
                           std::to_string(source.recording().eye_size.height));
  }
  FramePipeline pipeline(config, calibration);
  const int threads = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  const core::OpenCvThreads opencv_threads(threads);  // restored when the run ends, whatever way it ends
  OfflineStats stats;
  const auto start = Clock::now();

  if (threads <= 1) {
    while (within_limit(stats.frames, options)) {
      std::optional<DecodedFrame> decoded = decode_next(source);
      if (!decoded) break;
      for (const core::FrameResult& result : pipeline.process(decoded->frame))
        sink(result, pipeline, decoded->decode_ms);
      stats.latency_ms.push_back(ms_since(decoded->started));
      ++stats.frames;
    }
  } else {
    BoundedQueue<DecodedFrame> queue(std::max<std::size_t>(1, options.queue_capacity), OverflowPolicy::kBlock);
    std::exception_ptr decode_error;
    std::jthread decoder([&] {
      try {
        std::int64_t produced = 0;
        while (within_limit(produced, options)) {
          std::optional<DecodedFrame> decoded = decode_next(source);
          if (!decoded || !queue.push(std::move(*decoded))) break;
          ++produced;
        }
      } catch (...) {
        decode_error = std::current_exception();
      }
      queue.close();
    });
    try {
      while (std::optional<DecodedFrame> decoded = queue.pop()) {
        for (const core::FrameResult& result : pipeline.process(decoded->frame))
          sink(result, pipeline, decoded->decode_ms);
        stats.latency_ms.push_back(ms_since(decoded->started));
        ++stats.frames;
      }
    } catch (...) {
      queue.close();
      throw;
    }
    decoder.join();
    if (decode_error) std::rethrow_exception(decode_error);
  }
  if (const std::optional<core::FrameResult> held = pipeline.flush()) sink(*held, pipeline, 0.0);
  stats.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return stats;
}

}  // namespace smc::pipeline
