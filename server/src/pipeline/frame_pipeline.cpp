#include "pipeline/frame_pipeline.h"

#include <opencv2/imgproc.hpp>

#include "core/check.h"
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

void add_stats(core::DepthLookupStats& total, const core::DepthLookupStats& part) {
  total.lookups += part.lookups;
  total.direct += part.direct;
  total.roi_average += part.roi_average;
  total.body_depth += part.body_depth;
  total.failed += part.failed;
}

}  // namespace

FramePipeline::FramePipeline(const Config& config, const stereo::StereoCalibration& calibration)
    : config_(validated(config)),
      rectifier_(calibration),
      matcher_(config_.stereo),
      segmenter_(config_.segment, config_.stereo, rectifier_.geometry()),
      pose_(config_.pose),
      direction_(config_.direction),
      metrics_(config_.metrics) {}

void FramePipeline::reset() {
  segmenter_.reset();
  direction_.reset();
  metrics_.reset();
}

void FramePipeline::to_grey(const cv::Mat& image, cv::Mat& grey) const {
  if (image.channels() == 1) {
    grey = image;
  } else {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  }
}

core::FrameResult FramePipeline::process(const core::StereoFrame& frame) {
  const cv::Size expected = rectifier_.geometry().image_size;
  if (frame.left.size() != expected || frame.right.size() != expected) {
    throw core::InputError("frame " + std::to_string(frame.index) + " is " + std::to_string(frame.left.cols) + "x" +
                           std::to_string(frame.left.rows) + " but the calibration is for " +
                           std::to_string(expected.width) + "x" + std::to_string(expected.height));
  }
  core::FrameResult result;
  result.index = frame.index;
  result.time_s = frame.time_s;

  auto start = Clock::now();
  to_grey(frame.left, left_input_grey_);
  to_grey(frame.right, right_input_grey_);
  times_.grey_ms = elapsed_ms(start);

  start = Clock::now();
  rectifier_.rectify(left_input_grey_, right_input_grey_, artifacts_.left_grey, artifacts_.right_grey);
  times_.rectify_ms = elapsed_ms(start);

  start = Clock::now();
  matcher_.compute(artifacts_.left_grey, artifacts_.right_grey, artifacts_.disparity16);
  times_.stereo_ms = elapsed_ms(start);

  start = Clock::now();
  const segment::SegmentationResult& segmentation = segmenter_.segment(artifacts_.left_grey, artifacts_.disparity16);
  artifacts_.segmentation = &segmentation;
  times_.segment_ms = elapsed_ms(start);

  times_.pose_ms = 0;
  times_.metrics_ms = 0;
  for (std::size_t i = 0; i < segmentation.people.size(); ++i) {
    if (!segmentation.people[i].found) continue;
    core::PersonResult person = process_person(segmentation.people[i], frame.time_s, result.depth_stats);
    person.id = static_cast<int>(i);
    result.people.push_back(std::move(person));
  }
  return result;
}

core::PersonResult FramePipeline::process_person(const segment::Silhouette& silhouette, double time_s,
                                                 core::DepthLookupStats& depth_stats) {
  auto start = Clock::now();
  stereo::DepthLookup depth(artifacts_.disparity16, rectifier_.geometry(), config_.stereo, silhouette.mask);
  core::PersonResult person;
  // Left/right assignment uses the direction known so far; this frame's centre of mass then updates it.
  person.skeleton = pose_.estimate(silhouette, depth, direction_.current());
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
