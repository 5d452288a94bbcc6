// The report's whole per-frame pipeline wired in order (DESIGN section 6): rectification, SAD stereo,
// segmentation, model generation, movement direction and performance measurements. Stateful across frames
// (frame differencing, tracks) but knows nothing of threads or sockets; the caller decides where it runs.
// Thread-safety: not thread-safe; one instance per processing thread.
#pragma once

#include <chrono>
#include <memory>

#include "core/frame.h"
#include "core/result.h"
#include "metrics/metrics_tracker.h"
#include "pipeline/config.h"
#include "pose/direction_classifier.h"
#include "pose/pose_estimator.h"
#include "segment/segmenter.h"
#include "stereo/calibration.h"
#include "stereo/matcher.h"
#include "stereo/rectification.h"

namespace smc::pipeline {

// Milliseconds spent in each stage for one frame.
struct StageTimes {
  double grey_ms = 0;  // colour to grey conversion (0 when the source decoded grey)
  double rectify_ms = 0;
  double stereo_ms = 0;
  double segment_ms = 0;
  double pose_ms = 0;
  double metrics_ms = 0;
  double total_ms() const { return grey_ms + rectify_ms + stereo_ms + segment_ms + pose_ms + metrics_ms; }
};

// The intermediate images of the last frame, for previews and debugging. Valid until the next process().
struct FrameArtifacts {
  cv::Mat left_grey, right_grey;  // rectified
  cv::Mat disparity16;            // CV_16S fixed point
  const segment::SegmentationResult* segmentation = nullptr;
};

class FramePipeline {
 public:
  // Throws core::InputError when the configuration is invalid or the frames do not match the calibration.
  FramePipeline(const Config& config, const stereo::StereoCalibration& calibration);

  core::FrameResult process(const core::StereoFrame& frame);
  void reset();

  const StageTimes& last_times() const { return times_; }
  const FrameArtifacts& artifacts() const { return artifacts_; }
  const stereo::RectifiedGeometry& geometry() const { return rectifier_.geometry(); }
  const Config& config() const { return config_; }

 private:
  void to_grey(const cv::Mat& image, cv::Mat& grey) const;
  core::PersonResult process_person(const segment::Silhouette& person, double time_s,
                                    core::DepthLookupStats& depth_stats);

  Config config_;
  stereo::Rectifier rectifier_;
  stereo::Matcher matcher_;
  segment::Segmenter segmenter_;
  pose::PoseEstimator pose_;
  pose::DirectionClassifier direction_;
  metrics::MetricsTracker metrics_;
  cv::Mat left_input_grey_, right_input_grey_;
  FrameArtifacts artifacts_;
  StageTimes times_;
};

}  // namespace smc::pipeline
