// The synthetic stereo walker with exact ground truth (DESIGN sections 2, 3 and 6): `stereomocap synth`
// renders a recording folder (stereo.avi, recording.json, calibration.yml, groundtruth.csv) of an articulated
// person walking a scenario in a textured room, seen by a Bumblebee-like rig (report 3.1, "Hardware") with
// lens distortion, misalignment, blur, noise and unequal gains; SyntheticSource renders the same frame by
// frame as a live source. The same options give byte-identical files: every random quantity is a hash of
// the seed and counters. Thread-safety: the free functions are safe from any thread; SyntheticSource is used
// by one thread at a time (it renders with cv::parallel_for_ internally).
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "capture/groundtruth.h"
#include "capture/stereo_source.h"
#include "stereo/calibration.h"
#include "stereo/rectification.h"

namespace smc::synth {

struct ScenarioInfo {
  std::string name;
  std::string description;
};

// walk-left-right, walk-right-left, walk-toward, walk-away, walk-diagonal, turn, stand-wave, clutter, tour,
// shadow, near-wall.
std::vector<ScenarioInfo> list_scenarios();

struct SynthOptions {
  std::string scenario = "walk-left-right";
  std::uint64_t seed = 1;   // clothing, body height and build, room texture, sensor noise
  int frames = 0;           // 0 = the scenario's natural length; longer runs repeat the path
  cv::Size size{320, 240};  // per eye, 64x48 .. 1920x1080; the horizontal field of view stays ~66 deg
  double distance_m = 3.5;  // the person's distance from the camera; paths scale with it (2 .. 5 m)
  double speed_mps = 1.3;   // walking speed (0.3 .. 2.5 m/s); cadence and stride follow it
  double fps = 30.0;        // 1 .. 120

  // Messages naming field, range and value: "synth.size must be in [64x48, 1920x1080], got 10x10".
  std::vector<std::string> validate() const;
};

struct SynthSummary {
  int frames = 0;
  double duration_s = 0.0;
  std::string scenario;
};

// Renders the recording folder of DESIGN section 3 into out_dir (created if needed; files overwritten).
// Throws core::InputError for an unknown scenario (the message lists the known ones), invalid options, or
// an unwritable folder.
SynthSummary generate_recording(const SynthOptions& options, const std::filesystem::path& out_dir);

class SyntheticSource final : public capture::StereoSource {
 public:
  // Throws core::InputError for invalid options. With loop, the source never ends (the path repeats).
  explicit SyntheticSource(const SynthOptions& options, bool loop = false);
  ~SyntheticSource() override;

  capture::SourceInfo info() const override;
  std::optional<core::StereoFrame> next() override;
  // Renders any frame (random access, for seeking and tests); ground_truth() and left_labels() follow it.
  core::StereoFrame render(std::int64_t index);

  // The rig exactly as rendered; calibration.yml holds the same.
  const stereo::StereoCalibration& calibration() const;
  const stereo::RectifiedGeometry& rectified_geometry() const;
  // Ground truth (person 0) of the frame rendered last.
  const capture::GroundTruthRow& ground_truth() const;
  // Body part label (synth::BodyPart value; 0 background, 100 the clutter prop) per pixel of the last left
  // image as captured (distorted, not rectified).
  const cv::Mat& left_labels() const;

  std::int64_t natural_frames() const;  // the scenario's natural length at the options' speed and fps
  std::int64_t frame_count() const;     // frames of a bounded run: options.frames, or the natural length
  double body_height_m() const;
  const SynthOptions& options() const;
  std::string source_text() const;  // "synth walk-left-right seed 1", recorded in recording.json

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace smc::synth
