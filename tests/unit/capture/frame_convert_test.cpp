// UVC frame handling without a camera (issue 5): YUYV and MJPEG side-by-side frames built here, at two sizes,
// are decoded and split, and each eye is checked pixel for pixel.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <random>

#include "capture/device_error.h"
#include "capture/frame_convert.h"

namespace smc::capture {
namespace {

// A packed YUYV buffer of size with random luma and chroma; different seeds give different eyes.
std::vector<unsigned char> random_yuyv(cv::Size size, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> byte(16, 235);
  std::vector<unsigned char> bytes(2 * static_cast<std::size_t>(size.area()));
  for (unsigned char& b : bytes) b = static_cast<unsigned char>(byte(random));
  return bytes;
}

// Two eye buffers interleaved row by row into one side-by-side YUYV frame.
std::vector<unsigned char> side_by_side_yuyv(const std::vector<unsigned char>& left,
                                             const std::vector<unsigned char>& right, cv::Size eye) {
  const std::size_t row = 2 * static_cast<std::size_t>(eye.width);
  std::vector<unsigned char> frame;
  for (int y = 0; y < eye.height; ++y) {
    frame.insert(frame.end(), left.begin() + y * row, left.begin() + (y + 1) * row);
    frame.insert(frame.end(), right.begin() + y * row, right.begin() + (y + 1) * row);
  }
  return frame;
}

// BT.601 limited range, as UVC YUYV is specified, computed here independently of OpenCV.
cv::Vec3b bgr_of(int y, int u, int v) {
  const double c = 1.164 * (y - 16), d = u - 128, e = v - 128;
  auto clamp = [](double x) { return static_cast<unsigned char>(std::clamp(std::lround(x), 0L, 255L)); };
  return {clamp(c + 2.018 * d), clamp(c - 0.391 * d - 0.813 * e), clamp(c + 1.596 * e)};
}

int max_abs_difference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat difference;
  cv::absdiff(a, b, difference);
  double max = 0;
  cv::minMaxLoc(difference.reshape(1), nullptr, &max);
  return static_cast<int>(max);
}

class SideBySideSizes : public ::testing::TestWithParam<cv::Size> {};

TEST_P(SideBySideSizes, YuyvEyesAreTheirOwnHalvesPixelForPixel) {
  const cv::Size eye = GetParam();
  const std::vector<unsigned char> left = random_yuyv(eye, 1), right = random_yuyv(eye, 2);
  const std::vector<unsigned char> frame = side_by_side_yuyv(left, right, eye);
  const RawFrame raw{PixelFormat::kYuyv, {2 * eye.width, eye.height}, frame, 0, 7, 0.25};

  const core::StereoFrame gray = convert_raw_frame(raw, ColorMode::kGray);
  ASSERT_EQ(gray.left.size(), eye);
  ASSERT_EQ(gray.right.size(), eye);
  EXPECT_EQ(gray.index, 7);
  EXPECT_DOUBLE_EQ(gray.time_s, 0.25);
  EXPECT_EQ(gray.jpeg, nullptr);
  for (int y = 0; y < eye.height; ++y) {
    for (int x = 0; x < eye.width; ++x) {
      const std::size_t at = 2 * (static_cast<std::size_t>(y) * eye.width + x);  // the Y byte of pixel (x, y)
      ASSERT_EQ(gray.left.at<unsigned char>(y, x), left[at]) << x << "," << y;
      ASSERT_EQ(gray.right.at<unsigned char>(y, x), right[at]) << x << "," << y;
    }
  }

  const core::StereoFrame color = convert_raw_frame(raw, ColorMode::kColor);
  ASSERT_EQ(color.left.type(), CV_8UC3);
  // The same pixels as converting each eye's own buffer alone: the split loses nothing at the seam.
  const cv::Mat left_alone = yuyv_to_image(left, eye, 0, ColorMode::kColor);
  const cv::Mat right_alone = yuyv_to_image(right, eye, 0, ColorMode::kColor);
  EXPECT_EQ(max_abs_difference(color.left, left_alone), 0);
  EXPECT_EQ(max_abs_difference(color.right, right_alone), 0);
  // And close to the standard's formula (OpenCV rounds with fixed-point coefficients).
  int worst = 0;
  for (int y = 0; y < eye.height; y += 7) {
    for (int x = 0; x < eye.width; x += 5) {
      const std::size_t pair = 2 * (static_cast<std::size_t>(y) * eye.width + (x & ~1));
      const cv::Vec3b expected = bgr_of(right[pair + (x & 1) * 2], right[pair + 1], right[pair + 3]);
      const cv::Vec3b got = color.right.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(expected[c] - got[c]));
    }
  }
  EXPECT_LE(worst, 2);
}

