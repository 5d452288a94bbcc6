#include "pose/left_right.h"

#include <cmath>
#include <optional>

#include "stereo/matcher.h"

namespace smc::pose {
namespace {

constexpr int kFacingCameraLeft = 1;  // facing the camera, the person's left is at larger image x
constexpr double kMinDisparityDifferencePx = 1.0 / stereo::kDisparityScale;

}  // namespace

int farther_candidate(const stereo::DepthLookup& depth, const cv::Point2d& candidate0, const cv::Point2d& candidate1,
                      int radius_px) {
  // roi_average is const and uncounted: a comparison is not a key point's depth look-up.
  const std::optional<double> d0 = depth.roi_average(candidate0, radius_px);
  const std::optional<double> d1 = depth.roi_average(candidate1, radius_px);
  if (!d0 || !d1 || std::abs(*d0 - *d1) < kMinDisparityDifferencePx) return kUnknownSide;
  return *d0 < *d1 ? 0 : 1;
}

int left_candidate(core::Direction direction, int farther) {
  switch (direction) {
    case core::Direction::kFrontToBack:
      return 0;
    case core::Direction::kLeftToRight:
      return farther == kUnknownSide ? kFacingCameraLeft : farther;
    case core::Direction::kRightToLeft:
      return farther == kUnknownSide ? kFacingCameraLeft : 1 - farther;
    case core::Direction::kBackToFront:
    case core::Direction::kStationary:
      break;
  }
  return kFacingCameraLeft;
}

}  // namespace smc::pose
