#include "pipeline/frame_processor.h"

#include "pipeline/frame_pipeline.h"

namespace smc::pipeline {
namespace {

constexpr unsigned char kMotionGrey = 128;

class PipelineProcessor final : public FrameProcessor {
 public:
  PipelineProcessor(const Config& config, const stereo::StereoCalibration& calibration)
      : pipeline_(config, calibration) {}

  std::vector<core::FrameResult> process(const core::StereoFrame& frame) override { return pipeline_.process(frame); }
  void reset() override { pipeline_.reset(); }
  void prepare(ChannelSet previews_due) override {
    if (previews_due[preview::index_of(preview::Channel::kDisparity)]) pipeline_.request_full_disparity();
  }

  preview::PreviewSources preview_sources(ChannelSet wanted) const override {
    const FrameArtifacts& artifacts = pipeline_.artifacts();
    preview::PreviewSources sources;
    sources.num_disparities = pipeline_.config().stereo.num_disparities;
    sources.pixel_scale = static_cast<double>(pipeline_.geometry().image_size.width) / pipeline_.camera_size().width;
    if (wanted[preview::index_of(preview::Channel::kLeft)] || wanted[preview::index_of(preview::Channel::kOverlay)]) {
      sources.left_grey = artifacts.left_grey.clone();
    }
    if (wanted[preview::index_of(preview::Channel::kDisparity)]) sources.disparity16 = artifacts.disparity16.clone();
    if (wanted[preview::index_of(preview::Channel::kMask)] && artifacts.segmentation != nullptr) {
      sources.mask = mask_of(*artifacts.segmentation, artifacts.left_grey.size());
    }
    return sources;
  }

 private:
  // Motion pixels grey, the people's silhouettes white.
  static cv::Mat mask_of(const segment::SegmentationResult& segmentation, cv::Size size) {
    cv::Mat mask(size, CV_8U, cv::Scalar(0));
    if (!segmentation.motion_mask.empty() && segmentation.motion_mask.size() == size) {
      mask.setTo(cv::Scalar(kMotionGrey), segmentation.motion_mask);
    }
    for (const segment::Silhouette& person : segmentation.people) {
      if (person.found && person.mask.size() == size) mask.setTo(cv::Scalar(255), person.mask);
    }
    return mask;
  }

  FramePipeline pipeline_;
};

}  // namespace

ProcessorFactory frame_pipeline_factory(const stereo::StereoCalibration& calibration) {
  return [calibration](const Config& config) -> std::unique_ptr<FrameProcessor> {
    return std::make_unique<PipelineProcessor>(config, calibration);
  };
}

}  // namespace smc::pipeline