TEST_P(SideBySideSizes, MjpegEyesAreTheHalvesOfTheDecodedFrame) {
  const cv::Size eye = GetParam();
  cv::Mat image(eye.height, 2 * eye.width, CV_8UC3);
  cv::randu(image, 0, 256);
  cv::rectangle(image, cv::Rect(eye.width / 4, eye.height / 4, eye.width / 3, eye.height / 3), {255, 0, 0}, -1);
  std::vector<unsigned char> jpeg;
  ASSERT_TRUE(cv::imencode(".jpg", image, jpeg, {cv::IMWRITE_JPEG_QUALITY, 90}));
  const RawFrame raw{PixelFormat::kMjpeg, image.size(), jpeg, 0, 3, 1.5};

  for (const ColorMode mode : {ColorMode::kColor, ColorMode::kGray}) {
    const core::StereoFrame frame = convert_raw_frame(raw, mode);
    const cv::Mat whole = cv::imdecode(jpeg, mode == ColorMode::kGray ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR);
    ASSERT_EQ(frame.left.size(), eye);
    EXPECT_EQ(max_abs_difference(frame.left, whole(cv::Rect(0, 0, eye.width, eye.height))), 0);
    EXPECT_EQ(max_abs_difference(frame.right, whole(cv::Rect(eye.width, 0, eye.width, eye.height))), 0);
    ASSERT_NE(frame.jpeg, nullptr);
    EXPECT_EQ(*frame.jpeg, jpeg) << "the packet is passed through untouched";
  }
}

INSTANTIATE_TEST_SUITE_P(TwoSizes, SideBySideSizes, ::testing::Values(cv::Size(320, 240), cv::Size(1280, 720)));

TEST(FrameConvert, YuyvRowsWithPaddingUseTheStride) {
  const cv::Size eye(8, 4);
  const std::vector<unsigned char> left = random_yuyv(eye, 3), right = random_yuyv(eye, 4);
  const std::vector<unsigned char> packed = side_by_side_yuyv(left, right, eye);
  const std::size_t row = 4 * eye.width, stride = row + 12;
  std::vector<unsigned char> padded(stride * eye.height, 0);
  for (int y = 0; y < eye.height; ++y) std::copy_n(packed.begin() + y * row, row, padded.begin() + y * stride);
  const core::StereoFrame frame =
      convert_raw_frame({PixelFormat::kYuyv, {16, 4}, padded, stride, 0, 0.0}, ColorMode::kGray);
  EXPECT_EQ(frame.right.at<unsigned char>(3, 7), right[2 * (3 * 8 + 7)]);
}

TEST(FrameConvert, ShortOddOrUndecodableFramesAreCorruptFrameFaults) {
  const std::vector<unsigned char> small(100, 128);
  auto fault_of = [](auto&& call) {
    try {
      call();
    } catch (const DeviceError& e) {
      return e.fault();
    }
    return DeviceFault::kIo;
  };
  EXPECT_EQ(fault_of([&] {
              convert_raw_frame({PixelFormat::kYuyv, {64, 48}, small, 0, 0, 0}, ColorMode::kGray);
            }),
            DeviceFault::kCorruptFrame);
  EXPECT_EQ(fault_of([&] { yuyv_to_image(small, {5, 2}, 0, ColorMode::kGray); }), DeviceFault::kCorruptFrame);
  EXPECT_EQ(fault_of([&] {
              convert_raw_frame({PixelFormat::kMjpeg, {64, 48}, small, 0, 0, 0}, ColorMode::kGray);
            }),
            DeviceFault::kCorruptFrame);
  cv::Mat odd(10, 33, CV_8UC1, cv::Scalar(1));
  EXPECT_EQ(fault_of([&] { split_side_by_side(odd, 0, 0); }), DeviceFault::kCorruptFrame);
  std::vector<unsigned char> jpeg;
  cv::imencode(".jpg", cv::Mat(48, 64, CV_8UC3, cv::Scalar(9, 9, 9)), jpeg);
  EXPECT_EQ(fault_of([&] {
              convert_raw_frame({PixelFormat::kMjpeg, {128, 48}, jpeg, 0, 0, 0}, ColorMode::kGray);
            }),
            DeviceFault::kCorruptFrame)
      << "a JPEG of the wrong size";
}

}  // namespace
}  // namespace smc::capture
