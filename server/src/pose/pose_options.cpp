#include "core/validation.h"
#include "pose/direction_classifier.h"
#include "pose/pose_estimator.h"

namespace smc::pose {

std::vector<std::string> PoseOptions::validate() const {
  core::Validator v("pose");
  v.in_range("model_level", model_level, 0, core::kMaxModelLevel);
  v.in_range("neck_ratio", neck_ratio, 0.3, 1.0);
  v.in_range("head_offset_ratio", head_offset_ratio, 0.0, 0.2);
  v.in_range("min_elongation", min_elongation, 1.0, 10.0);
  v.in_range("min_leg_ratio", min_leg_ratio, 0.0, 0.6);
  v.in_range("head_blob_weight", head_blob_weight, 0.0, 1.0);
  v.in_range("foot_drop_ratio", foot_drop_ratio, 0.0, 0.2);
  v.in_range("hip_inward_ratio", hip_inward_ratio, 0.0, 1.0);
  v.in_range("hip_inward_ratio_lateral", hip_inward_ratio_lateral, 0.0, 1.0);
  v.in_range("waist_offset_ratio", waist_offset_ratio, 0.0, 0.2);
  v.in_range("joint_depth_offset_m", joint_depth_offset_m, 0.0, 0.3);
  return v.take();
}

std::vector<std::string> DirectionOptions::validate() const {
  core::Validator v("direction");
  v.in_range("window_s", window_s, 0.05, 10.0);
  v.in_range("stationary_speed_mps", stationary_speed_mps, 0.0, 5.0);
  return v.take();
}

}  // namespace smc::pose
