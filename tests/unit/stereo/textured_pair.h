// A rectified pair of a random texture for matcher tests: a far plane (disparity 6) with a near box (disparity 20)
// in the middle. Columns the right camera cannot see are black.
#pragma once

#include <opencv2/imgproc.hpp>

#include <cstdint>

namespace smc::stereo::test {

inline void make_textured_pair(cv::Size size, std::uint64_t seed, cv::Mat& left, cv::Mat& right) {
  cv::Mat texture(size.height, size.width + 64, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(texture, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(texture, texture, cv::Size(3, 3), 0.8);
  left.create(size, CV_8UC1);
  right.create(size, CV_8UC1);
  right.setTo(0);
  const cv::Rect box(size.width / 3, size.height / 4, size.width / 4, size.height / 2);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const int d = box.contains(cv::Point(x, y)) ? 20 : 6;
      left.at<unsigned char>(y, x) = texture.at<unsigned char>(y, x + 32);
      // right(x - d) = left(x): the right image sees the texture shifted left by the disparity.
      const int xr = x - d;
      if (xr >= 0) right.at<unsigned char>(y, xr) = texture.at<unsigned char>(y, x + 32);
    }
  }
}

}  // namespace smc::stereo::test
