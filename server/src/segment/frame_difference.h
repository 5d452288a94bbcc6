// Double frame difference (report 2.2.1, eq. 2.7 and 2.8): d_n = |I_n - I_{n-1}| > T and
// d_{n-1} = |I_{n-1} - I_{n-2}| > T; the motion mask is d_{n-1} AND d_n, which marks the mover at its position in
// frame n-1 only (a fast mover never appears twice, unlike the adjacent difference of eq. 2.7). d_n is kept for
// the next frame, so each frame costs one difference.
// Two additions to the report: the threshold is raised above the image noise (3 robust standard deviations
// of the difference, from its median, so that a noisy camera does not need a larger configured T, and a
// global illumination change, which moves the median, does not turn the whole frame into "motion"); and the
// intersection is closed (5x5) before the 3x3 opening against noise: on smooth textures the difference is thin
// edge fragments that an opening alone would erase, while an isolated noise pixel stays isolated when closed.
// The clean-up runs on the bounding box of the intersection only (grown by the kernels' reach).
// Thread-safety: not thread-safe (keeps the previous frame and difference).
#pragma once

#include <opencv2/core.hpp>

#include <array>

#include "segment/binary_morphology.h"

namespace smc::segment {

class DoubleFrameDifference {
 public:
  explicit DoubleFrameDifference(int threshold);

  // Adds frame n (CV_8U grey). Returns true when motion() is defined, i.e. from the second frame on: there
  // d_n alone (eq. 2.7, the mover at both positions), from the third d_{n-1} AND d_n.
  bool push(const cv::Mat& grey);
  bool ready() const { return frames_ >= 2; }
  // d_{n-1} AND d_n (on the second frame d_n), closed and opened; CV_8U 0/255. Zero before ready().
  // Overwritten by the next push().
  const cv::Mat& motion() const { return motion_; }
  // The threshold d_n was made with: max(configured, noise-based).
  int effective_threshold() const { return effective_threshold_; }
  void reset();

  static constexpr int kCloseRadiusPx = 2;
  static constexpr double kNoiseSigmas = 3.0;

 private:
  int noise_threshold(const cv::Mat& difference);

  int threshold_;
  int effective_threshold_;
  int frames_ = 0;
  cv::Mat previous_;       // I_{n-1}
  cv::Mat diff_previous_;  // d_{n-1}
  cv::Mat diff_current_;   // d_n
  cv::Mat intersection_, dilated_, closed_;
  cv::Mat motion_;
  cv::Rect written_;  // where dilated_, closed_ and motion_ may be non-zero
  BinaryMorphology morphology_;
  std::array<int, 256> histogram_{};
};

}  // namespace smc::segment
