// The person's own left and right (report 3.4, model levels 4 and 5, and 5.3) from the movement direction,
// for a pair of side candidates (feet or hips), index 0 at the smaller image x and index 1 at the larger:
// - back_to_front (toward the camera) and stationary (assumed facing the camera): the left is at larger x;
// - front_to_back (away, back to the camera): the left is at smaller x;
// - left_to_right (moving to +x): the person's left side faces away from the camera, so the candidate farther
//   from the camera (smaller disparity) is the left one;
// - right_to_left: the farther one is the right one ("the furthest foot away would be considered the right").
// When the depths cannot tell the two apart, the lateral cases fall back to the facing-the-camera rule.
// SideKeeper makes the assignment hold over time: one frame's rule is evidence with a strength (how far apart
// the depths or the image positions are), not the answer. The identity of each foot is carried from frame to
// frame by nearest-neighbour matching of the pair (the planted foot does not move, the swinging one moves a
// little per frame), so a foot keeps its side where the feet cross and change their image order; the frames'
// votes are summed (capped at kMaxEvidence) for that carried identity and, once they outweigh it, it is
// swapped. Where the feet are close together the matching is uncertain and the sum is damped, so the votes
// right after a crossing decide. Facing or backing the camera the image order weighs more than depth order.
// The matching predicts each foot from its own smoothed image velocity: where the swinging foot passes the
// planted one, the nearest positions of the last frame would hand its label to the planted foot. In a turn the
// heading lags (it is a chord over the last frames): the keeper turns it on by the turn rate before it votes.
// Thread-safety: the functions are stateless; SideKeeper is not thread-safe.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <deque>
#include <optional>

#include "core/direction.h"
#include "stereo/depth_lookup.h"

namespace smc::pose {

inline constexpr int kUnknownSide = -1;
// Stereo compresses the depth difference of two nearby shins (the correlation window spans both legs): the
// heading vote stretches it back by this much. On a diagonal the stride runs along the depth, and a compressed
// depth difference would leak it into the left axis (fitted on walk-diagonal and tour: their shins' depth
// differences come out at about 2/3 of the true ones). heading_vote cannot tell shins from hips, so the hips'
// votes are stretched too, which they do not need.
inline constexpr double kShinDepthStretch = 1.5;

// Index (0 or 1) of the candidate farther from the camera: the smaller mask-aware ROI-average disparity
// within radius_px; kUnknownSide when either has no disparity or they differ by less than 1/16 pixel.
int farther_candidate(const stereo::DepthLookup& depth, const cv::Point2d& candidate0, const cv::Point2d& candidate1,
                      int radius_px);

// Index (0 or 1) of the person's left candidate; farther: result of farther_candidate (used when lateral).
int left_candidate(core::Direction direction, int farther);

// One frame's vote: which candidate (0 or 1) is the left, with a strength in [0, 1] (0: no information).
struct SideVote {
  SideVote() = default;
  SideVote(int left_candidate, double vote_strength) : left(left_candidate), strength(vote_strength) {}

