#include "preview/render.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <vector>

#include "preview/pixel_scale.h"

namespace smc::preview {
namespace {

// Colours (BGR) chosen to stay distinct on a grey image.
const cv::Scalar kBoneColour(0, 220, 255);
const cv::Scalar kJointColour(40, 40, 255);
const cv::Scalar kAxisColour(255, 160, 0);
const cv::Scalar kBoxColour(80, 220, 80);
const cv::Scalar kOrientedBoxColour(255, 80, 200);
const cv::Scalar kComColour(255, 255, 255);
constexpr double kAxisHalfLengthPx = 60.0;

cv::Point to_pixel(const cv::Point2d& point) {
  return {static_cast<int>(std::lround(point.x)), static_cast<int>(std::lround(point.y))};
}

void draw_axis(cv::Mat& image, const core::PrincipalAxis& axis, double half_length_px) {
  if (!axis.valid) return;
  const cv::Point2d direction(std::cos(axis.angle_rad), std::sin(axis.angle_rad));
  cv::line(image, to_pixel(axis.centroid - direction * half_length_px),
           to_pixel(axis.centroid + direction * half_length_px), kAxisColour, 1, cv::LINE_AA);
}

void draw_boxes(cv::Mat& image, const core::RegionBoxes& boxes) {
  if (!boxes.valid) return;
  cv::rectangle(image, cv::Rect(boxes.axis_aligned), kBoxColour, 1);
  cv::Point2f corners[4];
  boxes.oriented.points(corners);
  for (int i = 0; i < 4; ++i) cv::line(image, corners[i], corners[(i + 1) % 4], kOrientedBoxColour, 1, cv::LINE_AA);
}

void draw_person(cv::Mat& image, const core::PersonResult& person) {
  const core::Metrics& m = person.metrics;
  draw_boxes(image, m.box_whole);
  draw_axis(image, m.axis_whole, kAxisHalfLengthPx);
  draw_axis(image, m.axis_upper, kAxisHalfLengthPx / 2);
  draw_axis(image, m.axis_lower, kAxisHalfLengthPx / 2);
  const core::Skeleton& skeleton = person.skeleton;
  for (const core::Bone& bone : core::bones_of_level(skeleton.model_level)) {
    const core::KeypointEstimate& from = skeleton[bone.from];
    const core::KeypointEstimate& to = skeleton[bone.to];
    if (from.found && to.found) cv::line(image, to_pixel(from.pixel), to_pixel(to.pixel), kBoneColour, 2, cv::LINE_AA);
  }
  for (const core::KeypointEstimate& point : skeleton.points) {
    if (point.found) cv::circle(image, to_pixel(point.pixel), 3, kJointColour, cv::FILLED, cv::LINE_AA);
  }
  if (m.has_com) {
    const cv::Point com = to_pixel(m.com_px);
    cv::drawMarker(image, com, kComColour, cv::MARKER_CROSS, 12, 2);
  }
}

}  // namespace

cv::Mat draw_overlay(const cv::Mat& left_grey, const core::FrameResult& frame) {
  cv::Mat image;
  if (left_grey.channels() == 1) {
    cv::cvtColor(left_grey, image, cv::COLOR_GRAY2BGR);
  } else {
    image = left_grey.clone();
  }
  for (const core::PersonResult& person : frame.people) draw_person(image, person);
  return image;
}

cv::Mat colorize_disparity(const cv::Mat& disparity16, int num_disparities) {
  // Fixed point with 4 fractional bits; invalid (negative) disparities stay black.
  cv::Mat scaled;
  const double scale = 255.0 / (16.0 * std::max(num_disparities, 1));
  disparity16.convertTo(scaled, CV_8U, scale);
  cv::Mat colour;
  cv::applyColorMap(scaled, colour, cv::COLORMAP_JET);
  colour.setTo(cv::Scalar::all(0), disparity16 <= 0);
  return colour;
}

cv::Mat render(Channel channel, const PreviewSources& sources, const core::FrameResult& frame) {
  switch (channel) {
    case Channel::kLeft:
      return sources.left_grey;
    case Channel::kOverlay: {
      if (sources.left_grey.empty()) return {};
      if (sources.pixel_scale == 1.0) return draw_overlay(sources.left_grey, frame);
      core::FrameResult scaled = frame;  // the results in the preview image's pixels
      scale_pixels(scaled, sources.pixel_scale);
      return draw_overlay(sources.left_grey, scaled);
    }
    case Channel::kDisparity:
      return sources.disparity16.empty() ? cv::Mat() : colorize_disparity(sources.disparity16, sources.num_disparities);
    case Channel::kMask:
      return sources.mask;
  }
  return {};
}

std::string encode_jpeg(const cv::Mat& image, int quality) {
  std::vector<unsigned char> bytes;
  if (image.empty() || !cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, quality})) return {};
  return {bytes.begin(), bytes.end()};
}

}  // namespace smc::preview
