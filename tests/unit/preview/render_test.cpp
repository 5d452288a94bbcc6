// Preview rendering: the overlay draws on the left image where the model is, the disparity map is coloured
// with invalid pixels black, channels without a source are empty, and JPEG encoding round-trips.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "preview/render.h"

namespace smc::preview {
namespace {

core::FrameResult frame_with_bone() {
  core::FrameResult frame;
  core::PersonResult person;
  person.skeleton.model_level = 1;
  for (const core::Bone& bone : core::bones_of_level(1)) {
    person.skeleton[bone.from].found = true;
    person.skeleton[bone.from].pixel = {40, 10};
    person.skeleton[bone.to].found = true;
    person.skeleton[bone.to].pixel = {40, 50};
  }
  person.metrics.has_com = true;
  person.metrics.com_px = {40, 30};
  frame.people.push_back(person);
  return frame;
}

TEST(Channel, NamesAndIds) {
  EXPECT_EQ(name_of(Channel::kOverlay), "overlay");
  EXPECT_EQ(channel_from_name("mask"), Channel::kMask);
  EXPECT_FALSE(channel_from_name("thermal"));
  EXPECT_EQ(index_of(Channel::kDisparity), 2u);
}

TEST(Overlay, DrawsTheModelOnTheLeftImage) {
  const cv::Mat grey(60, 80, CV_8U, cv::Scalar(100));
  const cv::Mat overlay = draw_overlay(grey, frame_with_bone());
  ASSERT_EQ(overlay.type(), CV_8UC3);
  const cv::Vec3b on_bone = overlay.at<cv::Vec3b>(20, 40);
  EXPECT_NE(on_bone, cv::Vec3b(100, 100, 100));
  EXPECT_EQ(overlay.at<cv::Vec3b>(5, 5), cv::Vec3b(100, 100, 100));  // untouched far from the model
  EXPECT_EQ(grey.at<unsigned char>(20, 40), 100);                    // the input is not drawn on
}

TEST(Disparity, InvalidPixelsAreBlack) {
  cv::Mat disparity(10, 10, CV_16S, cv::Scalar(16 * 16));
  disparity.at<short>(0, 0) = -16;
  const cv::Mat colour = colorize_disparity(disparity, 32);
  EXPECT_EQ(colour.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  EXPECT_NE(colour.at<cv::Vec3b>(5, 5), cv::Vec3b(0, 0, 0));
}

TEST(Render, EmptyWithoutItsSource) {
  EXPECT_TRUE(render(Channel::kOverlay, {}, {}).empty());
  EXPECT_TRUE(render(Channel::kDisparity, {}, {}).empty());
  EXPECT_TRUE(encode_jpeg(cv::Mat()).empty());
}

TEST(Jpeg, RoundTrips) {
  const cv::Mat image(48, 64, CV_8UC3, cv::Scalar(10, 120, 230));
  const std::string jpeg = encode_jpeg(image, 90);
  ASSERT_GT(jpeg.size(), 100u);
  EXPECT_EQ(static_cast<unsigned char>(jpeg[0]), 0xFF);
  EXPECT_EQ(static_cast<unsigned char>(jpeg[1]), 0xD8);
  const std::vector<unsigned char> bytes(jpeg.begin(), jpeg.end());
  const cv::Mat decoded = cv::imdecode(bytes, cv::IMREAD_COLOR);
  ASSERT_EQ(decoded.size(), image.size());
  EXPECT_LT(cv::norm(decoded, image, cv::NORM_INF), 12.0);
}

}  // namespace
}  // namespace smc::preview
