#include "segment/binary_morphology.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/check.h"

namespace smc::segment {
namespace {

cv::Mat random_mask(cv::Size size, int seed) {
  cv::Mat noise(size, CV_8UC1);
  cv::RNG(static_cast<std::uint64_t>(seed)).fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::Mat mask;
  cv::threshold(noise, mask, 110, 255, cv::THRESH_BINARY);
  mask(cv::Rect(10, 8, 25, 30)).setTo(255);                // a solid blob touching nothing
  mask(cv::Rect(0, size.height - 12, 20, 12)).setTo(255);  // and one in the image corner
  return mask;
}

// Whole image and sub-rectangles touching the borders, several radii: the same as OpenCV with MORPH_RECT.
TEST(BinaryMorphology, MatchesOpenCvErodeAndDilate) {
  const cv::Size size(61, 47);
  BinaryMorphology morphology;
  for (int seed = 0; seed < 3; ++seed) {
    const cv::Mat mask = random_mask(size, seed);
    for (int radius = 1; radius <= 3; ++radius) {
      const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * radius + 1, 2 * radius + 1));
      cv::Mat expected_erode, expected_dilate;
      cv::erode(mask, expected_erode, kernel);
      cv::dilate(mask, expected_dilate, kernel);
      for (const cv::Rect rect :
           {cv::Rect(0, 0, 61, 47), cv::Rect(5, 3, 30, 20), cv::Rect(40, 30, 21, 17), cv::Rect(0, 20, 9, 27)}) {
        cv::Mat eroded = cv::Mat::zeros(size, CV_8UC1), dilated = cv::Mat::zeros(size, CV_8UC1);
        morphology.erode(mask, eroded, rect, radius);
        morphology.dilate(mask, dilated, rect, radius);
        EXPECT_EQ(cv::countNonZero(eroded(rect) != expected_erode(rect)), 0) << seed << " r" << radius << rect;
        EXPECT_EQ(cv::countNonZero(dilated(rect) != expected_dilate(rect)), 0) << seed << " r" << radius << rect;
        cv::Mat outside = eroded.clone();
        outside(rect).setTo(0);
        EXPECT_EQ(cv::countNonZero(outside), 0) << "writes stay inside the rectangle";
      }
    }
  }
}

TEST(BinaryMorphology, OpeningMatchesOpenCv) {
  const cv::Mat mask = random_mask(cv::Size(64, 48), 5);
  cv::Mat expected;
  cv::morphologyEx(mask, expected, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  cv::Mat opened = cv::Mat::zeros(mask.size(), CV_8UC1);
  BinaryMorphology morphology;
  morphology.open(mask, opened, cv::Rect(0, 0, 64, 48), 1);
  EXPECT_EQ(cv::countNonZero(opened != expected), 0);
  EXPECT_GT(cv::countNonZero(opened), 25 * 30);
}

TEST(BinaryMorphology, RefusesInPlace) {
  cv::Mat mask = cv::Mat::zeros(10, 10, CV_8UC1);
  BinaryMorphology morphology;
  EXPECT_THROW(morphology.erode(mask, mask, cv::Rect(0, 0, 10, 10), 1), core::CheckFailure);
}

}  // namespace
}  // namespace smc::segment
