// Noise-aware model level (report chapter 6, future work): how good one frame's data is for model building,
// and how far each joint can be trusted, so that the model degrades gracefully instead of emitting a joint in
// the wrong place. Runs after the estimate and the tracker (pose/joint_tracker.h).
//
// The frame's measures, each in 0..1 (1 = as good as expected):
//   area         mask area against the person's running median area: min(a, m) / max(a, m), mapped so that
//                a ratio of 1 scores 1 and half (or double) scores 0; a sudden loss or gain of pixels means the
//                segmentation lost a limb or merged background;
//   compactness  mask area over its bounding box's area, over full_fill_ratio (capped at 1): a fragmented or
//                hollow mask fills less of its box;
//   disparity    fraction of the mask's pixels with a valid disparity, over full_disparity_density (capped);
//   consistency  mean over the joints compared with a prediction of 1 - min(1, innovation), the tracker's
//                Mahalanobis distance over its gate (a joint jumping away from its track is suspect);
//   limbs        mean of the joints' limb consistency (below);
//   in_view      1 - the fraction of the silhouette's height along the left, right or top edge of the area
//                where the matcher gives disparities (stereo::matchable_area): a person partly beyond it is cut
//                there, and every joint of the model comes from the part inside (the centroid, the axis and the
//                extremes all move with the cut).
// quality = the product of area, compactness, disparity and in_view (each a reason the silhouette may be wrong)
// times the mean of consistency and limbs (how well the joints agree with their history); unknown measures
// (no history yet) count as 1.
//
// A joint's limb consistency: its bone to its parent (foot to the waist, head to the neck, neck to the waist,
// knee to the hip, hand to the shoulder) in metres, as an image-plane length at the
// person's depth (the silhouette's disparity: a foot's own depth is the floor's), against the median of
// that length over the last limb_history_frames frames it was measured: 1 - min(1, |L - median| /
// (limb_tolerance_ratio * median)). A joint's confidence is its depth source's confidence as the tracker left
// it (scaled down with its innovation, pose/joint_tracker.h) times its limb consistency and in_view. The hips and
// shoulders have none (their offset from the waist or neck follows the silhouette's width, i.e. the view).
//
// Measured on /tmp/acca/table (issue 6): the depth-source part of the confidence does not predict a pixel
// error, and most feet more than 20 px off are left/right swaps, which no length shows; so the default
// thresholds only drop what is clearly wrong (a bone far from its running length, a collapsed frame).
//
// A person cut by the edge (in_view < 1) whose silhouette is shorter than min_cut_height_m at its depth is a limb
// reaching into view (the arm swung ahead of a walker coming in, the trailing arm of one leaving): the head, the
// feet and the rest of the model would come from an arm, so the frame keeps only level 1 (the centre), whatever
// level was asked for. Measured on tour (seeds 201-203): such slivers are 0.3-0.85 m tall, a walker cut by the
// edge with the trunk in view 1.2 m or more.
//
// Then: a joint (not the waist, which every level has) whose confidence is under min_joint_confidence is not
// emitted (the level stays: its other joints are kept); in auto mode (model_level 0) a frame whose quality is
// under min_frame_quality keeps only the level-3 model (head, neck, waist, and the lower end from the
// silhouette).
// Thread-safety: not thread-safe (keeps the running estimates); one per tracked person.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <deque>

#include "core/result.h"
#include "pose/pose_estimator.h"
#include "segment/segmenter.h"
#include "stereo/rectification.h"
#include "stereo/stereo_options.h"

namespace smc::pose {

// One frame's measures (see above), each 0..1; NaN when not measurable yet (no history).
struct FrameMeasures {
  double area = core::kNaN;
  double compactness = core::kNaN;
  double disparity = core::kNaN;
  double consistency = core::kNaN;
  double limbs = core::kNaN;
  double in_view = core::kNaN;
};

// The combination documented above; NaN measures count as 1.
double combined_quality(const FrameMeasures& measures);
// Fraction of the mask's non-zero pixels whose CV_16S fixed-point disparity is at least min_valid16.
double disparity_density(const cv::Mat& disparity16, const cv::Mat& mask, int min_valid16);
// 1 when value equals reference, falling linearly to 0 at half or double of it.
double ratio_score(double value, double reference);
// The longest stretch (pixels) of the mask within bbox along the left, right or top edge of matchable: the rows
// (or, at the top, the columns) whose mask reaches within a pixel of that edge.
int cut_off_px(const cv::Mat& mask, const cv::Rect& bbox, const cv::Rect& matchable);
// 1 - min(1, |length - reference| / (tolerance * reference)); 1 when reference is not positive.
double length_consistency(double length, double reference, double tolerance);

class FrameQuality {
 public:
  // geometry: of the pixels the skeleton is in; it must outlive this object.
  FrameQuality(const PoseOptions& options, const stereo::StereoOptions& stereo,
               const stereo::RectifiedGeometry& geometry);

  // Scores the frame, fills skeleton.quality and the joints' confidences, drops the joints under the
  // confidence threshold and lowers the level as described above. A gap in time_s longer than
  // kMaxGapS (or going back) restarts the running estimates.
  FrameMeasures apply(core::Skeleton& skeleton, const segment::Silhouette& person, const cv::Mat& disparity16,
                      double time_s);
  void reset();

  static constexpr double kMaxGapS = 0.5;

 private:
  double limb_length_m(const core::Skeleton& skeleton, core::Keypoint joint, double depth_m) const;
  double score_limbs(core::Skeleton& skeleton, double depth_m);
  void choose_level(core::Skeleton& skeleton, const segment::Silhouette& person, double quality) const;

  PoseOptions options_;
  stereo::StereoOptions stereo_;
  int min_valid16_ = 1;
  const stereo::RectifiedGeometry& geometry_;
  std::deque<double> areas_;
  std::array<std::deque<double>, core::kJointCount> lengths_;
  bool has_time_ = false;
  double last_time_s_ = 0;
};

}  // namespace smc::pose
