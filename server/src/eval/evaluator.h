// Accuracy of the pipeline against a recording's ground truth (`stereomocap evaluate`), in the layout of the
// report's Table 4.1: per joint the mean, min, max and standard deviation of the pixel error, the error as a
// fraction of the person's height in the image, the mean 3D error in millimetres (also by the joint's true distance
// from the camera, in bands a metre wide: stereo's depth error grows with the square of it), the detection rate where
// the joint is visible, and the frames where it was emitted more than 20 px off; the rows that ignore left/right for
// hips and feet (the report's "Hip 1*, Hip 2*, Foot 1*, Foot 2*"); the left/right swap rate of the feet (also by
// distance); and the error of the centre-of-mass speed against the ground-truth waist speed over the same window.
// Reports of several recordings merge (pooled statistics), so one table per scenario can be made from several seeds.
// Thread-safety: stateless functions; an EvaluationReport is a value.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "capture/groundtruth.h"
#include "capture/recording_format.h"
#include "core/result.h"
#include "pipeline/config.h"

namespace smc::eval {

inline constexpr double kOutlierPx = 20.0;  // an emitted joint farther than this from the truth is an outlier
// The head centre lies at 0.935 and the feet (midpoint of ankle and toe) at about 0.035 of the body height:
// the person's height in the image is the head-to-feet distance over this fraction.
inline constexpr double kHeadToFeetFraction = 0.9;

// The key of position_error_by_depth for a true depth: the nearest whole metre (2.5 m goes to 3).
int depth_band_m(double depth_m);

class ErrorStats {
 public:
  void add(double value);
  void merge(const ErrorStats& other);
  std::int64_t count() const { return count_; }
  double mean() const { return count_ > 0 ? sum_ / count_ : 0.0; }
  double min() const { return count_ > 0 ? min_ : 0.0; }
  double max() const { return count_ > 0 ? max_ : 0.0; }
  double stddev() const;

 private:
  std::int64_t count_ = 0;
  double sum_ = 0.0, sum_squares_ = 0.0, min_ = 0.0, max_ = 0.0;
};

// Errors are measured wherever the joint was emitted and lies inside the image, hidden or not (the report's
// annotators marked every significant point, a hip behind the body included); the detection rate counts the
// frames where the joint is visible.
struct JointAccuracy {
  ErrorStats pixel_error;       // px, over frames where the joint is inside the image and was emitted
  ErrorStats normalised_error;  // the same errors divided by the person's height in the image (px / px)
  ErrorStats position_error;    // mm, same frames when the emitted joint has depth
  // The same 3D errors by the true joint's depth (z), keyed by the metre it rounds to: 3 holds 2.5 to 3.5 m.
  std::map<int, ErrorStats> position_error_by_depth;
  std::int64_t visible = 0;   // frames where the ground truth marks it visible
  std::int64_t detected = 0;  // of those, frames where the pipeline emitted it
  // Of the visible frames, those where the right camera sees the joint too (StereoView), and of those the frames
  // where it was emitted: a joint only the left camera sees has no disparity, so no depth.
  std::int64_t in_stereo_view = 0;
  std::int64_t detected_in_stereo_view = 0;
  std::int64_t over_20px = 0;  // emitted with an error above kOutlierPx
  double detection_rate() const { return visible > 0 ? static_cast<double>(detected) / visible : 0.0; }
  double stereo_view_detection_rate() const {
    return in_stereo_view > 0 ? static_cast<double>(detected_in_stereo_view) / in_stereo_view : 0.0;
  }
  // Of the frames where the error was measured, the fraction above kOutlierPx.
  double over_20px_rate() const {
    return pixel_error.count() > 0 ? static_cast<double>(over_20px) / pixel_error.count() : 0.0;
  }
  void merge(const JointAccuracy& other);
};

// Frames where both feet were compared with the truth, and those of them where the labels were swapped.
struct SwapCount {
  std::int64_t frames = 0;
  std::int64_t swaps = 0;
  double rate() const { return frames > 0 ? static_cast<double>(swaps) / frames : 0.0; }
  void merge(const SwapCount& other) {
    frames += other.frames;
    swaps += other.swaps;
  }
};

struct EvaluationReport {
  std::string recording;        // folder, when scored from a recording
  std::string source;           // recording.json "source" ("synth walk-left-right seed 1")
  std::string scenario;         // the synth scenario of the source, else the folder's name
  std::int64_t recordings = 1;  // how many recordings were merged into this report
  std::int64_t frames = 0;
  std::int64_t frames_with_person = 0;
  std::map<std::string, JointAccuracy> joints;    // joint names, plus hip_1, hip_2, foot_1, foot_2 (left/right ignored)
  std::map<std::string, JointAccuracy> any_side;  // hip_any, foot_any: both sides pooled, left/right ignored
  // Swaps of the feet: over the frames where both feet were emitted and both true feet lie in the image, those
  // where the labelled feet lie closer (sum of pixel distances) to the swapped truth; by the true feet's mean depth,
  // keyed as position_error_by_depth (telling the feet apart gets harder with the distance, as their depth
  // difference and image separation shrink). left_right() is their sum.
  std::map<int, SwapCount> left_right_by_depth;
  // Frames where at least one emitted joint (of the 13 named ones, as labelled) lay more than kOutlierPx off.
  std::int64_t frames_with_outlier = 0;
  // Frames of person 0 by the model level it was emitted at (index 0: no person).
  std::array<std::int64_t, core::kMaxModelLevel + 1> level_frames{};
  ErrorStats speed_error_mps;           // |speed - ground-truth speed|
  ErrorStats speed_filtered_error_mps;  // |filtered (tracked) speed - ground-truth speed|

