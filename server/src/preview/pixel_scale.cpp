#include "preview/pixel_scale.h"

#include <cmath>

namespace smc::preview {
namespace {

cv::Point2d point(const cv::Point2d& p, double k) { return {(p.x + 0.5) * k - 0.5, (p.y + 0.5) * k - 0.5}; }
cv::Point2f point(const cv::Point2f& p, double k) {
  return {static_cast<float>((p.x + 0.5) * k - 0.5), static_cast<float>((p.y + 0.5) * k - 0.5)};
}

void scale_boxes(core::RegionBoxes& boxes, double k) {
  boxes.axis_aligned = cv::Rect2d(boxes.axis_aligned.x * k, boxes.axis_aligned.y * k, boxes.axis_aligned.width * k,
                                  boxes.axis_aligned.height * k);
  boxes.oriented.center = point(boxes.oriented.center, k);
  boxes.oriented.size =
      cv::Size2f(static_cast<float>(boxes.oriented.size.width * k), static_cast<float>(boxes.oriented.size.height * k));
}

void scale_person(core::PersonResult& person, double k) {
  for (core::KeypointEstimate& p : person.skeleton.points) {
    p.pixel = point(p.pixel, k);
    p.measured_pixel = point(p.measured_pixel, k);
  }
  core::Metrics& m = person.metrics;
  m.com_px = point(m.com_px, k);
  m.cyclic_area_px *= k * k;  // NaN stays NaN
  for (core::PrincipalAxis* axis : {&m.axis_whole, &m.axis_upper, &m.axis_lower}) {
    axis->centroid = point(axis->centroid, k);
  }
  for (core::RegionBoxes* boxes : {&m.box_whole, &m.box_upper, &m.box_lower}) scale_boxes(*boxes, k);
  person.mask_area_px *= k * k;
  const cv::Rect& b = person.bbox_px;
  const int x0 = static_cast<int>(std::floor(b.x * k)), y0 = static_cast<int>(std::floor(b.y * k));
  const int x1 = static_cast<int>(std::ceil((b.x + b.width) * k)),
            y1 = static_cast<int>(std::ceil((b.y + b.height) * k));
  person.bbox_px = cv::Rect(x0, y0, x1 - x0, y1 - y0);
}

}  // namespace

void scale_pixels(core::FrameResult& frame, double k) {
  if (k == 1.0) return;
  for (core::PersonResult& person : frame.people) scale_person(person, k);
}

}  // namespace smc::preview
