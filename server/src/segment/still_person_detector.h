// A person who does not move (standing before the first step, or still for longer than the segmenter's memory)
// leaves no frame difference, so the report's segmentation (2.2.1, 3.2) never finds them. The people detector
// of OpenCV (HOG features with its default linear SVM, Dalal and Triggs 2005) finds an upright person in one
// image; the segmenter then takes the disparity band at that person's depth as it does for a mover.
// Thread-safety: not thread-safe (cv::HOGDescriptor keeps buffers); one detector per segmenter.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/objdetect.hpp>

#include <optional>

namespace smc::segment {

struct PersonDetection {
  cv::Rect box;  // the detector's window: the person fills its middle (about 3/4 of its height)
  double score = 0;
};

class StillPersonDetector {
 public:
  // min_score: the SVM's margin a detection needs (0 is its decision boundary).
  explicit StillPersonDetector(double min_score);

  // The highest-scoring upright person in a grey image, if any scores min_score or more; an image wider than
  // 640 pixels is searched at that width.
  std::optional<PersonDetection> detect(const cv::Mat& gray);

 private:
  cv::HOGDescriptor hog_;
  double min_score_;
  cv::Mat resized_;  // a large image at the search width
};

// The part of a detection's window the person fills: its middle half across, the middle 3/4 down (the default
// detector's 64x128 window holds a person about 96 pixels tall, with a margin all round).
cv::Rect person_core(const cv::Rect& detection_box);

}  // namespace smc::segment
