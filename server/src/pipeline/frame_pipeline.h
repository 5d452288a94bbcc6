// The report's whole per-frame pipeline wired in order (DESIGN section 6): rectification, SAD stereo,
// segmentation, model generation, movement direction and performance measurements. Stateful across frames
// (frame differencing, tracks) but knows nothing of threads or sockets; the caller decides where it runs.
// Thread-safety: not thread-safe; one instance per processing thread.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <vector>

#include "core/frame.h"
#include "core/result.h"
#include "metrics/metrics_tracker.h"
#include "pipeline/config.h"
#include "pipeline/stereo_regions.h"
#include "pose/direction_classifier.h"
#include "pose/frame_quality.h"
#include "pose/joint_tracker.h"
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
  double regions_ms = 0;         // planning where stereo is needed
  double motion_ms = 0;          // the double frame difference (read by the planner and the segmentation)
  double stereo_fraction = 1.0;  // matched pixels / image pixels (the crops StereoBM ran on)
  double total_ms() const {
    return grey_ms + rectify_ms + motion_ms + regions_ms + stereo_ms + segment_ms + pose_ms + metrics_ms;
  }
};

// The intermediate images of the last frame, for previews and debugging. Valid until the next process().
struct FrameArtifacts {
  cv::Mat left_grey, right_grey;  // rectified
  cv::Mat disparity16;            // CV_16S fixed point; only the stereo regions are valid unless full_disparity
  const segment::SegmentationResult* segmentation = nullptr;
  bool full_disparity = false;  // disparity16 holds the whole frame (the disparity preview is drawn from it)
};

class FramePipeline {
 public:
  // Throws core::InputError when the configuration is invalid or the frames do not match the calibration.
  FramePipeline(const Config& config, const stereo::StereoCalibration& calibration);

  // The results this frame completes, in frame order: usually its own. The double frame difference (report
  // eq. 2.8) shows the first frame's mover only once the second frame arrives, so the first frame after a
  // reset is held: its call returns nothing and the next returns both.
  std::vector<core::FrameResult> process(const core::StereoFrame& frame);
  // The held first frame's result, if any (no next frame came, so nobody was found in it): at the end of a
  // stream, so that every frame has its result.
  std::optional<core::FrameResult> flush();
  // Forgets every earlier frame; a held one is dropped.
  void reset();
  // The next process() matches the whole frame (someone watches the disparity preview), once.
  void request_full_disparity() { full_disparity_requested_ = true; }

  const StageTimes& last_times() const { return times_; }
  const FrameArtifacts& artifacts() const { return artifacts_; }
  // The geometry of the processing size (artifacts are at this size; results are in camera_size() pixels).
  const stereo::RectifiedGeometry& geometry() const { return rectifier_.geometry(); }
  cv::Size camera_size() const { return camera_size_; }
  // The configuration as run: stereo.num_disparities raised to cover stereo.nearest_depth_m at this size.
  const Config& config() const { return config_; }

 private:
  // image itself when grey, else its conversion into buffer.
  static cv::Mat grey_of(const cv::Mat& image, cv::Mat& buffer);
  void match_regions(const cv::Mat& right, const std::vector<cv::Rect>& regions);
  void match_full_frame(const cv::Mat& right);
  // Segmentation onward for the frame whose rectified left image is left_grey and whose disparity is in
  // artifacts_.disparity16; its stage times are added to times_.
  core::FrameResult segment_and_estimate(const cv::Mat& left_grey, std::int64_t index, double time_s, bool regions);
  core::FrameResult empty_result(std::int64_t index, double time_s) const;
  core::PersonResult process_person(const segment::Silhouette& person, const cv::Mat& left_grey, double time_s,
                                    core::DepthLookupStats& depth_stats);

  // The first frame after a reset, waiting for the next frame's motion (process()). Its disparity stays in
  // artifacts_.disparity16 until the next frame's stereo, which runs after it is segmented.
  struct HeldFrame {
    std::int64_t index = 0;
    double time_s = 0;
    cv::Mat left_grey;
  };

  Config config_;
  cv::Size camera_size_;  // the calibration's; results are reported in its rectified pixels
  stereo::Rectifier rectifier_;
  stereo::Matcher matcher_;
  segment::DoubleFrameDifference motion_;  // once per frame, before stereo: the planner and the segmenter read it
  segment::Segmenter segmenter_;
  pose::PoseEstimator pose_;
  pose::DirectionClassifier direction_;
  pose::SideKeepers sides_;     // left/right held over time
  pose::JointTracker tracker_;  // per-joint Kalman filters (report 2.2.1)
  pose::FrameQuality quality_{config_.pose, config_.stereo, rectifier_.geometry()};  // noise-aware level (ch. 6)
  metrics::MetricsTracker metrics_;
  StereoRegionPlanner regions_;
  bool full_disparity_requested_ = false;
  std::optional<HeldFrame> held_;
  std::vector<cv::Rect> written_;     // where disparity16 holds disparities of an earlier frame
  std::vector<short> depth_scratch_;  // lent to each person's DepthLookup: no allocation per joint
  cv::Mat left_input_grey_, right_input_grey_, left_resized_, right_resized_;  // conversion buffers
  FrameArtifacts artifacts_;
  StageTimes times_;
};

}  // namespace smc::pipeline
