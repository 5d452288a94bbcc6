// Results mapped between the processing size and the camera's (issue 7): pixel centres, rectangles and areas.
#include <gtest/gtest.h>

#include "preview/pixel_scale.h"

namespace smc::preview {
namespace {

core::FrameResult one_person() {
  core::FrameResult frame;
  core::PersonResult person;
  person.skeleton[core::Keypoint::kWaist].found = true;
  person.skeleton[core::Keypoint::kWaist].pixel = {10.0, 20.0};
  person.skeleton[core::Keypoint::kWaist].position_m = {0.1, 0.2, 3.0};
  person.metrics.com_px = {11.0, 21.0};
  person.metrics.box_whole.axis_aligned = cv::Rect2d(4, 6, 10, 20);
  person.metrics.box_whole.oriented = cv::RotatedRect({9.5, 15.5}, {10, 20}, 30);
  person.mask_area_px = 150;
  person.bbox_px = cv::Rect(4, 6, 10, 20);
  frame.people.push_back(person);
  return frame;
}

TEST(ScalePixels, CentresEdgesAndAreasScaleAndMetresStay) {
  core::FrameResult frame = one_person();
  scale_pixels(frame, 2.0);
  const core::PersonResult& p = frame.people[0];
  EXPECT_EQ(p.skeleton[core::Keypoint::kWaist].pixel, cv::Point2d(20.5, 40.5));  // (u + 0.5) 2 - 0.5
  EXPECT_EQ(p.skeleton[core::Keypoint::kWaist].position_m, cv::Point3d(0.1, 0.2, 3.0));
  EXPECT_EQ(p.metrics.com_px, cv::Point2d(22.5, 42.5));
  EXPECT_EQ(p.metrics.box_whole.axis_aligned, cv::Rect2d(8, 12, 20, 40));
  EXPECT_FLOAT_EQ(p.metrics.box_whole.oriented.size.width, 20.0f);
  EXPECT_FLOAT_EQ(p.metrics.box_whole.oriented.angle, 30.0f);
  EXPECT_DOUBLE_EQ(p.mask_area_px, 600.0);
  EXPECT_EQ(p.bbox_px, cv::Rect(8, 12, 20, 40));
}

TEST(ScalePixels, ScalingBackRestoresTheResult) {
  core::FrameResult frame = one_person();
  scale_pixels(frame, 0.5);
  scale_pixels(frame, 2.0);
  const core::PersonResult& p = frame.people[0];
  EXPECT_NEAR(p.skeleton[core::Keypoint::kWaist].pixel.x, 10.0, 1e-12);
  EXPECT_NEAR(p.metrics.com_px.y, 21.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.mask_area_px, 150.0);
  EXPECT_EQ(p.bbox_px, cv::Rect(4, 6, 10, 20));
}

}  // namespace
}  // namespace smc::preview
