// What the live pipeline runs on each frame, behind an interface so the threading of LivePipeline can be tested
// with a hand-made processor: process a stereo frame into its FrameResults, then hand out copies of the images
// that the watched preview channels are drawn from. frame_pipeline_factory() adapts FramePipeline (the report's
// whole per-frame pipeline). Thread-safety: a processor is used by one thread (the processing worker).
#pragma once

#include <bitset>
#include <functional>
#include <memory>
#include <vector>

#include "core/frame.h"
#include "core/result.h"
#include "pipeline/config.h"
#include "preview/channel.h"
#include "preview/render.h"
#include "stereo/calibration.h"

namespace smc::pipeline {

using ChannelSet = std::bitset<preview::kChannelCount>;

class FrameProcessor {
 public:
  virtual ~FrameProcessor() = default;
  FrameProcessor() = default;
  FrameProcessor(const FrameProcessor&) = delete;
  FrameProcessor& operator=(const FrameProcessor&) = delete;

  // The results the frame completes, in frame order (FramePipeline::process: the first frame after a reset is
  // returned with the second).
  virtual std::vector<core::FrameResult> process(const core::StereoFrame& frame) = 0;
  // Forgets what earlier frames taught (frame differencing, tracks): a looping recording starts again.
  virtual void reset() {}
  // Called before process() with the preview channels that will be taken from that frame, so that work only a
  // preview needs (the full-frame disparity) is done on those frames only.
  virtual void prepare(ChannelSet /*previews_due*/) {}
  // Deep copies of the last frame's images that the wanted channels need (others left empty), so the preview
  // thread may draw them while the next frame is processed.
  virtual preview::PreviewSources preview_sources(ChannelSet wanted) const = 0;
};

// Builds a processor for a configuration (the live pipeline rebuilds it when a config patch arrives).
using ProcessorFactory = std::function<std::unique_ptr<FrameProcessor>(const Config&)>;

// FramePipeline on frames of this calibration. Throws core::InputError for an invalid config.
ProcessorFactory frame_pipeline_factory(const stereo::StereoCalibration& calibration);

}  // namespace smc::pipeline
