// Segmentation of the moving person (report 2.2.1 eq. 2.6-2.8 and 3.2): double frame difference of the
// rectified left images, its centre of mass, the disparity there through the ROI look-up, a disparity band
// around it, removal of the floor (its plane fitted in disparity space), clean-up, and the centre of mass of
// the filtered region. Remembers the last silhouette so that a person who stops moving stays segmented.
// Thread-safety: not thread-safe (keeps the previous frames).
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "stereo/rectification.h"
#include "stereo/stereo_options.h"

namespace smc::segment {

struct SegmentOptions {
  int difference_threshold = 15;        // grey levels, eq. 2.7 threshold
  double min_motion_fraction = 0.0005;  // motion pixels / image pixels below which there is no motion
  double depth_band_m = 0.6;            // disparity band: person depth +- this (report 3.2 step 4)
  double search_margin = 0.35;          // spatial window around the motion box, as a fraction of its height
  bool remove_floor = true;             // drop pixels within floor_margin_m of the fitted floor plane
  double floor_margin_m = 0.04;
  int close_kernel_px = 5;             // morphological closing of the filtered region (odd)
  double min_person_fraction = 0.002;  // silhouette area / image area below which nobody is there
  int memory_frames = 45;              // frames the last person is kept while nothing moves

  std::vector<std::string> validate() const;
};

struct Silhouette {
  bool found = false;
  cv::Mat mask;        // CV_8U, 255 inside the person, image size
  cv::Rect bbox;       // of mask
  cv::Point2d com_px;  // centre of mass of mask (eq. 3.1, 3.2)
  double area_px = 0;
  double disparity_px = 0;  // person's disparity at the centre of mass
  double depth_m = 0;
};

struct SegmentationResult {
  cv::Mat motion_mask;             // double difference result (CV_8U), for the mask preview
  std::vector<Silhouette> people;  // at most one person for now
  bool floor_valid = false;
};

class Segmenter {
 public:
  Segmenter(const SegmentOptions& options, const stereo::StereoOptions& stereo_options,
            const stereo::RectifiedGeometry& geometry);

  // left_gray: rectified left image (CV_8U); disparity16: CV_16S fixed point of the same frame.
  const SegmentationResult& segment(const cv::Mat& left_gray, const cv::Mat& disparity16);
  void reset();

 private:
  struct State;
  SegmentOptions options_;
  stereo::StereoOptions stereo_options_;
  const stereo::RectifiedGeometry& geometry_;
  // implementation-defined state (previous frames, floor model, last silhouette) follows
  cv::Mat previous_[2];
  int frames_seen_ = 0;
  SegmentationResult result_;
};

}  // namespace smc::segment
