#include "core/validation.h"
#include "pose/direction_classifier.h"
#include "pose/pose_estimator.h"

namespace smc::pose {

std::vector<std::string> PoseOptions::validate() const {
  core::Validator v("pose");
  v.in_range("model_level", model_level, 0, core::kMaxModelLevel);
  v.in_range("neck_ratio", neck_ratio, 0.3, 1.0);
  v.in_range("head_offset_ratio", head_offset_ratio, 0.0, 0.2);
  v.in_range("crown_edge_inset_px", crown_edge_inset_px, 0, 20);
  v.in_range("lost_crown_share", lost_crown_share, 0.0, 1.0);
  v.in_range("min_elongation", min_elongation, 1.0, 10.0);
  v.in_range("min_leg_ratio", min_leg_ratio, 0.0, 0.6);
  v.in_range("head_blob_weight", head_blob_weight, 0.0, 1.0);
  v.in_range("foot_drop_ratio", foot_drop_ratio, 0.0, 0.2);
  v.in_range("foot_radius_ratio", foot_radius_ratio, 0.01, 0.3);
  v.in_range("foot_height_ratio", foot_height_ratio, 0.01, 1.0);
  v.in_range("trailing_foot_ahead_ratio", trailing_foot_ahead_ratio, 0.0, 0.2);
  v.in_range("foot_inset_block_ratio", foot_inset_block_ratio, 0.0, 2.0);
  v.in_range("hip_inward_ratio", hip_inward_ratio, 0.0, 1.0);
  v.in_range("hip_inward_ratio_lateral", hip_inward_ratio_lateral, 0.0, 1.0);
  v.in_range("waist_offset_ratio", waist_offset_ratio, 0.0, 0.2);
  v.in_range("waist_height_ratio", waist_height_ratio, 0.0, 0.7);
  v.in_range("waist_lean_ratio", waist_lean_ratio, 0.0, 0.1);
  v.in_range("occlusion_shift_ratio", occlusion_shift_ratio, 0.0, 1.0);
  v.in_range("joint_depth_offset_m", joint_depth_offset_m, 0.0, 0.3);
  v.in_range("torso_inner_fraction", torso_inner_fraction, 0.05, 1.0);
  v.in_range("trunk_half_depth_m", trunk_half_depth_m, 0.0, 0.5);
  v.in_range("trunk_half_width_m", trunk_half_width_m, 0.0, 0.5);
  v.in_range("leg_half_depth_m", leg_half_depth_m, 0.0, 0.3);
  v.in_range("leg_half_width_m", leg_half_width_m, 0.0, 0.3);
  v.in_range("head_depth_weight", head_depth_weight, 0.0, 1.0);
  v.in_range("head_half_width_m", head_half_width_m, 0.0, 0.3);
  v.in_range("head_forward_ratio", head_forward_ratio, -0.1, 0.1);
  v.in_range("hip_half_width_ratio", hip_half_width_ratio, 0.0, 0.2);
  v.in_range("shoulder_half_width_ratio", shoulder_half_width_ratio, 0.0, 0.3);
  v.in_range("foot_band_ratio", foot_band_ratio, 0.0, 0.5);
  v.in_range("leg_band_half_width_ratio", leg_band_half_width_ratio, 0.0, 0.2);
  v.in_range("max_trunk_tilt_deg", max_trunk_tilt_deg, 0.0, 60.0);
  v.in_range("foot_forward_ratio", foot_forward_ratio, 0.0, 0.2);
  v.in_range("leg_class_offset_share", leg_class_offset_share, 0.0, 1.0);
  v.in_range("min_joint_confidence", min_joint_confidence, 0.0, 1.0);
  v.in_range("min_frame_quality", min_frame_quality, 0.0, 1.0);
  v.in_range("min_cut_height_m", min_cut_height_m, 0.0, 2.5);
  v.in_range("limb_history_frames", limb_history_frames, 3, 1000);
  v.in_range("limb_tolerance_ratio", limb_tolerance_ratio, 0.01, 10.0);
  v.in_range("full_disparity_density", full_disparity_density, 0.01, 1.0);
  v.in_range("full_fill_ratio", full_fill_ratio, 0.01, 1.0);
  return v.take();
}

std::vector<std::string> DirectionOptions::validate() const {
  core::Validator v("direction");
  v.in_range("window_s", window_s, 0.05, 10.0);
  v.in_range("stationary_speed_mps", stationary_speed_mps, 0.0, 5.0);
  return v.take();
}

}  // namespace smc::pose
