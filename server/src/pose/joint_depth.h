// Depth of the joints from many interior pixels of the body part each belongs to (issue 6), instead of the
// disparity at the joint's own pixel: most joints lie on the silhouette's edge (head top, feet, hips at the
// sides), where the SAD window fattens the foreground and one pixel of disparity is ~0.4 m at 4 m.
// Trunk joints (head, neck, waist, hips, shoulders) take the trunk's centre line: the interquartile mean
// disparity of the torso's interior (neck to waist, middle of each row), moved back from the surface by the
// trunk's half depth seen from the front or half width seen from the side (the support of an ellipse along the
// ray, blended by the heading), its depth sloping along the trunk as its upper and lower halves say (camera pitch,
// lean) where the camera sees the person's front, up to the neck (the head takes the line at the neck's row and its
// centre's offset ahead of the neck along the way the person faces); seen from the side, the head's band (above the
// swinging arms, which pass in front of the torso once a stride) is blended in (PoseOptions::head_depth_weight); hips
// and shoulders then move by their half width along the person's left axis (the near side toward the camera), in
// depth and across the image from the centre line at the waist and the neck (side_joint_pixel). Feet and
// knees take the band of their own leg above (around) them, a strip along the leg's line, pushed back by the leg's
// half depth or half width (blended by the heading as the trunk's), a foot also by its length ahead of the shin
// along the heading (walking toward or away, a foot's disparity is its leg's depth class instead,
// pose/leg_depth_split.h, pushed by PoseOptions::leg_class_offset_share of both offsets). Hands keep their own
// disparity (they swing). Thread-safety: immutable after construction.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <optional>

#include "core/direction.h"
#include "core/keypoints.h"
#include "pose/pose_estimator.h"
#include "stereo/depth_lookup.h"

namespace smc::pose {

// What one skeleton's depth model is built from (pixels of the rectified left image).
struct TrunkInputs {
  std::optional<cv::Point2d> neck;  // the torso band runs from the neck to the waist; without a neck: none
  std::optional<cv::Point2d> head;  // the head's band runs from above its centre to the neck
  cv::Point2d waist;
  cv::Point2d com;                 // centre of mass: the feet's band runs toward it
  double height_px = 0;            // the person's height in the image
  double person_disparity_px = 0;  // the silhouette's robust disparity: used when the torso has none
  core::Direction direction = core::Direction::kStationary;
  std::optional<cv::Point2d> heading_xz;  // unit travel direction on the floor (camera x, z)
  // The left and right foot's disparity from their legs' depth classes (pose/leg_depth_split.h), seen from the
  // front or back; without one a foot takes its shin's band.
  std::array<std::optional<double>, 2> feet_disparity_px{};
};

// The depth behind a body part's surface of its centre line along the viewing ray: the support of an ellipse of
// half depth (front to back) and half width (left to right) in the direction of the ray, the heading giving it.
double centre_offset_m(double half_depth_m, double half_width_m, const TrunkInputs& trunk);
// That of the trunk (PoseOptions::trunk_half_depth_m, trunk_half_width_m) and of a leg (leg_half_depth_m,
// leg_half_width_m: from its band's surface to its axis).
double trunk_centre_offset_m(const PoseOptions& options, const TrunkInputs& trunk);
double leg_centre_offset_m(const PoseOptions& options, const TrunkInputs& trunk);
// How frontal the view is: 1 seen from the front or back, 0 from the side (|heading z|, else the direction).
double frontal_fraction(const TrunkInputs& trunk);
// How much of the person's front the camera sees: 1 walking toward it, 0 from the side or the back (-heading z,
// at least 0); without a heading 0 walking across, else 1 (a standing person is taken to face the camera).
double facing_fraction(const TrunkInputs& trunk);

class JointDepth {
 public:
  JointDepth(const PoseOptions& options, const stereo::DepthLookup& depth, const TrunkInputs& trunk);

  // The 3D point of joint k at pixel from its body part; nullopt when the model has none for it (hands, or no
  // disparity in the part): then the joint takes its own look-up.
  std::optional<cv::Point3d> point_of(core::Keypoint k, const cv::Point2d& pixel) const;
  // Where hip or shoulder k lies in the image by the trunk's model: the centre line at the waist (the neck) moved by
  // the joint's half width along the person's left axis, at the joint's own depth. Seen from the side the
  // silhouette's edges say nothing about these joints, which project near the centre line's column and apart only
  // by perspective; seen from the front the half width matches the edges and is steadier. pixel itself for other
  // joints, without a heading (standing: which side is nearer is unknown) or without a depth.
  cv::Point2d side_joint_pixel(core::Keypoint k, const cv::Point2d& pixel) const;
  // Depth (z, metres) of the trunk's centre line at the middle of the torso; nullopt without a disparity.
  std::optional<double> centre_depth_m() const { return centre_depth_m_; }
  // Change of the centre line's depth per image row downward (metres per pixel).
  double depth_slope_m_per_px() const { return slope_m_per_px_; }

 private:
  double signed_half_width_m(core::Keypoint k) const;  // a left/right trunk joint's offset along the left axis
  double side_offset_m(core::Keypoint k) const;        // its z part
  double forward_offset_m(core::Keypoint k) const;     // z offset of the head ahead of the neck
  double trunk_height_m() const;                       // the body's height at the centre line's depth (set)
  std::optional<double> leg_depth_m(core::Keypoint k, const cv::Point2d& pixel) const;
  // The disparity of the leg's band from `from` to `to` (PoseOptions::leg_band_half_width_ratio).
  std::optional<double> leg_band_disparity(const cv::Point2d& from, const cv::Point2d& to) const;

  const PoseOptions& options_;
  const stereo::DepthLookup& depth_;
  TrunkInputs trunk_;
  std::optional<double> centre_depth_m_;
  double centre_row_px_ = 0;  // the image row centre_depth_m_ belongs to
  double slope_m_per_px_ = 0;
};

}  // namespace smc::pose
