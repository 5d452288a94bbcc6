// The limb joints of model level 6 (report chapter 6, future work: "estimating other parts of the body such as
// knees, shoulders and hands"), found on the silhouette mask from the level-5 joints with the same kind of
// constraints as report 3.4 (image y grows downward; "across" is the body's up direction turned by 90 degrees):
// - knees: at knee_height_ratio of the body's height above the silhouette's lowest row (the knee joint lies at
//   0.285 of the height standing and a little higher with the knee bent: knee_height_ratio_walking once the
//   person has a heading), where the line from the leg's hip to its foot crosses that height, moved onto the
//   medial line of the leg's silhouette run across the body there, or inside the run's nearer edge (by the
//   edge's fattening and knee_inset_ratio) when both legs form one wide run;
// - shoulders: at the neck's height, the silhouette's edges on either side moved inward by the shoulder's
//   radius (a fraction of the height), and seen from the side (where those edges are the chest and the back)
//   by the edge's fattening too; an edge farther than a front view allows is an arm held out and takes the
//   other side's width;
// - hands: in the band of heights where hanging or swinging hands are (measured in the body's height, or the
//   height the neck's over the floor gives when a raised arm stretches the silhouette), the silhouette's
//   outermost distance on each side of the body's axis, at the lowest pixel of that outer edge (within its
//   raggedness), moved inward by half a hand and the edge's fattening (half of it seen from the front, where the
//   edge-on hand fattens less) and, seen from the side, up by part of it; an edge within the trunk's own half
//   width is the trunk's, the hand being over or behind it: half way to the axis. A hand raised above the
//   shoulders is the highest pixel of its own piece of the silhouette there (apart from the head's), moved down
//   the arm onto the hand's centre; a hand held out sideways between there and the band is the end of the arm
//   (the outermost pixels of those rows, well beyond the shoulders and the band's edge), moved in onto its centre.
// Left and right follow the level-5 labels: knees those of their feet, shoulders those of the hips; hands where
// the arm model puts them: out on the person's side by the shoulders' separation (read from the hips' order and
// the heading) and forward with the other side's foot (the arm swings with the opposite leg), which decides seen
// from the side, the lateral terms deciding from the front or back, and both on a diagonal.
// Thread-safety: stateless functions.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace smc::pose {

struct LimbOptions {
  double knee_height_ratio = 0.29;  // knee above the lowest row, body heights
  // The same walking (with a heading): the swinging knee is bent and the crown lower. At 0.29 the knees were
  // 1.5-3.6 px low on every walk; 0.31 (of 0.29-0.32, on seeds 201-203) took their error from 5.15 to 4.26 px
  // there, 4.69 -> 4.16 on seeds 301-308; standing, 0.31 put them 1.2 px farther off than 0.29.
  double knee_height_ratio_walking = 0.31;
  double max_leg_width_ratio = 0.11;  // a wider run across the knee height holds both legs, body heights
  // Knee centre inside a two-leg run's edge beyond the edge's fattening, body heights (fitted on the synthetic
  // scenarios at 320x240 and 640x480; the knee's half width is about 0.03).
  double knee_inset_ratio = 0.06;
  // The silhouette's edge lies outside the body by about half the SAD window (4 px for 9x9) and the closing's
  // radius (2 px): in pixels at any image size, so not a fraction of the height.
  double edge_fattening_px = 6.0;
  double shoulder_inset_ratio = 0.04;     // shoulder joint inside the silhouette edge at the neck, body heights
  double shoulder_max_half_ratio = 0.17;  // a wider half width at the neck is an arm held out, body heights
  double shoulder_band_ratio = 0.02;      // rows above and below the neck searched for the widest, body heights
  double hand_top_ratio = 0.22;           // the hand band starts this far below the neck, body heights
  double hand_bottom_ratio = 0.42;        // and ends this far below it
  double hand_inset_ratio = 0.025;        // hand centre inside its outermost pixel, body heights
  double min_hand_reach_ratio = 0.03;     // a hand lies at least this far beside the body's axis, body heights
  // Band pixels this close to the outermost one's distance from the axis belong to the same outer edge (the
  // fattened edge is ragged by about half the 9x9 SAD window), pixels.
  double hand_edge_tolerance_px = 4.0;
  // Seen from the side, the hand's centre lies this share of edge_fattening_px above the band's lowest outer
  // pixel (the swung hand's fattened lower edge; fitted on the synthetic walks at 320x240).
  double hand_side_lift_share = 0.5;
  // A band edge no farther than this from the body's axis is the trunk's own (half its depth, 0.06, or half its
  // width, 0.1, plus the edge's fattening and half a hand): that hand is over or behind the trunk, body heights.
  double hand_over_trunk_ratio = 0.17;

  // Messages naming field, range and value: "pose.limbs.knee_height_ratio must be in [0.1, 0.5], got 2".
  std::vector<std::string> validate() const;
};

// The level-5 model a level-6 search starts from; pairs are (person's left, person's right).
struct LimbInputs {
  cv::Point2d waist, neck, head;
  std::array<cv::Point2d, 2> hips, feet;
  double height_px = 0.0;  // the body's extent along its axis
  // How much of the view is from the side, 0..1: x^4 of the unit heading on the floor (1 walking parallel to
  // the camera, 0 toward or away; the fourth power because on a diagonal the edges at the neck are still mostly
  // the shoulders', fitted on walk-diagonal); without a heading 1 or 0 from the direction class (walking
  // parallel to the camera or not).
  double side_share = 0.0;
  // The person's walking direction on the floor, a unit (x, z) vector in the camera's frame (x along the image's
  // columns, z away from the camera); nullopt before the track has one.
  std::optional<cv::Point2d> heading;
  // The feet's image velocities (left, right; pixels per frame, pose/left_right.h SideKeeper::velocities): a walker's
  // arm swings with the other side's thigh, which leads the foot, so the arm model reads the feet a frame ahead.
  std::array<cv::Point2d, 2> feet_velocity{};
};

struct Limbs {
  std::array<cv::Point2d, 2> knees, shoulders, hands;  // (left, right)
};

// The knee of one leg, or nullopt when the silhouette has no pixel near the leg at the knee's height.
// bottom_y: the silhouette's lowest row (the floor under the feet).
std::optional<cv::Point2d> find_knee(const cv::Mat& mask, const cv::Point2d& hip, const cv::Point2d& foot,
                                     double bottom_y, const cv::Point2d& up, double height_px,
                                     const LimbOptions& options);

// The two shoulder joints at the neck, ordered by image position along "across" (index 0 first); side_share as
// in LimbInputs.
std::optional<std::array<cv::Point2d, 2>> find_shoulders(const cv::Mat& mask, const cv::Point2d& neck,
                                                         const cv::Point2d& up, double height_px, double side_share,
                                                         const LimbOptions& options);

// The two hands, ordered by image position along "across" (index 0 on the -across side of the axis).
// head: level 3's head point (above the shoulders a raised hand is told from the head by it); side_share as in
// LimbInputs.
std::optional<std::array<cv::Point2d, 2>> find_hands(const cv::Mat& mask, const cv::Point2d& neck,
                                                     const cv::Point2d& waist, const cv::Point2d& head,
                                                     const cv::Point2d& up, double height_px, double side_share,
                                                     const LimbOptions& options);

// Every limb joint, labelled, with the trunk (waist to neck) as the body's up; nullopt when one of them is not
// found (the model stays at level 5).
std::optional<Limbs> find_limbs(const cv::Mat& mask, const LimbInputs& in, const LimbOptions& options);

}  // namespace smc::pose
