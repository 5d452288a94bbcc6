// The typed configuration of the whole pipeline: one Options struct per stage, each with defaults from the
// report and its own validate() (DESIGN section 7). Loadable from a JSON file (`--config FILE`) and patchable
// with a JSON object of the same shape (REST PATCH later), with the same validation: unknown fields, wrong
// types and out-of-range values are refused with a message naming the field.
// Thread-safety: a value; functions are stateless.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "metrics/metrics_tracker.h"
#include "pose/direction_classifier.h"
#include "pose/joint_tracker.h"
#include "pose/pose_estimator.h"
#include "segment/segmenter.h"
#include "stereo/stereo_options.h"

namespace smc::pipeline {

struct Config {
  stereo::StereoOptions stereo;
  segment::SegmentOptions segment;
  pose::PoseOptions pose;
  pose::DirectionOptions direction;
  pose::TrackingOptions tracking;
  metrics::MetricsOptions metrics;

  std::vector<std::string> validate() const;
};

nlohmann::json to_json(const Config& config);
// Applies a (partial) JSON object onto base and validates the result. Throws core::InputError naming the
// first offending field ("stereo.num_disparities must be ..., got 50", "unknown field stereo.foo").
Config apply_patch(const Config& base, const nlohmann::json& patch);
// Reads a JSON config file; errors name the file.
Config load_config_file(const std::filesystem::path& path, const Config& base = {});

}  // namespace smc::pipeline