  // Every band's frames and swaps together.
  SwapCount left_right() const;
  double left_right_swap_rate() const { return left_right().rate(); }
  double outlier_frame_rate() const {
    return frames_with_person > 0 ? static_cast<double>(frames_with_outlier) / frames_with_person : 0.0;
  }
  // The model level of most frames with a person (the higher on a tie); 0 without any.
  int level_in_use() const;
  // Lowest detection rate where visible of the joints of level_in_use() (core::keypoints_of_level); 1 when
  // none of them was visible.
  double lowest_level_detection_rate() const;
  // The same over the frames where both cameras see the joint (JointAccuracy::in_stereo_view).
  double lowest_level_stereo_view_detection_rate() const;
  // Pools another report's frames into this one (scenario and source kept when they agree, else "mixed").
  void merge(const EvaluationReport& other);
  nlohmann::json to_json() const;
  std::string to_table() const;
  // The trunk's and the feet's 3D error and the feet's swap rate by distance band (part of to_table); empty when
  // nothing had depth.
  std::string depth_table() const;
};

// One row per report: mean pixel errors of every joint group, swap rate, lowest detection rate of the joints of
// the level in use, outliers.
std::string summary_table(const std::vector<EvaluationReport>& reports);

// The reports pooled by scenario, in the order the scenarios first appear.
std::vector<EvaluationReport> pool_by_scenario(const std::vector<EvaluationReport>& reports);

// The scenario a recording shows: the second word of a "synth SCENARIO seed N" source, else the folder name.
std::string scenario_of(const capture::RecordingInfo& info, const std::filesystem::path& folder);

// Where the matcher can give a joint its disparity, as stereo::matchable_area: its true column lies at least its
// disparity (focal * baseline / depth) plus the correlation window's half from the left image's left edge (left of
// that its window in the right image leaves that image: the right camera does not see it), and half the window
// inside the other edges. focal_baseline_px_m 0: unknown, every visible joint counts as seen by both.
struct StereoView {
  double focal_baseline_px_m = 0.0;  // of the rectified pair, in the pixels of the ground truth
  int half_window_px = 0;
  cv::Size image_size;  // of the ground truth's pixels
  bool sees(const capture::GroundTruthJoint& truth) const;
};

// Scores pipeline results (one per frame, in order) against ground-truth rows of person 0.
// image_size: of the rectified left image, to tell joints inside the image from those outside.
EvaluationReport score(const std::vector<core::FrameResult>& results, const std::vector<capture::GroundTruthRow>& truth,
                       cv::Size image_size, int speed_window_frames, const StereoView& stereo_view = {});

// Runs the pipeline over the recording and scores it; throws core::InputError when groundtruth.csv is
// missing or malformed.
EvaluationReport evaluate_recording(const std::filesystem::path& recording, const pipeline::Config& config);

}  // namespace smc::eval
