#include "pose/left_right.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "stereo/matcher.h"

namespace smc::pose {
namespace {

constexpr int kFacingCameraLeft = 1;  // facing the camera, the person's left is at larger image x
constexpr double kMinDisparityDifferencePx = 1.0 / stereo::kDisparityScale;
constexpr double kDepthScalePx = 0.4;           // a disparity difference of this much is clear evidence
constexpr double kSeparationScaleRatio = 0.08;  // an image separation of this much (body heights) is clear
constexpr double kStationaryWeight = 0.3;       // facing the camera is only assumed when standing
// Candidates closer than this in x (body heights) are crossing (the heel of one foot, the toe of the other);
// they have crossed once farther apart than kCrossedRatio.
constexpr double kCrossingRatio = 0.15, kCrossedRatio = 0.2;
constexpr double kLateralScaleM = 0.1;  // separation along the left axis that is clear evidence
constexpr std::size_t kHeadingFrames = 15;
constexpr double kMinHeadingTravelM = 0.15;
constexpr double kCarryOver = 0.5;    // weight of the last stretch's evidence as the next one's prior
constexpr double kMaxEvidence = 3.0;  // the prior is capped, so that a wrong stretch is soon outvoted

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

SideVote side_vote(core::Direction direction, double disparity_difference_px, double separation_px, double height_px) {
  const bool lateral = direction == core::Direction::kLeftToRight || direction == core::Direction::kRightToLeft;
  SideVote vote;
  if (lateral) {
    if (!std::isfinite(disparity_difference_px) || std::abs(disparity_difference_px) < kMinDisparityDifferencePx) {
      vote.left = left_candidate(direction, kUnknownSide);
      return vote;  // no strength: the facing-the-camera fallback is a guess
    }
    vote.left = left_candidate(direction, disparity_difference_px > 0 ? 0 : 1);
    vote.strength = std::tanh(std::abs(disparity_difference_px) / kDepthScalePx);
    return vote;
  }
  vote.left = left_candidate(direction, kUnknownSide);
  const double scale_px = std::max(1.0, kSeparationScaleRatio * height_px);
  vote.strength = std::tanh(separation_px / scale_px);
  if (direction == core::Direction::kStationary) vote.strength *= kStationaryWeight;
  return vote;
}

SideVote heading_vote(const std::array<cv::Point3d, 2>& candidates_m, const cv::Point2d& heading_xz) {
  const cv::Point2d left_axis(-heading_xz.y, heading_xz.x);
  const auto along = [&](const cv::Point3d& p) { return p.x * left_axis.x + p.z * left_axis.y; };
  const double difference_m = along(candidates_m[0]) - along(candidates_m[1]);
  return {difference_m >= 0 ? 0 : 1, std::tanh(std::abs(difference_m) / kLateralScaleM)};
}

void HeadingTracker::observe(const cv::Point3d& com_m) {
  track_.push_back(com_m);
  while (track_.size() > kHeadingFrames) track_.pop_front();
}

std::optional<cv::Point2d> HeadingTracker::heading() const {
  if (track_.size() < 2) return std::nullopt;
  const cv::Point2d travel(track_.back().x - track_.front().x, track_.back().z - track_.front().z);
  const double length = cv::norm(travel);
  if (length < kMinHeadingTravelM) return std::nullopt;
  return travel * (1.0 / length);
}

void SideKeeper::reset() {
  evidence_ = 0.0;
  crossing_ = false;
}

int SideKeeper::assign(const std::array<cv::Point2d, 2>& candidates, const SideVote& vote, bool lateral,
                       double height_px) {
  const double toward_zero = vote.left == 0 ? vote.strength : -vote.strength;
  if (!lateral) {
    // The image order decides; the sum restarts so that a turn into a side view starts from this frame.
    evidence_ = toward_zero;
    crossing_ = false;
    return vote.left;
  }
  const double separation_px = std::abs(candidates[1].x - candidates[0].x);
  if (!crossing_ && separation_px < kCrossingRatio * height_px) crossing_ = true;
  if (crossing_ && separation_px > kCrossedRatio * height_px) {
    crossing_ = false;
    evidence_ = -kCarryOver * std::clamp(evidence_, -kMaxEvidence, kMaxEvidence);
  }
  // While crossing, the order changes somewhere in the stretch: this frame's own evidence, nothing summed.
  if (crossing_) return vote.strength > 0 || evidence_ == 0.0 ? vote.left : (evidence_ > 0 ? 0 : 1);
  evidence_ += toward_zero;
  if (evidence_ == 0.0) return vote.left;
  return evidence_ > 0 ? 0 : 1;
}

}  // namespace smc::pose
