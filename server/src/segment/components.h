// Picks the person among the connected components of the disparity-filtered region (report 3.2, and 5.1 for
// the single-person limit): the largest component that overlaps the motion mask, or, when nothing moves, the
// component nearest the remembered centre (largest first). A component that reaches all four sides of the
// search window is a background surface at the person's depth, not a person (the window is grown around
// them). Small detached parts lying inside the person's box (a hand or head cut off by a disparity hole) are
// kept with it, and so are the parts lying inside the box remembered from the last frame: when only a waving
// arm overlaps the motion, the body it is cut off from still belongs to the person. Labels only the tight box of the
// region, and gathers the statistics in its own single pass. One call per person. Thread-safety: not thread-safe (owns
// label buffers).
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace smc::segment {

class ComponentSelector {
 public:
  // region: CV_8U, non-zero only inside roi; window: the search window (inside roi) the region was made in.
  // motion: CV_8U mask or empty (memory mode: use seed_px only). Writes the chosen components as 255 into
  // person_mask (image size, must be zero inside roi) and returns their area in pixels, 0 when no component
  // of at least min_area_px qualifies; kept_box: a box holding every pixel written. remembered: the person's
  // box and area in the last frame (empty box: none).
  int select(const cv::Mat& region, const cv::Rect& roi, const cv::Rect& window, const cv::Mat& motion,
             const cv::Point2d& seed_px, const cv::Rect& remembered_box, double remembered_area_px, int min_area_px,
             cv::Mat& person_mask, cv::Rect& kept_box);

 private:
  struct Component {
    int area = 0;
    int overlap = 0;                       // pixels that are also in the motion mask
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive bounds, image coordinates
    cv::Rect box() const { return {x0, y0, x1 - x0 + 1, y1 - y0 + 1}; }
  };

  void gather(const cv::Mat& labels, const cv::Rect& box, const cv::Mat& motion, int count);
  bool eligible(const Component& c, const cv::Rect& window, int min_area_px) const;
  int pick_primary(bool use_motion, const cv::Point2d& seed_px, const cv::Rect& window, int min_area_px) const;

  cv::Mat labels_;
  std::vector<Component> components_;
  std::vector<unsigned char> keep_;
};

}  // namespace smc::segment
