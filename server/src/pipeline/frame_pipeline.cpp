#include "pipeline/frame_pipeline.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>

#include "core/check.h"
#include "preview/pixel_scale.h"
#include "stereo/depth_lookup.h"

namespace smc::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

double elapsed_ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

const Config& validated(const Config& config) {
  const std::vector<std::string> errors = config.validate();
  if (!errors.empty()) throw core::InputError(errors.front());
  return config;
}

std::string size_text(cv::Size size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

// The processing size of a configuration for a camera: the camera's when none is set. Throws core::InputError
// when it is larger than the camera's images or changes their aspect by more than a pixel.
cv::Size processing_size(const Config& config, cv::Size camera) {
  const cv::Size wanted = config.stereo.process_size();
  if (wanted.area() == 0) return camera;
  const double exact_height = static_cast<double>(wanted.width) * camera.height / camera.width;
  if (wanted.width > camera.width || wanted.height > camera.height || std::abs(exact_height - wanted.height) > 1.0) {
    throw core::InputError("stereo.process_width x process_height must keep the camera's aspect and not exceed its " +
                           size_text(camera) + ", got " + size_text(wanted));
  }
  return wanted;
}

// The configuration as run on this calibration: the disparity range covering stereo.nearest_depth_m.
Config resolved(const Config& config, const stereo::StereoCalibration& calibration) {
  const stereo::RectifiedGeometry geometry = stereo::scaled_geometry(stereo::compute_rectified_geometry(calibration),
                                                                     processing_size(config, calibration.image_size));
  Config result = config;
  result.stereo = stereo::with_depth_range(config.stereo, geometry.focal_px * geometry.baseline_m);
  return result;
}

void add_stats(core::DepthLookupStats& total, const core::DepthLookupStats& part) {
  total.lookups += part.lookups;
  total.direct += part.direct;
  total.roi_average += part.roi_average;
  total.body_depth += part.body_depth;
  total.failed += part.failed;
  total.body_part += part.body_part;
}

}  // namespace

FramePipeline::FramePipeline(const Config& config, const stereo::StereoCalibration& calibration)
    : config_(resolved(validated(config), calibration)),
      camera_size_(calibration.image_size),
      rectifier_(calibration, processing_size(config_, calibration.image_size)),
      matcher_(config_.stereo),
      motion_(config_.segment.difference_threshold),
      segmenter_(config_.segment, config_.stereo, rectifier_.geometry()),
      pose_(config_.pose),
      direction_(config_.direction),
      tracker_(config_.tracking, rectifier_.geometry()),
      metrics_(config_.metrics),
      regions_(config_.segment, config_.stereo) {}

void FramePipeline::reset() {
  held_.reset();
  motion_.reset();
  segmenter_.reset();
  regions_.reset();
  direction_.reset();
  sides_.reset();
  tracker_.reset();
  quality_.reset();
  metrics_.reset();
}

cv::Mat FramePipeline::grey_of(const cv::Mat& image, cv::Mat& buffer) {
  if (image.channels() == 1) return image;
  cv::cvtColor(image, buffer, cv::COLOR_BGR2GRAY);
  return buffer;
}

std::vector<core::FrameResult> FramePipeline::process(const core::StereoFrame& frame) {
  const cv::Size processed = rectifier_.geometry().image_size;
  const bool camera_sized = frame.left.size() == camera_size_ && frame.right.size() == camera_size_;
  if (!camera_sized && (frame.left.size() != processed || frame.right.size() != processed)) {
    throw core::InputError("frame " + std::to_string(frame.index) + " is " + size_text(frame.left.size()) +
                           " but the calibration is for " + size_text(camera_size_));
  }
  auto start = Clock::now();
  // Headers of the frame's own buffers where possible; none is kept past this call, so a source may reuse them.
  cv::Mat left = grey_of(frame.left, left_input_grey_), right = grey_of(frame.right, right_input_grey_);
  if (left.size() != processed) {  // camera-size frames for a smaller processing size
    cv::resize(left, left_resized_, processed, 0, 0, cv::INTER_AREA);
    cv::resize(right, right_resized_, processed, 0, 0, cv::INTER_AREA);
    left = left_resized_;
    right = right_resized_;
  }
  times_.grey_ms = elapsed_ms(start);

  start = Clock::now();
  rectifier_.rectify_left(left, artifacts_.left_grey);
  times_.rectify_ms = elapsed_ms(start);
  start = Clock::now();
  motion_.push(artifacts_.left_grey);
  times_.motion_ms = elapsed_ms(start);

  const bool regions = config_.stereo.region_of_interest && matcher_.supports_regions() && !full_disparity_requested_;
  times_.segment_ms = 0;
  times_.pose_ms = 0;
  times_.metrics_ms = 0;
  std::vector<core::FrameResult> results;
  if (held_) {
    // This frame's difference shows where the held frame's mover was; its disparity is still in the buffer.
    results.push_back(segment_and_estimate(held_->left_grey, held_->index, held_->time_s, regions));
    held_.reset();
  }

  full_disparity_requested_ = false;
  times_.regions_ms = 0;
  if (regions) {
    start = Clock::now();
    const cv::Size size = artifacts_.left_grey.size();
    const std::vector<cv::Rect>& planned = regions_.plan(motion_, size, segmenter_.floor_region_due(size));
    times_.regions_ms = elapsed_ms(start);
    match_regions(right, planned);
  } else {
    match_full_frame(right);
  }
  if (!motion_.ready()) {
    // With no motion yet nobody can be segmented (the planner matched the whole frame for the next one's seed).
    held_ = HeldFrame{frame.index, frame.time_s, artifacts_.left_grey.clone()};
    artifacts_.segmentation = nullptr;
    return results;
  }
  results.push_back(segment_and_estimate(artifacts_.left_grey, frame.index, frame.time_s, regions));
  return results;
}

