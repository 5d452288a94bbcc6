// Erosion and dilation of binary masks (CV_8U, 0 or 255) by a square of side 2 r + 1, computed separably on
// a rectangle of an image-size buffer. Same result as cv::erode / cv::dilate with a MORPH_RECT kernel and the
// default border (outside the image is neutral: 255 for erosion, 0 for dilation), while pixels outside the
// rectangle but inside the image are read as they are. Much cheaper than OpenCV's general filter engine on
// the small rectangles of the segmentation (its per-row border handling dominates there).
// Thread-safety: not thread-safe (scratch buffers).
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace smc::segment {

class BinaryMorphology {
 public:
  // dst(rect) = erosion / dilation of src; src and dst: image-size CV_8U buffers, different objects.
  void erode(const cv::Mat& src, cv::Mat& dst, const cv::Rect& rect, int radius_px);
  void dilate(const cv::Mat& src, cv::Mat& dst, const cv::Rect& rect, int radius_px);
  // dst(rect) = opening (erode then dilate) of src; uses an internal intermediate buffer.
  void open(const cv::Mat& src, cv::Mat& dst, const cv::Rect& rect, int radius_px);

 private:
  template <bool kErode>
  void apply(const cv::Mat& src, cv::Mat& dst, const cv::Rect& rect, int radius_px);

  cv::Mat rows_;                     // horizontal pass, rows rect grown by r (clipped)
  std::vector<unsigned char> line_;  // one padded source row
  cv::Mat opened_;
};

}  // namespace smc::segment
