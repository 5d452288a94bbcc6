#include "pipeline/stereo_regions.h"

#include <algorithm>
#include <cmath>

#include "segment/mask_stats.h"

namespace smc::pipeline {
namespace {

// Two rectangles are matched as their bounding box when it is at most this much larger than their union.
constexpr double kMergeSlack = 1.15;

double area(const cv::Rect& r) { return static_cast<double>(r.width) * r.height; }

}  // namespace

StereoRegionPlanner::StereoRegionPlanner(const segment::SegmentOptions& segment_options,
                                         const stereo::StereoOptions& stereo_options)
    : options_(segment_options),
      search_window_(stereo_options.roi_search_window),
      margin_px_(stereo_options.roi_margin_px) {}

void StereoRegionPlanner::reset() {
  remembered_ = cv::Rect();
  frames_since_person_ = 0;
  regions_.clear();
}

cv::Rect StereoRegionPlanner::region_of(const cv::Rect& box, cv::Size image) const {
  const int margin =
      search_window_ ? static_cast<int>(std::lround(options_.search_margin * box.height)) + kExtraMarginPx : margin_px_;
  return grown(box, image, margin);
}

cv::Rect StereoRegionPlanner::grown(const cv::Rect& box, cv::Size image, int margin) {
  return cv::Rect(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin) &
         cv::Rect(0, 0, image.width, image.height);
}

void StereoRegionPlanner::add(const cv::Rect& region) {
  if (region.empty()) return;
  for (cv::Rect& existing : regions_) {
    const cv::Rect box = existing | region;
    if (area(box) <= kMergeSlack * (area(existing) + area(region) - area(existing & region))) {
      existing = box;
      return;
    }
  }
  regions_.push_back(region);
}

const std::vector<cv::Rect>& StereoRegionPlanner::plan(const segment::DoubleFrameDifference& motion, cv::Size image,
                                                       const cv::Rect& floor_due) {
  regions_.clear();
  cv::Rect window;
  if (motion.ready()) {
    const segment::MaskStats stats = segment::mask_stats(motion.motion(), cv::Rect(0, 0, image.width, image.height));
    const double fraction = stats.count / static_cast<double>(image.area());
    // Above max_motion_fraction the segmenter ignores the motion (a global change), so no window is read.
    if (stats.count > 0 && fraction <= options_.max_motion_fraction) window = region_of(stats.bbox, image);
  }
  if (!remembered_.empty()) window |= region_of(remembered_, image);
  if (window.empty()) {
    // Nobody to follow: the whole frame, so that whoever starts moving in the next frame finds this frame's
    // disparity under the motion (the motion seed reads the previous frame's), as with full-frame stereo.
    regions_.emplace_back(0, 0, image.width, image.height);
    return regions_;
  }
  add(window);
  add(floor_due);
  return regions_;
}

void StereoRegionPlanner::observe(const segment::SegmentationResult& segmentation) {
  const auto person = std::find_if(segmentation.people.begin(), segmentation.people.end(),
                                   [](const segment::Silhouette& s) { return s.found; });
  if (person != segmentation.people.end()) {
    remembered_ = person->bbox;
    frames_since_person_ = 0;
  } else if (++frames_since_person_ > options_.memory_frames + 1) {
    remembered_ = cv::Rect();  // the segmenter's memory has expired by now
  }
}

}  // namespace smc::pipeline