std::optional<core::FrameResult> FramePipeline::flush() {
  if (!held_) return std::nullopt;
  const core::FrameResult result = empty_result(held_->index, held_->time_s);
  held_.reset();
  return result;
}

core::FrameResult FramePipeline::empty_result(std::int64_t index, double time_s) const {
  core::FrameResult result;
  result.index = index;
  result.time_s = time_s;
  return result;
}

core::FrameResult FramePipeline::segment_and_estimate(const cv::Mat& left_grey, std::int64_t index, double time_s,
                                                      bool regions) {
  core::FrameResult result = empty_result(index, time_s);
  auto start = Clock::now();
  const segment::SegmentationResult& segmentation = segmenter_.segment(left_grey, motion_, artifacts_.disparity16);
  artifacts_.segmentation = &segmentation;
  if (regions) regions_.observe(segmentation);
  times_.segment_ms += elapsed_ms(start);

  for (std::size_t i = 0; i < segmentation.people.size(); ++i) {
    if (!segmentation.people[i].found) continue;
    core::PersonResult person = process_person(segmentation.people[i], left_grey, time_s, result.depth_stats);
    person.id = static_cast<int>(i);
    result.people.push_back(std::move(person));
  }
  // Results are reported in the camera's rectified pixels whatever the processing size.
  preview::scale_pixels(result, static_cast<double>(camera_size_.width) / rectifier_.geometry().image_size.width);
  return result;
}

void FramePipeline::match_full_frame(const cv::Mat& right) {
  auto start = Clock::now();
  rectifier_.rectify_right_region(right, cv::Rect(cv::Point(0, 0), right.size()), artifacts_.right_grey);
  times_.rectify_ms += elapsed_ms(start);
  start = Clock::now();
  matcher_.compute(artifacts_.left_grey, artifacts_.right_grey, artifacts_.disparity16);
  times_.stereo_ms = elapsed_ms(start);
  times_.stereo_fraction = 1.0;
  artifacts_.full_disparity = true;
  written_.assign(1, cv::Rect(cv::Point(0, 0), artifacts_.disparity16.size()));
}

void FramePipeline::match_regions(const cv::Mat& right, const std::vector<cv::Rect>& regions) {
  const cv::Size size = artifacts_.left_grey.size();
  auto start = Clock::now();
  cv::Mat& disparity = artifacts_.disparity16;
  if (disparity.size() != size || disparity.type() != CV_16SC1) {
    disparity.create(size, CV_16SC1);
    written_.assign(1, cv::Rect(cv::Point(0, 0), size));
  }
  // Only what an earlier frame wrote is reset: everywhere else the buffer already says "no disparity".
  for (const cv::Rect& r : written_) disparity(r).setTo(matcher_.invalid_value());
  written_ = regions;
  double matched_px = 0;
  double rectify_ms = 0;
  for (const cv::Rect& region : regions) {
    const cv::Rect crop = matcher_.crop_for(region, size);
    const auto remap_start = Clock::now();
    rectifier_.rectify_right_region(right, crop, artifacts_.right_grey);
    rectify_ms += elapsed_ms(remap_start);
    matcher_.compute_region(artifacts_.left_grey, artifacts_.right_grey, region, disparity);
    matched_px += static_cast<double>(crop.area());
  }
  times_.rectify_ms += rectify_ms;
  times_.stereo_ms = elapsed_ms(start) - rectify_ms;
  times_.stereo_fraction = matched_px / static_cast<double>(size.area());
  artifacts_.full_disparity = false;
}

core::PersonResult FramePipeline::process_person(const segment::Silhouette& silhouette, const cv::Mat& left_grey,
                                                 double time_s, core::DepthLookupStats& depth_stats) {
  auto start = Clock::now();
  stereo::DepthLookup depth(artifacts_.disparity16, rectifier_.geometry(), config_.stereo, silhouette.mask,
                            &depth_scratch_);
  core::PersonResult person;
  // Left/right assignment uses the direction known so far; this frame's centre of mass then updates it.
  person.skeleton = pose_.estimate(silhouette, depth, direction_.current(), &sides_, &left_grey);
  tracker_.update(person.skeleton, time_s);
  quality_.apply(person.skeleton, silhouette, artifacts_.disparity16, time_s);
  const core::KeypointEstimate& waist = person.skeleton[core::Keypoint::kWaist];
  person.direction = waist.found && waist.depth != core::DepthSource::kNone
                         ? direction_.update(waist.position_m, time_s)
                         : direction_.current();
  times_.pose_ms += elapsed_ms(start);

  start = Clock::now();
  person.metrics = metrics_.update(silhouette, person.skeleton, depth, time_s);
  person.mask_area_px = silhouette.area_px;
  person.bbox_px = silhouette.bbox;
  times_.metrics_ms += elapsed_ms(start);
  add_stats(depth_stats, depth.stats());
  return person;
}

}  // namespace smc::pipeline