  int left = 1;
  double strength = 0.0;
  // The facing-the-camera assumption of a standing person, not a measurement: the keeper holds its evidence
  // low, so that the first measured vote (a heading once the person walks) decides at once.
  bool assumed = false;
  // A heading vote's geometry (zero for the other votes): the heading it was taken along, and candidate 0
  // minus candidate 1 on the floor ((x, z) of the camera frame, the depth part stretched).
  cv::Point2d heading_xz, difference_xz;
};

// The vote of the rules above. disparity_difference_px: disparity of candidate 1 minus candidate 0 (NaN when
// unknown); separation_px: image distance between the candidates; height_px: the body height.
SideVote side_vote(core::Direction direction, double disparity_difference_px, double separation_px, double height_px);

// The vote from the heading (the horizontal unit direction of walking, (x, z) of the camera frame): the
// person's left points along (-heading_z, heading_x), so the candidate farther along it is the left one. The
// report's four rules are its special cases (walking right: the farther foot; away: the smaller x; ...), and
// it holds in between, on a diagonal, where the stride runs along the depth and the depth rule fails.
// candidates_m: the candidates in the camera frame; strength from their separation along the left axis.
// The depth difference is stretched by kShinDepthStretch first.
SideVote heading_vote(const std::array<cv::Point3d, 2>& candidates_m, const cv::Point2d& heading_xz);

// The hands' own depths overrule the arm model (pose/limb_finders.h) only when they put its left hand this far
// to the right of its right hand, across the walking direction: the hands hang about 0.4 m apart, and a hand's
// depth, read at the silhouette's edge, is noisy (at 0.3 m more frames had a joint over 20 px on the synthetic
// seeds 201-203 and 301-308, at 0.5 m fewer).
inline constexpr double kHandDepthSwapM = 0.5;

// Whether the hands labelled (left, right), hands_m in the camera frame, lie the wrong way round along the
// person's left, (-heading_z, heading_x) on the floor, by more than kHandDepthSwapM.
bool hands_contradict_their_labels(const std::array<cv::Point3d, 2>& hands_m, const cv::Point2d& heading_xz);

// The heading from the centre of mass over the last frames; none while the person moves less than
// kMinHeadingTravelM over them (standing), measured both as the chord and as the median step times the steps
// (at least 3): a single glitched centre moves the chord, not the median step.
// Until it has measured one, an assumed heading stands in: a person first seen cut by the view's left or right
// edge is walking in (assume_entering), so for the first frames of the track, before the centre has travelled
// far enough, the feet are told apart along the heading into the view instead of by a facing-the-camera guess.
// The assumption ends when the track is full (kHeadingFrames): a walker has a measured heading by then, a person
// standing at the edge none, and one who walked in and stops later is standing.
class HeadingTracker {
 public:
  void observe(const cv::Point3d& com_m);
  // The measured heading, for everything that needs to know where the person walks.
  std::optional<cv::Point2d> heading() const;
  // Before a heading is measured: toward or away from the camera ((0, -1) or (0, 1)) when the centre has moved
  // steadily along the depth over the track's first steps, for side_heading.
  std::optional<cv::Point2d> early_depth_heading() const;
  // The measured heading, else the early one, else the assumed one: for the feet's left/right votes, which
  // otherwise guess, and for the trunk's depth model (pose/joint_depth.h), which otherwise takes a walker entering
  // the view to face the camera.
  std::optional<cv::Point2d> side_heading() const;
  // The measured heading, else the early one: for the hips' votes (and the shoulders, which take the hips'
  // sides), and for how the legs are seen (walking away near the camera they are split at their gap). Walking away, the
  // facing-the-camera guess swapped them until the heading was measured (walk-away's shoulders 4.43 -> 4.17 px on seeds
  // 201-203); the entering assumption made them worse from the side (shoulders 3.49 -> 3.73 px on walk-left-right).
  std::optional<cv::Point2d> measured_or_early_heading() const;
  bool empty() const { return track_.empty(); }
  // person_box: the person's first box; matchable: where the matcher gives disparities (stereo::matchable_area).
  void assume_entering(const cv::Rect& person_box, const cv::Rect& matchable);
  void reset() {
    track_.clear();
    assumed_.reset();
  }

 private:
  std::deque<cv::Point3d> track_;
  std::optional<cv::Point2d> assumed_;
};

class SideKeeper {
 public:
  // candidates: index 0 at smaller image x. Returns the index of the person's left candidate.
  int assign(const std::array<cv::Point2d, 2>& candidates, const SideVote& vote, bool lateral, double height_px);
  void reset();
  // Evidence (>= 0) that the identity carried over from the last frame is right; for tests.
  double evidence() const { return evidence_; }
  // Each foot's smoothed image velocity (left, right as assigned last; pixels per frame); zero before a frame.
  std::array<cv::Point2d, 2> velocities() const;

 private:
  struct Labelled {
    cv::Point2d left, right;
    cv::Point2d left_velocity, right_velocity;  // image pixels per frame, smoothed
  };
  // The candidate that continues the last frame's left (matching of the pair to where each foot's velocity
  // takes it), and how certain the matching is, in [0, 1].
  int continued_left(const std::array<cv::Point2d, 2>& candidates, double height_px, double& certainty) const;

  // A heading vote taken again along the heading where the turn has taken the person by now.
  SideVote turned(const SideVote& vote);

  double evidence_ = 0.0;
  std::optional<Labelled> last_;
  std::optional<double> last_heading_rad_;
  double turn_rate_ = 0.0;  // radians per frame, smoothed
};

}  // namespace smc::pose
