// Where a frame needs disparity (issue 7, "stereo only where it is needed"): rectangles of the current frame
// that stereo matches, around what the segmentation reads (report 3.2): the box of the motion and the box of the
// remembered person, grown by stereo.roi_margin_px, and the floor's sample rows on the frames where the floor
// plane is refitted. With stereo.roi_search_window the boxes are grown as the segmenter grows its search window
// (search_margin times their height, plus kExtraMarginPx), so that every disparity the segmentation reads is the
// full-frame one and results are identical; the default, tighter regions differ only in disparities far from the
// person inside that window, which the person's silhouette does not reach. The motion is the frame's double
// difference, which the pipeline computes before stereo and the segmenter then reads too. While nobody moves or
// is remembered the plan is the whole frame: the motion
// seed of a person who starts moving reads the previous frame's disparity under the motion. Pose and metrics read
// disparity only under the silhouette, which lies in the search window. Thread-safety: not thread-safe (keeps the
// remembered person).
#pragma once

#include <opencv2/core.hpp>

#include <vector>

#include "segment/frame_difference.h"
#include "segment/segmenter.h"
#include "stereo/stereo_options.h"

namespace smc::pipeline {

class StereoRegionPlanner {
 public:
  StereoRegionPlanner(const segment::SegmentOptions& segment_options, const stereo::StereoOptions& stereo_options);

  // The regions of this frame (of size image) that need disparity; motion: the double difference with this
  // frame pushed; floor_due: the floor rows this frame's segmentation reads (Segmenter::floor_region_due), else
  // empty. Overlapping rectangles are merged when that costs little. Valid until the next call.
  const std::vector<cv::Rect>& plan(const segment::DoubleFrameDifference& motion, cv::Size image,
                                    const cv::Rect& floor_due);
  // Tells the planner what the segmentation found on the frame just planned (the remembered person).
  void observe(const segment::SegmentationResult& segmentation);
  void reset();

  // Beyond the search window (roi_search_window): the next frame's motion seed reads this frame's disparity
  // where the mover is now, which the person found in this window covers; a few pixels more for its edges.
  static constexpr int kExtraMarginPx = 4;

 private:
  static cv::Rect grown(const cv::Rect& box, cv::Size image, int margin);
  cv::Rect region_of(const cv::Rect& box, cv::Size image) const;
  void add(const cv::Rect& region);

  segment::SegmentOptions options_;
  bool search_window_ = false;
  int margin_px_ = 0;
  cv::Rect remembered_;  // the last person's box; empty when the segmenter cannot remember anybody
  int frames_since_person_ = 0;
  std::vector<cv::Rect> regions_;
};

}  // namespace smc::pipeline
