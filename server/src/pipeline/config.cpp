#include "pipeline/config.h"

#include <fstream>

#include "core/check.h"

namespace smc::pipeline {
namespace {

using nlohmann::json;

// Binds every field of a section to its JSON name once, for both directions (to JSON and patching), so the
// two cannot drift apart.
template <typename Visitor>
void visit_fields(stereo::StereoOptions& o, Visitor&& field) {
  field("num_disparities", o.num_disparities);
  field("nearest_depth_m", o.nearest_depth_m);
  field("min_disparity", o.min_disparity);
  field("block_size", o.block_size);
  field("prefilter_cap", o.prefilter_cap);
  field("texture_threshold", o.texture_threshold);
  field("uniqueness_ratio", o.uniqueness_ratio);
  field("speckle_window_size", o.speckle_window_size);
  field("speckle_range", o.speckle_range);
  field("roi_radius_px", o.roi_radius_px);
  field("roi_max_radius_px", o.roi_max_radius_px);
  field("region_of_interest", o.region_of_interest);
  field("roi_margin_px", o.roi_margin_px);
  field("roi_search_window", o.roi_search_window);
  field("band_split", o.band_split);
  field("process_width", o.process_width);
  field("process_height", o.process_height);
}

template <typename Visitor>
void visit_fields(segment::SegmentOptions& o, Visitor&& field) {
  field("difference_threshold", o.difference_threshold);
  field("min_motion_fraction", o.min_motion_fraction);
  field("max_motion_fraction", o.max_motion_fraction);
  field("depth_band_m", o.depth_band_m);
  field("search_margin", o.search_margin);
  field("remove_floor", o.remove_floor);
  field("floor_margin_m", o.floor_margin_m);
  field("floor_refresh_frames", o.floor_refresh_frames);
  field("close_kernel_px", o.close_kernel_px);
  field("min_person_fraction", o.min_person_fraction);
  field("memory_frames", o.memory_frames);
  field("background_peak_fraction", o.background_peak_fraction);
  field("restore_feet", o.restore_feet);
  field("trim_to_motion_near_background", o.trim_to_motion_near_background);
  field("detect_still_people", o.detect_still_people);
  field("still_person_interval_frames", o.still_person_interval_frames);
  field("still_person_min_score", o.still_person_min_score);
}

template <typename Visitor>
void visit_fields(pose::PoseOptions& o, Visitor&& field) {
  field("model_level", o.model_level);
  field("neck_ratio", o.neck_ratio);
  field("head_offset_ratio", o.head_offset_ratio);
  field("crown_edge_inset_px", o.crown_edge_inset_px);
  field("lost_crown_share", o.lost_crown_share);
  field("head_blob_weight", o.head_blob_weight);
  field("min_elongation", o.min_elongation);
  field("min_leg_ratio", o.min_leg_ratio);
  field("foot_drop_ratio", o.foot_drop_ratio);
  field("foot_radius_ratio", o.foot_radius_ratio);
  field("foot_height_ratio", o.foot_height_ratio);
  field("trailing_foot_ahead_ratio", o.trailing_foot_ahead_ratio);
  field("foot_inset_block_ratio", o.foot_inset_block_ratio);
  field("hip_inward_ratio", o.hip_inward_ratio);
  field("hip_inward_ratio_lateral", o.hip_inward_ratio_lateral);
  field("waist_offset_ratio", o.waist_offset_ratio);
  field("waist_height_ratio", o.waist_height_ratio);
  field("waist_lean_ratio", o.waist_lean_ratio);
  field("occlusion_shift_ratio", o.occlusion_shift_ratio);
  field("joint_depth_offset_m", o.joint_depth_offset_m);
  field("trunk_depth_from_torso", o.trunk_depth_from_torso);
  field("torso_inner_fraction", o.torso_inner_fraction);
  field("trunk_half_depth_m", o.trunk_half_depth_m);
  field("trunk_half_width_m", o.trunk_half_width_m);
  field("leg_half_depth_m", o.leg_half_depth_m);
  field("leg_half_width_m", o.leg_half_width_m);
  field("feet_depth_from_leg_classes", o.feet_depth_from_leg_classes);
  field("far_foot_from_leg_classes", o.far_foot_from_leg_classes);
  field("head_depth_weight", o.head_depth_weight);
  field("head_half_width_m", o.head_half_width_m);
  field("head_forward_ratio", o.head_forward_ratio);
  field("hip_half_width_ratio", o.hip_half_width_ratio);
  field("shoulder_half_width_ratio", o.shoulder_half_width_ratio);
  field("foot_band_ratio", o.foot_band_ratio);
  field("leg_band_half_width_ratio", o.leg_band_half_width_ratio);
  field("max_trunk_tilt_deg", o.max_trunk_tilt_deg);
  field("foot_forward_ratio", o.foot_forward_ratio);
  field("leg_class_offset_share", o.leg_class_offset_share);
  field("min_joint_confidence", o.min_joint_confidence);
  field("min_frame_quality", o.min_frame_quality);
  field("min_cut_height_m", o.min_cut_height_m);
  field("limb_history_frames", o.limb_history_frames);
  field("limb_tolerance_ratio", o.limb_tolerance_ratio);
  field("full_disparity_density", o.full_disparity_density);
  field("full_fill_ratio", o.full_fill_ratio);
}

template <typename Visitor>
void visit_fields(pose::DirectionOptions& o, Visitor&& field) {
  field("window_s", o.window_s);
  field("stationary_speed_mps", o.stationary_speed_mps);
}

template <typename Visitor>
void visit_fields(pose::TrackingOptions& o, Visitor&& field) {
  field("enabled", o.enabled);
  field("accel_noise_body_mps2", o.accel_noise_body_mps2);
  field("accel_noise_limb_mps2", o.accel_noise_limb_mps2);
  field("measurement_noise_xy_m", o.measurement_noise_xy_m);
  field("measurement_noise_z_m", o.measurement_noise_z_m);
  field("gate_sigmas", o.gate_sigmas);
  field("max_rejections", o.max_rejections);
  field("max_coast_frames", o.max_coast_frames);
  field("gate_limbs", o.gate_limbs);
  field("max_gap_s", o.max_gap_s);
  field("drift_smoothing", o.drift_smoothing);
  field("manoeuvre_drift", o.manoeuvre_drift);
  field("manoeuvre_fading", o.manoeuvre_fading);
}

template <typename Visitor>
void visit_fields(metrics::MetricsOptions& o, Visitor&& field) {
  field("speed_window_frames", o.speed_window_frames);
  field("max_gap_s", o.max_gap_s);
  field("max_filtered_step_speed_mps", o.max_filtered_step_speed_mps);
  field("filtered_speed_window_s", o.filtered_speed_window_s);
}

template <typename Visitor>
void visit_sections(Config& c, Visitor&& section) {
  section("stereo", c.stereo);
  section("segment", c.segment);
  section("pose", c.pose);
  section("direction", c.direction);
  section("tracking", c.tracking);
  section("metrics", c.metrics);
}

template <typename T>
bool json_has_type(const json& value) {
  if constexpr (std::is_same_v<T, bool>) {
    return value.is_boolean();
  } else if constexpr (std::is_integral_v<T>) {
    return value.is_number_integer();
  } else {
    return value.is_number();
  }
}

template <typename T>
const char* type_name() {
  if constexpr (std::is_same_v<T, bool>) {
    return "a boolean";
  } else if constexpr (std::is_integral_v<T>) {
    return "an integer";
  } else {
    return "a number";
  }
}

void patch_section(const std::string& name, const json& patch, auto& options) {
  if (!patch.is_object()) throw core::InputError(name + " must be an object, got " + patch.dump());
  for (const auto& [key, value] : patch.items()) {
    bool known = false;
    visit_fields(options, [&](const char* field, auto& member) {
      using T = std::decay_t<decltype(member)>;
      if (key != field) return;
      known = true;
      if (!json_has_type<T>(value)) {
        throw core::InputError(name + "." + key + " must be " + type_name<T>() + ", got " + value.dump());
      }
      member = value.template get<T>();
    });
    if (!known) throw core::InputError("unknown field " + name + "." + key);
  }
}

}  // namespace

std::vector<std::string> Config::validate() const {
  std::vector<std::string> errors;
  for (auto&& part : {stereo.validate(), segment.validate(), pose.validate(), direction.validate(), tracking.validate(),
                      metrics.validate()}) {
    errors.insert(errors.end(), part.begin(), part.end());
  }
  return errors;
}

json to_json(const Config& config) {
  Config copy = config;
  json document = json::object();
  visit_sections(copy, [&](const char* section, auto& options) {
    json fields = json::object();
    visit_fields(options, [&](const char* field, auto& member) { fields[field] = member; });
    document[section] = fields;
  });
  document["stereo"]["matcher"] = stereo::to_string(config.stereo.matcher);
  return document;
}

Config apply_patch(const Config& base, const json& patch) {
  if (!patch.is_object()) throw core::InputError("configuration must be a JSON object, got " + patch.dump());
  Config result = base;
  for (const auto& [key, value] : patch.items()) {
    bool known = false;
    visit_sections(result, [&](const char* section, auto& options) {
      if (key != section) return;
      known = true;
      if constexpr (std::is_same_v<std::decay_t<decltype(options)>, stereo::StereoOptions>) {
        // The matcher is the one enumerated field: parsed here, the numeric fields by patch_section.
        json numeric = value;
        if (numeric.is_object() && numeric.contains("matcher")) {
          if (!numeric["matcher"].is_string()) {
            throw core::InputError("stereo.matcher must be a string, got " + numeric["matcher"].dump());
          }
          options.matcher = stereo::matcher_kind_from_string(numeric["matcher"].get<std::string>());
          numeric.erase("matcher");
        }
        patch_section(key, numeric, options);
      } else {
        patch_section(key, value, options);
      }
    });
    if (!known) throw core::InputError("unknown configuration section \"" + key + "\"");
  }
  const std::vector<std::string> errors = result.validate();
  if (!errors.empty()) throw core::InputError(errors.front());
  return result;
}

Config load_config_file(const std::filesystem::path& path, const Config& base) {
  std::ifstream in(path);
  if (!in) throw core::InputError(path.string() + ": configuration file not found");
  json document;
  try {
    in >> document;
  } catch (const json::parse_error& e) {
    throw core::InputError(path.string() + ": not valid JSON: " + e.what());
  }
  try {
    return apply_patch(base, document);
  } catch (const core::InputError& e) {
    throw core::InputError(path.string() + ": " + e.what());
  }
}

}  // namespace smc::pipeline
