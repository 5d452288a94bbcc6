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
// The continuity of a pair is certain when matching it the other way round costs this much more (body heights).
// At 0.1 the identity carried through frames where the feet are a few pixels apart (far away, or crossing) held
// against the votes after it: the swap rate pooled on seeds 201-203 was 4.80 % against 4.47 (301-308: 5.52
// against 5.09; 101/102: 4.00 against 3.84); at 0.3 the votes' noise swaps the feet instead.
constexpr double kContinuityScaleRatio = 0.2;
constexpr double kFacingVoteWeight = 2.0;  // the image order facing or backing the camera outweighs depth order
constexpr double kLateralScaleM = 0.1;     // separation along the left axis that is clear evidence
constexpr std::size_t kHeadingFrames = 15;
// Standing sways move the centre less; a walker travels this far in about 3 frames (1.2 m/s at 30 fps), so the
// first steps of a walk get their heading early. A single glitched centre does not pass: see robust_travel_m.
constexpr double kMinHeadingTravelM = 0.1;
// The median step needs at least this many steps: of two, one glitch would be the median.
constexpr std::size_t kMinHeadingSteps = 3;
// Before that, a walk toward or away from the camera tells which way the person faces after 2 steps: the centre
// travels this far along the depth, every step the same way (a glitch is one step, the others hardly move). Without it
// the feet's sides are a guess (facing the camera) for a track's first 4 frames, wrong for anyone walking away.
// A walker's first two steps from the silhouette's disparity cover 0.056-0.062 m on walk-away (the first step is
// short); a person standing still moved at most 0.014 m over two steady steps (stand-wave, 13 synthetic seeds).
// At 0.07, walk-away's first three frames had the shoulders and hands swapped (seeds 201-203).
constexpr double kMinEarlyTravelM = 0.045;
constexpr std::size_t kEarlySteps = 2;
// Along the depth means clearly so: a diagonal walk's first steps move as much across as along the depth, and taken
// for a walk away they gave it swaps (walk-diagonal on seeds 301-308, 15.3 -> 15.9 %, at a ratio of 1).
constexpr double kMinEarlyDepthToSideRatio = 2.0;
constexpr double kMinEarlyStepShare = 0.25;  // each step covers at least this share of the mean step
// A person's first box this close to the matchable area's left or right edge (a share of that area's width) has
// just come in: the segmentation trims a few pixels off the silhouette's edges, and a walker covers one or two
// more between frames. At 2 px instead, walk-right-left's swap rate was 5.1 % rather than 3.4 % (synthetic seeds
// 301-308 at 320x240): most of its first boxes were not taken as entering.
constexpr double kEntryEdgeShare = 0.03;
constexpr double kMaxEvidence = 1.2;  // capped, so that a wrong identity is outvoted within a few frames
// Assumed votes (standing, facing the camera) hold the evidence this low: the first measured vote, when the
// person starts walking, overrides them (about one weak vote; measured on walk-right-left's first frames).
constexpr double kMaxAssumedEvidence = 0.1;
constexpr double kVelocitySmoothing = 0.5;  // weight of the newest frame in each foot's image velocity
constexpr double kMaxFootStepRatio = 0.25;  // a swinging foot moves less per frame (body heights; ~4 m/s at 30 fps)
// The heading's chord over kHeadingFrames points where the person walked kChordLagFrames frames ago; in a turn the
// stride then leaks into the left axis. The heading is turned on by the smoothed turn rate: the part of the rate
// within a straight walk's noise (kTurnRateNoiseRad; walking straight, its magnitude's 90th percentile was 0.025 rad
// a frame on seeds 201-203) by kNoisyLagFrames only, the part beyond it, a turn, by the chord's whole lag. With 4
// frames for all of it, a half-circle turn's feet were swapped through much of its second half (turn's swap rate on
// seeds 201-203: 9.3 % against 7.9); with 7 for all of it, the noise swapped straight walks' feet (shadow's on
// seeds 301-308: 3.7 % against 2.8).
constexpr double kChordLagFrames = 7.0;
constexpr double kNoisyLagFrames = 4.0;
constexpr double kTurnRateNoiseRad = 0.03;
// A heading step no walker turns in one frame (a tight turn is 0.12 rad a frame) is the heading's source changing,
// the entering guess or the early heading replaced by the measured one: the turn rate starts again from zero. Taken
// for a turn, it set walk-diagonal's first frames' feet askew (its swap rate 13.7 % against 12.8 % on seeds 201-203).
constexpr double kMaxTurnStepRad = 0.4;
constexpr double kTurnRateSmoothing = 0.3;  // weight of the newest frame in the turn rate

