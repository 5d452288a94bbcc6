// Seen from the front or the back the legs overlap in the image and a foot's shin band (pose/joint_depth.h) often
// lies on the other leg: the SAD window spreads the near leg's disparity over the far one, and eq. 3.8/3.9 or the
// gap split put the far foot's tip on the near foot. Both feet then take the near leg's depth, one stride (0.3-0.7
// m) off for the far one. The stereo data still tells the legs apart: the disparities of the lowest quarter of the
// body (shins and feet) fall into a near and a far class, split here at Otsu's threshold (cv::threshold); each
// class's largest connected region (cv::connectedComponentsWithStats) is a leg, and gives its disparity and the
// middle of its lowest row, where its foot is.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <optional>

#include "stereo/depth_lookup.h"

namespace smc::pose {

struct LegDepthOptions {
  // Below this the classes are one leg's noise (the matcher steps in 1/16 px; at the synthetic rig 0.15 px is 0.15
  // m at 5.5 m): on seeds 201-203 and 301-308/101/102, 0.5 left walk-away's feet 15-16 mm farther off than 0.15, 0.15
  // and 0 measured the same.
  double min_separation_px = 0.15;
  double min_share = 0.15;  // of the band's valid disparities, in the smaller class
  int min_samples = 40;     // valid disparities in the band
};

struct LegDepthClasses {
  double far_disparity_px = 0, near_disparity_px = 0;  // interquartile means of each leg's region
  cv::Point far_foot, near_foot;                       // the middle of each region's lowest row
};

// The legs' classes over the rows of the lowest quarter of the body (height_px) at the bottom of bbox, from
// first_row on, from the mask's (CV_8U) pixels with a valid disparity in depth's map (of the mask's size); none when
// the band's disparities do not form two classes as options require.
std::optional<LegDepthClasses> leg_depth_classes(const cv::Mat& mask, const cv::Rect& bbox,
                                                 const stereo::DepthLookup& depth, int first_row, double height_px,
                                                 const LegDepthOptions& options = {});

// The disparities of two feet (pixels, in any order): the far class's for the foot whose column lies nearer the far
// region's foot than the near region's (more so than the other foot's), the near class's for the other. By column:
// a foot's tip can lie on the other foot's lowest rows, not beside it.
std::array<double, 2> depth_ordered_disparities(const LegDepthClasses& classes, const std::array<cv::Point2d, 2>& feet);

// Walking toward the camera the far foot, higher in the image and overlapped by the near leg, is often missed: both
// foot points (any order) lie on the near foot, within kOneFootPointsRatio body heights of each other, while the far
// leg's region ends at least kOtherFootRatio away from both. Then the index of the point to move to the far leg's
// foot: the one farther from the near leg's foot; else none.
inline constexpr double kOneFootPointsRatio = 0.12;
inline constexpr double kOtherFootRatio = 0.05;
std::optional<std::size_t> point_on_the_far_foots_place(const LegDepthClasses& classes,
                                                        const std::array<cv::Point2d, 2>& feet, double height_px);

}  // namespace smc::pose
