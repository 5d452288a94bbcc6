// Renders the preview images of one processed frame: the rectified left image, the overlay of what the
// report's figures show (joints and bones of the model level, axis-aligned and principal-axis boxes, the
// principal axes and the centre of mass; report 3.4, 3.5), the disparity map in false colour and the
// segmentation mask; and encodes them as JPEG. Pure functions. Thread-safety: stateless.
#pragma once

#include <opencv2/core.hpp>

#include <string>

#include "core/result.h"
#include "preview/channel.h"

namespace smc::preview {

// The pipeline images a preview is drawn from; any may be empty when its channel is not wanted.
struct PreviewSources {
  cv::Mat left_grey;    // rectified left image, CV_8U
  cv::Mat disparity16;  // CV_16S fixed point (4 fractional bits)
  cv::Mat mask;         // CV_8U: person silhouette (255) over the motion mask (128)
  int num_disparities = 32;
  // The images' size over the size the results' pixels refer to (the processing size over the camera's, issue 7).
  double pixel_scale = 1.0;
};

cv::Mat draw_overlay(const cv::Mat& left_grey, const core::FrameResult& frame);
cv::Mat colorize_disparity(const cv::Mat& disparity16, int num_disparities);
// The image of a channel (BGR or grey, 8 bit); empty when its source image is missing.
cv::Mat render(Channel channel, const PreviewSources& sources, const core::FrameResult& frame);
// Baseline JPEG; quality 1..100.
std::string encode_jpeg(const cv::Mat& image, int quality = 80);

}  // namespace smc::preview