// The vote of a pair's floor difference (candidate 0 minus 1, (x, z), depth part stretched) along the left axis.
// How far a floor difference ((x, z) of the camera frame) points along the person's left, (-heading_z, heading_x).
double along_left_m(const cv::Point2d& difference_xz, const cv::Point2d& heading_xz) {
  return difference_xz.dot(cv::Point2d(-heading_xz.y, heading_xz.x));
}

SideVote lateral_vote(const cv::Point2d& difference_xz, const cv::Point2d& heading_xz) {
  const double difference_m = along_left_m(difference_xz, heading_xz);
  SideVote vote;
  vote.left = difference_m >= 0 ? 0 : 1;
  vote.strength = std::tanh(std::abs(difference_m) / kLateralScaleM);
  vote.heading_xz = heading_xz;
  vote.difference_xz = difference_xz;
  return vote;
}

// The track's travel as its number of steps times its median step (per axis, x and z): walking moves the
// centre by about the same step every frame, a standing person's single glitch is one outlying step.
double robust_travel_m(const std::deque<cv::Point3d>& track) {
  const std::size_t steps = track.empty() ? 0 : track.size() - 1;
  if (steps < kMinHeadingSteps) return 0.0;
  // The track holds at most kHeadingFrames centres: fixed arrays, no allocation per frame.
  std::array<double, kHeadingFrames> dx{}, dz{};
  for (std::size_t i = 0; i < steps; ++i) {
    dx[i] = track[i + 1].x - track[i].x;
    dz[i] = track[i + 1].z - track[i].z;
  }
  const auto median = [steps](std::array<double, kHeadingFrames>& v) {
    std::sort(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(steps));
    const std::size_t mid = steps / 2;
    return steps % 2 == 1 ? v[mid] : 0.5 * (v[mid - 1] + v[mid]);
  };
  return static_cast<double>(steps) * std::hypot(median(dx), median(dz));
}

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
  const bool lateral = core::is_lateral(direction);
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
  if (direction == core::Direction::kStationary) {
    vote.strength *= kStationaryWeight;
    vote.assumed = true;
  }
  return vote;
}

SideVote heading_vote(const std::array<cv::Point3d, 2>& candidates_m, const cv::Point2d& heading_xz) {
  const cv::Point3d difference = candidates_m[0] - candidates_m[1];
  return lateral_vote({difference.x, kShinDepthStretch * difference.z}, heading_xz);
}

bool hands_contradict_their_labels(const std::array<cv::Point3d, 2>& hands_m, const cv::Point2d& heading_xz) {
  const cv::Point3d difference = hands_m[0] - hands_m[1];
  return along_left_m({difference.x, difference.z}, heading_xz) < -kHandDepthSwapM;
}

void HeadingTracker::observe(const cv::Point3d& com_m) {
  track_.push_back(com_m);
  while (track_.size() > kHeadingFrames) track_.pop_front();
  // The assumption covers the track's first frames only: by then a walker has a measured heading.
  if (track_.size() == kHeadingFrames) assumed_.reset();
}

void HeadingTracker::assume_entering(const cv::Rect& person_box, const cv::Rect& matchable) {
  const double tolerance_px = kEntryEdgeShare * matchable.width;
  if (person_box.x <= matchable.x + tolerance_px) {
    assumed_ = cv::Point2d(1.0, 0.0);
  } else if (person_box.x + person_box.width >= matchable.x + matchable.width - tolerance_px) {
    assumed_ = cv::Point2d(-1.0, 0.0);
  }
}

std::optional<cv::Point2d> HeadingTracker::heading() const {
  if (track_.size() < 2) return std::nullopt;
  const cv::Point2d travel(track_.back().x - track_.front().x, track_.back().z - track_.front().z);
  const double length = cv::norm(travel);
  if (length < kMinHeadingTravelM) return std::nullopt;
  // One glitched centre (a segmentation jump, a depth outlier) moves the chord as much as a few strides: the
  // travel must also hold for the typical frame's step, which a single jump does not change.
  if (robust_travel_m(track_) < kMinHeadingTravelM) return std::nullopt;
  return travel * (1.0 / length);
}

std::optional<cv::Point2d> HeadingTracker::early_depth_heading() const {
  if (track_.size() < kEarlySteps + 1) return std::nullopt;
  const double travel_z = track_.back().z - track_.front().z;
  const double travel_x = track_.back().x - track_.front().x;
  if (std::abs(travel_z) < kMinEarlyTravelM || std::abs(travel_z) < kMinEarlyDepthToSideRatio * std::abs(travel_x)) {
    return std::nullopt;
  }
  const double way = travel_z > 0 ? 1.0 : -1.0;
  const double least_step_m = kMinEarlyStepShare * std::abs(travel_z) / static_cast<double>(track_.size() - 1);
  for (std::size_t i = 0; i + 1 < track_.size(); ++i) {
    if ((track_[i + 1].z - track_[i].z) * way < least_step_m) return std::nullopt;
  }
  return cv::Point2d(0.0, way);
}

