// Model generation (report 3.4): from a person's silhouette and the depth look-up, the centre of mass as
// the waist (eq. 3.1, 3.2), the principal axes (eq. 3.3-3.7) of the whole, upper and lower body, the head
// along the upper-body axis minus its offset, the neck at 75 %, the feet (eq. 3.8, 3.9), the hips by scanning
// orthogonally to the axis with an inward offset, left/right from the movement direction, 3D for each joint,
// and the five model levels. An axis more than 25 degrees from vertical (turned by raised arms) is replaced by
// the lower body's axis or the vertical for the head and hip searches. Depth: the waist, the region's centre
// of mass rather than a surface point, takes the silhouette's disparity (robust, so speed is not the noise of
// one pixel); every other key point its own through the look-up (report 3.3); all are then moved back along
// their ray by joint_depth_offset_m, since joint centres lie inside the body, behind the surface that stereo sees.
// `auto` uses the highest level whose inputs are valid in the frame and never emits a joint it could not find.
// Thread-safety: const methods are safe from any thread.
#pragma once

#include <string>
#include <vector>

#include "core/direction.h"
#include "core/result.h"
#include "pose/left_right.h"
#include "segment/segmenter.h"
#include "stereo/depth_lookup.h"

namespace smc::pose {

struct PoseOptions {
  int model_level = 0;  // 0 = auto, else the highest level to build (1..6)
  // Neck at this fraction of the way from the waist to the head. The report's 75 % measures from the centre
  // of mass; from the hip joints (where the raised waist is) the shoulders' midpoint lies at about 70 %
  // (anthropometric ratios: hip 0.53, shoulder 0.81, head centre 0.935 of the height).
  double neck_ratio = 0.70;
  // Head centre below the silhouette's top (the crown or the head march's end), fraction of the body height:
  // 0.072 measured best of 0.065-0.08 on seeds 201-203 (at 0.08 stand-wave's waving hand was lost more often).
  double head_offset_ratio = 0.072;
  // The silhouette's top is moved onto the image's intensity edge within this many pixels inward (the SAD
  // window's half width and a little more: stereo fattening runs past the head into a plain or striped
  // background); 0 keeps the mask's top.
  int crown_edge_inset_px = 7;
  // Far away a dark, plain head top gets a disparity between the background's and the person's (the SAD window
  // mixes them), below the person's band, and the mask stops short of the head: 10 rows of a walker 5.7 m away on
  // walk-diagonal. The head is searched from above the rows over the crown whose disparity stays above the
  // background's by this share of the gap to the person's (pose_estimator.cpp, lost_crown_rows); 0: from the
  // mask's top.
  double lost_crown_share = 0.3;
  // Weight of the centroid of the silhouette's top blob (two head offsets high) against the top minus the
  // offset: the blob follows the head where the principal axis leaves it at its side.
  double head_blob_weight = 0.5;
  double min_elongation = 1.5;  // principal axis needs an elongated region (report 3.4)
  // Feet moved down by this fraction of the body height. The floor removal cuts the lowest 10-20 cm of a foot
  // standing on the floor (sole and floor share its disparity); the segmentation restores them for the feet
  // (segment::Silhouette::feet_mask), so 0. A silhouette without them (segment.restore_feet off) needs ~0.05.
  double foot_drop_ratio = 0.0;
  // The foot point is the centroid of the silhouette within foot_radius_ratio of the body height of the lowest
  // pixel farthest from the centre of mass (eq. 3.8, 3.9), only of its lowest foot_height_ratio rows: the
  // foot and ankle (the ankle-toe midpoint lies about half that above the sole), not the shin above them.
  double foot_radius_ratio = 0.09;
  double foot_height_ratio = 0.06;
  // Side views: the trailing foot's outermost pixel is its heel; the ankle-toe midpoint lies about 0.087 of
  // the height ahead of it, part of which the centroid recovers. The rest, moved ahead along the walk.
  double trailing_foot_ahead_ratio = 0.05;
  // Seen from the front or back (or standing), eq. 3.8/3.9 take each foot's outermost pixels, which the SAD window
  // fattens outward: the feet move toward each other by this share of the block size (stand-wave's feet were
  // 5.1 px too far out on seeds 201-203, 5.0 on 301-308). Not where the feet are too close together to be told
  // apart (under kMinFootSpreadRatio of the height): there both points may lie on one foot.
  double foot_inset_block_ratio = 0.5;
  double min_leg_ratio = 0.3;  // a foot must lie this far below the waist, fraction of the body height
  // Seen from the side, the silhouette's centre of mass lies below the hip joints (the spread legs widen the
  // lower body); when walking parallel to the camera it is raised along the axis by this fraction of the body
  // height. The head, feet and limbs are searched from this point; it is the waist when waist_height_ratio is 0
  // (and both 0 = the report's centre of mass everywhere).
  double waist_offset_ratio = 0.05;
  // The waist's (and the hip scan line's) row: this fraction of the stature down from the crown (the highest
  // row near the centroid's column) to the soles (the feet's restored rows). The hip joints lie at 0.53 of the
  // stature above the floor (Drillis and Contini); 0.473 measured on the synthetic scenarios (seeds 201-203:
  // 0.47 +- 0.03 of the mask's crown-to-sole height in every scenario, where the centroid scattered by 0.04
  // around a mean that depends on the view). 0 = the centroid above.
  double waist_height_ratio = 0.473;
  // Walking parallel to the camera the trunk leans forward, which puts the silhouette's centre of mass ahead of
  // the pelvis: the waist is moved back against the walking direction by this fraction of the body height.
  double waist_lean_ratio = 0.029;
  // The disparity map is the left image's: the background just left of the person is seen by the left camera only,
  // a strip (person's minus background's disparity) wide, and the SAD window gives much of it the person's
  // disparity. The silhouette's left edge is fattened more than its right, and the joints found from its centroid
  // and edges (waist, hips, knees, feet, hands) move right by this share of the strip's width (0: not moved).
  double occlusion_shift_ratio = 0.15;
  // Hips moved inward from the silhouette edge, fraction of the half width. Seen from the front the edge at the
  // hips is the hanging arm's, fattened by the SAD window: at 0.5 the hips were 3.5-4.5 px too far out on
  // walk-toward and walk-away (0.7 measured best of 0.35-0.9 on the synthetic scenarios at 320x240).
  double hip_inward_ratio = 0.7;
  double hip_inward_ratio_lateral = 0.85;  // the same when walking parallel to the camera (side view)
  // Joints lie behind the surface the camera sees: pushed back along the ray (hands, and every joint without
  // trunk_depth_from_torso; the trunk and the legs have their half depths and widths).
  double joint_depth_offset_m = 0.08;
  // Depth of the trunk's joints (head, neck, waist, hips, shoulders; pose/joint_depth.h): the interquartile mean
  // disparity of the torso's interior, moved back to the body's centre line by the trunk's half depth (seen from
  // the front) or half width (from the side), blended by the heading; hips and shoulders then their half width
  // (fractions of the person's height) toward or away from the camera.
  bool trunk_depth_from_torso = true;  // false: each joint its own disparity (report 3.3)
  // Middle fraction of each torso row used: the SAD window mixes the background into the row's ends. 0.5 left the
  // trunk's 3D error pooled over seeds 201-203 at 53.9 mm, 0.35 52.7 (the trunk ~7 mm nearer at every distance).
  double torso_inner_fraction = 0.35;
  // The centre line behind the surface seen from the front. Less than the synthetic pelvis's half depth (0.11 m):
  // at 0.10 the waist came out 21-38 mm too far from the front or back (stand-wave, walk-toward, walk-away on
  // seeds 201-203); at 0.08 the trunk's 3D error pooled 65.1 -> 64.2 mm there, 69.8 -> 68.3 on 301-308.
  double trunk_half_depth_m = 0.08;
  double trunk_half_width_m = 0.15;  // the same seen from the side
  // Seen from the side the near arm swings in front of the torso once a stride and pulls the torso's depth up to
  // 0.1 m toward the camera; the head, above the arms, is blended in with this weight times how much of the side
  // the camera sees (0: the torso alone), its centre head_half_width_m behind its surface (seen from the side).
  double head_depth_weight = 0.5;
  double head_half_width_m = 0.08;
  // The head's centre ahead of the neck's (fraction of the height) along the way the person faces: 2 cm, where the
  // centre of an upright head sits ahead of the base of the neck (the synthetic body's offset too); its depth
  // moves by that much toward the camera from the front, away from it from the back.
  double head_forward_ratio = 0.012;
  double hip_half_width_ratio = 0.05;  // hip joint from the midline, fraction of the height (0: no side offset)
  double shoulder_half_width_ratio = 0.105;
  double foot_band_ratio = 0.12;  // feet and knees: depth of their leg's band this long, fraction of body height
  // ... and this far each side of the leg's line (fraction of the height, at least a pixel): seen from the front the
  // legs merge in the mask and the middle of a row's run lies between them (0: that middle, as for the torso).
  double leg_band_half_width_ratio = 0.03;
  // The leg's band is its surface: feet and knees lie behind it by the leg's half depth seen from the front, half
  // width seen from the side (blended as the trunk's). Seen from the side the joint_depth_offset_m of 0.08 put them
  // 30-47 mm too far on seeds 201-203; the feet's 3D error (scenario mean) 151.7 -> 146.9 mm there, 147.2 -> 142.2 on
  // 301-308/101/102 (0.08 and 0.04), no scenario worse by more than a millimetre; knees 125 -> 119 mm.
  double leg_half_depth_m = 0.08;
  double leg_half_width_m = 0.04;
  // Walking toward or away from the camera the feet take the depth of their legs' classes in the lowest quarter of
  // the body (pose/leg_depth_split.h) instead of their shin bands, the far class to the foot nearer the far leg:
  // the feet's 3D error on walk-toward 289 -> 240 mm, walk-away 261 -> 231, tour 167 -> 162 (seeds 201-203;
  // 274 -> 235, 240 -> 208 and 161 -> 157 on 301-308/101/102), their pixels as found.
  bool feet_depth_from_leg_classes = true;
  // Walking toward the camera, when both foot points lie on the near foot and the far leg's class ends elsewhere,
  // one of them moves to the far leg's foot (pose/leg_depth_split.h, point_on_the_far_foots_place), before left and
  // right are told: the far foot, higher in the image and overlapped by the near leg, was missed. walk-toward on seeds
  // 201-203: feet 6.62 -> 5.92 px, 240 -> 229 mm, swaps 2.3 -> 0.9 %, frames with a joint over 20 px 5.9 -> 2.3 %;
  // tour 8.1 -> 7.5 % (301-308/101/102: 6.69 -> 6.05 px, 2.7 -> 2.1 %, 2.9 -> 1.5 %; tour 7.4 -> 7.1 %). Walking away
  // it swapped more feet (walk-away 4.1 -> 5.0 %, and 5.5 % measured again on 2026-12-25: there the leg classes put the
  // far class at the near leg's fattened edge). Both points within 0.08 or 0.16 body heights instead of
  // 0.12 left walk-toward's feet at 6.12 and 5.89 px; a far foot 0.1 instead of 0.05 from them gave 4.1 % of frames a
  // joint over 20 px instead of 2.3.
  bool far_foot_from_leg_classes = true;
  // The trunk's depth changes along it (camera pitch, the walker's lean): the slope from the torso's upper and
  // lower halves, limited to this tilt from the image plane (0: one depth for the whole trunk). Applied in
  // proportion to how much of the person's front the camera sees (pose/joint_depth.h, facing_fraction): from the
  // side the swinging arms cover the torso and the slope is noise; from the back the shoulder blades stand out
  // over the hollow of the lower back, and the slope put the head 42 mm too near walking away (seeds 201-203).
  // 12 degrees: a walker leans forward 2-4 degrees and the camera looks down by 2; beyond that the halves' slope is
  // their stereo noise (at 20 a standing person's largest trunk 3D error was 45 mm against 40 on seeds 201-203, 55
  // against 52 on 301-308/101/102). A sprinter leans 15-20 degrees: raise it for running.
  double max_trunk_tilt_deg = 12.0;
  // A foot point (ankle-toe midpoint) lies ahead of its shin by this fraction of the height: its depth moves by
  // the heading's depth part (a person without a heading is taken to face the camera).
  double foot_forward_ratio = 0.076;
  // A foot whose disparity is its leg's depth class (feet_depth_from_leg_classes) takes this share of the leg's
  // centre offset and of foot_forward_ratio: the class's region holds the shin and the foot itself (the heel seen from
  // the back, the toes and instep from the front), so its depth already lies part of the way to the foot point.
  // The full offsets put walk-away's planted foot 0.25-0.45 m too far on seed 201. At 0.5 the feet's 3D error went
  // walk-away 231 -> 219 mm, walk-toward 229 -> 223, tour 162 -> 157, turn 131 -> 127 (seeds 201-203), and 208 ->
  // 193, 226 -> 220, 155 -> 149, 125 -> 122 on 301-308/101/102; 0.35 and 0.65 measured within 3 mm of 0.5 on both.
  double leg_class_offset_share = 0.5;
  // Noise-aware model (report chapter 6, pose/frame_quality.h).
  double min_joint_confidence = 0.05;  // a joint (not the waist) less confident is not emitted; 0: every joint is
  double min_frame_quality = 0.0;      // auto: a frame of lower quality keeps only level 3; 0: never lowered
  // A silhouette cut by the view's edge and shorter than this (metres at its depth) is a limb reaching into view,
  // not a person: only its centre is kept (pose/frame_quality.h); 0: never.
  double min_cut_height_m = 1.0;
  int limb_history_frames = 30;         // frames of each joint's running limb length (median)
  double limb_tolerance_ratio = 0.5;    // relative deviation from the running length at which consistency is 0
  double full_disparity_density = 0.3;  // fraction of the mask with a disparity that scores 1
  double full_fill_ratio = 0.3;         // mask area over its box area that scores 1 (compactness)

  std::vector<std::string> validate() const;
};

// The left/right keepers of one person's feet and hips.
struct SideKeepers {
  SideKeeper feet, hips;
  HeadingTracker heading;
  void reset() {
    feet.reset();
    hips.reset();
    heading.reset();
  }
};

class PoseEstimator {
 public:
  explicit PoseEstimator(const PoseOptions& options);
  // sides: when given, keeps left and right consistent over time (left_right.h); one per tracked person.
  // left_gray: the rectified left image the silhouette was cut from (its intensity edges refine the head);
  // without it the mask alone is used.
  core::Skeleton estimate(const segment::Silhouette& person, stereo::DepthLookup& depth, core::Direction direction,
                          SideKeepers* sides = nullptr, const cv::Mat* left_gray = nullptr) const;
  const PoseOptions& options() const { return options_; }

 private:
  PoseOptions options_;
};

}  // namespace smc::pose
