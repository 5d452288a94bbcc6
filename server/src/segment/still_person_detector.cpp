#include "segment/still_person_detector.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <vector>

namespace smc::segment {
namespace {

// detectMultiScale's settings of OpenCV's people-detection sample: an 8-pixel stride (one HOG cell) and a 5 %
// step between scales; the detections of neighbouring windows are grouped (mean shift off, grouping on).
const cv::Size kWindowStride(8, 8);
const cv::Size kPadding(8, 8);
constexpr double kScaleStep = 1.05;
// Larger images are searched at this width: a person there is tall enough for the 64x128 window, and the search
// (13 ms at 320x240 on one core) grows with the pixels.
constexpr int kMaxSearchWidth = 640;

}  // namespace

StillPersonDetector::StillPersonDetector(double min_score) : min_score_(min_score) {
  hog_.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
}

std::optional<PersonDetection> StillPersonDetector::detect(const cv::Mat& gray) {
  // The detector's window is 64x128: smaller images hold nobody it can see.
  if (gray.empty() || gray.cols < hog_.winSize.width || gray.rows < hog_.winSize.height) return std::nullopt;
  const double scale = gray.cols > kMaxSearchWidth ? static_cast<double>(kMaxSearchWidth) / gray.cols : 1.0;
  if (scale < 1.0) cv::resize(gray, resized_, cv::Size(), scale, scale, cv::INTER_AREA);
  const cv::Mat& searched = scale < 1.0 ? resized_ : gray;
  std::vector<cv::Rect> boxes;
  std::vector<double> scores;
  hog_.detectMultiScale(searched, boxes, scores, 0.0, kWindowStride, kPadding, kScaleStep);
  std::optional<PersonDetection> best;
  for (std::size_t i = 0; i < boxes.size() && i < scores.size(); ++i) {
    if (scores[i] < min_score_ || (best && scores[i] <= best->score)) continue;
    best = PersonDetection{boxes[i], scores[i]};
  }
  if (best && scale < 1.0) {
    const cv::Rect& b = best->box;
    best->box = cv::Rect(
        cv::Point(static_cast<int>(std::lround(b.x / scale)), static_cast<int>(std::lround(b.y / scale))),
        cv::Point(static_cast<int>(std::lround(b.br().x / scale)), static_cast<int>(std::lround(b.br().y / scale))));
  }
  return best;
}

cv::Rect person_core(const cv::Rect& detection_box) {
  const int margin_x = static_cast<int>(std::lround(detection_box.width / 4.0));
  const int margin_y = static_cast<int>(std::lround(detection_box.height / 8.0));
  return {detection_box.x + margin_x, detection_box.y + margin_y, detection_box.width - 2 * margin_x,
          detection_box.height - 2 * margin_y};
}

}  // namespace smc::segment