std::optional<cv::Point2d> HeadingTracker::measured_or_early_heading() const {
  if (const std::optional<cv::Point2d> walked = heading()) return walked;
  return early_depth_heading();
}

std::optional<cv::Point2d> HeadingTracker::side_heading() const {
  if (const std::optional<cv::Point2d> known = measured_or_early_heading()) return known;
  return assumed_;
}

void SideKeeper::reset() {
  evidence_ = 0.0;
  last_.reset();
  last_heading_rad_.reset();
  turn_rate_ = 0.0;
}

std::array<cv::Point2d, 2> SideKeeper::velocities() const {
  if (!last_) return {};
  return {last_->left_velocity, last_->right_velocity};
}

int SideKeeper::continued_left(const std::array<cv::Point2d, 2>& candidates, double height_px,
                               double& certainty) const {
  // Each foot where its own movement takes it: the swinging foot keeps going, the planted one stays.
  const cv::Point2d left = last_->left + last_->left_velocity;
  const cv::Point2d right = last_->right + last_->right_velocity;
  const double straight = cv::norm(candidates[0] - left) + cv::norm(candidates[1] - right);
  const double swapped = cv::norm(candidates[1] - left) + cv::norm(candidates[0] - right);
  // Feet close together (crossing) match either way: the identity then rests on the votes that follow.
  certainty = std::tanh(std::abs(straight - swapped) / std::max(1.0, kContinuityScaleRatio * height_px));
  return straight <= swapped ? 0 : 1;
}

SideVote SideKeeper::turned(const SideVote& vote) {
  if (vote.heading_xz == cv::Point2d()) {  // not a heading vote: the turn is not followed
    last_heading_rad_.reset();
    turn_rate_ = 0.0;
    return vote;
  }
  const double angle_rad = std::atan2(vote.heading_xz.y, vote.heading_xz.x);
  if (last_heading_rad_) {
    const double step_rad = std::remainder(angle_rad - *last_heading_rad_, 2.0 * CV_PI);
    turn_rate_ = std::abs(step_rad) > kMaxTurnStepRad
                     ? 0.0
                     : kTurnRateSmoothing * step_rad + (1.0 - kTurnRateSmoothing) * turn_rate_;
  }
  last_heading_rad_ = angle_rad;
  const double beyond_noise_rad = std::copysign(std::max(0.0, std::abs(turn_rate_) - kTurnRateNoiseRad), turn_rate_);
  const double now_rad =
      angle_rad + turn_rate_ * kNoisyLagFrames + beyond_noise_rad * (kChordLagFrames - kNoisyLagFrames);
  return lateral_vote(vote.difference_xz, {std::cos(now_rad), std::sin(now_rad)});
}

int SideKeeper::assign(const std::array<cv::Point2d, 2>& candidates, const SideVote& raw_vote, bool lateral,
                       double height_px) {
  const SideVote vote = turned(raw_vote);
  // Facing or backing the camera the image order is strong evidence; from the side the depth order is weaker.
  const double weight = lateral ? 1.0 : kFacingVoteWeight;
  int left = vote.left;
  if (!last_) {
    evidence_ = weight * vote.strength;
  } else {
    double certainty = 0.0;
    left = continued_left(candidates, height_px, certainty);
    evidence_ *= certainty;
    evidence_ += (vote.left == left ? 1.0 : -1.0) * weight * vote.strength;
    if (evidence_ < 0.0) {
      // The votes keep disagreeing with the identity carried over: it is the identity that is wrong.
      left = 1 - left;
      evidence_ = -evidence_;
    }
    evidence_ = std::min(evidence_, kMaxEvidence);
  }
  if (vote.assumed) evidence_ = std::min(evidence_, kMaxAssumedEvidence);
  const auto l = static_cast<std::size_t>(left);
  Labelled next{candidates[l], candidates[1 - l], {}, {}};
  if (last_) {
    // A jump beyond a foot's reach is a segmentation glitch, not movement: that foot then predicts standing.
    const double max_step_px = kMaxFootStepRatio * height_px;
    const auto smoothed = [max_step_px](const cv::Point2d& step, const cv::Point2d& velocity) {
      if (cv::norm(step) > max_step_px) return cv::Point2d();
      return step * kVelocitySmoothing + velocity * (1.0 - kVelocitySmoothing);
    };
    next.left_velocity = smoothed(next.left - last_->left, last_->left_velocity);
    next.right_velocity = smoothed(next.right - last_->right, last_->right_velocity);
  }
  last_ = next;
  return left;
}

}  // namespace smc::pose
