// Accuracy of the pipeline against a recording's ground truth (`stereomocap evaluate`), in the layout of the
// report's Table 4.1: per joint the mean, min, max and standard deviation of the pixel error, plus the mean
// 3D error, the detection rate where the joint is visible, and the rows that ignore left/right for hips and
// feet (the report's "Hip 1*, Hip 2*, Foot 1*, Foot 2*"); the left/right swap rate; and the error of the
// centre-of-mass speed against the ground-truth waist speed over the same window.
// Thread-safety: stateless functions.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "capture/groundtruth.h"
#include "capture/recording_format.h"
#include "core/result.h"
#include "pipeline/config.h"

namespace smc::eval {

class ErrorStats {
 public:
  void add(double value);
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
  ErrorStats pixel_error;      // px, over frames where the joint is inside the image and was emitted
  ErrorStats position_error;   // mm, same frames when the emitted joint has depth
  std::int64_t visible = 0;    // frames where the ground truth marks it visible
  std::int64_t detected = 0;   // of those, frames where the pipeline emitted it
  std::int64_t over_20px = 0;  // emitted with an error above 20 px
  double detection_rate() const { return visible > 0 ? static_cast<double>(detected) / visible : 0.0; }
};

struct EvaluationReport {
  std::int64_t frames = 0;
  std::int64_t frames_with_person = 0;
  std::map<std::string, JointAccuracy> joints;    // joint names, plus hip_1, hip_2, foot_1, foot_2 (left/right ignored)
  std::map<std::string, JointAccuracy> any_side;  // hip_any, foot_any: both sides pooled, left/right ignored
  std::int64_t left_right_frames = 0;             // frames where both feet were emitted
  std::int64_t left_right_swaps = 0;              // of those, frames where the swapped labels fit the truth better
  ErrorStats speed_error_mps;                     // |speed - ground-truth speed|

  double left_right_swap_rate() const {
    return left_right_frames > 0 ? static_cast<double>(left_right_swaps) / left_right_frames : 0.0;
  }
  nlohmann::json to_json() const;
  std::string to_table() const;
};

// Scores pipeline results (one per frame, in order) against ground-truth rows of person 0.
// image_size: of the rectified left image, to tell joints inside the image from those outside.
EvaluationReport score(const std::vector<core::FrameResult>& results, const std::vector<capture::GroundTruthRow>& truth,
                       cv::Size image_size, int speed_window_frames);

// Runs the pipeline over the recording and scores it; throws core::InputError when groundtruth.csv is
// missing or malformed.
EvaluationReport evaluate_recording(const std::filesystem::path& recording, const pipeline::Config& config);

}  // namespace smc::eval
