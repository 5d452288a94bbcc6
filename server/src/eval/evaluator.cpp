#include "eval/evaluator.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/check.h"
#include "pipeline/offline_runner.h"

namespace smc::eval {
namespace {

using core::Keypoint;

constexpr double kOutlierPx = 20.0;

struct Pair {
  Keypoint left, right;
  const char* any_name;
  const char* first_name;
  const char* second_name;
};

constexpr std::array<Pair, 2> kPairs = {{{Keypoint::kHipLeft, Keypoint::kHipRight, "hip_any", "hip_1", "hip_2"},
                                         {Keypoint::kFootLeft, Keypoint::kFootRight, "foot_any", "foot_1", "foot_2"}}};

const capture::GroundTruthJoint& truth_of(const capture::GroundTruthRow& row, Keypoint k) {
  return row.joints[static_cast<std::size_t>(core::index_of(k))];
}

double pixel_distance(const core::KeypointEstimate& estimate, const capture::GroundTruthJoint& truth) {
  return cv::norm(estimate.pixel - truth.pixel);
}

void add_match(JointAccuracy& accuracy, const core::KeypointEstimate& estimate,
               const capture::GroundTruthJoint& truth) {
  const double error_px = pixel_distance(estimate, truth);
  accuracy.pixel_error.add(error_px);
  if (error_px > kOutlierPx) ++accuracy.over_20px;
  if (estimate.depth != core::DepthSource::kNone) {
    accuracy.position_error.add(1000.0 * cv::norm(estimate.position_m - truth.position_m));
  }
}

bool inside(const cv::Point2d& pixel, cv::Size size) {
  return pixel.x >= 0 && pixel.y >= 0 && pixel.x < size.width && pixel.y < size.height;
}

void score_joint(JointAccuracy& accuracy, const core::KeypointEstimate* estimate,
                 const capture::GroundTruthJoint& truth, cv::Size image_size) {
  const bool emitted = estimate != nullptr && estimate->found;
  if (truth.visible) {
    ++accuracy.visible;
    if (emitted) ++accuracy.detected;
  }
  if (emitted && inside(truth.pixel, image_size)) add_match(accuracy, *estimate, truth);
}

// Left/right ignored (report Table 4.1 rows marked *): each visible true joint of the pair is matched to the
// emitted joint of the pair that fits best, one to one when both are there.
void score_pair_ignoring_sides(EvaluationReport& report, const Pair& pair, const core::Skeleton* skeleton,
                               const capture::GroundTruthRow& row, cv::Size image_size) {
  const capture::GroundTruthJoint& true_left = truth_of(row, pair.left);
  const capture::GroundTruthJoint& true_right = truth_of(row, pair.right);
  const core::KeypointEstimate* a =
      skeleton != nullptr && (*skeleton)[pair.left].found ? &(*skeleton)[pair.left] : nullptr;
  const core::KeypointEstimate* b =
      skeleton != nullptr && (*skeleton)[pair.right].found ? &(*skeleton)[pair.right] : nullptr;
  const core::KeypointEstimate* for_left = a;
  const core::KeypointEstimate* for_right = b;
  if (a != nullptr && b != nullptr) {
    const double straight = pixel_distance(*a, true_left) + pixel_distance(*b, true_right);
    const double swapped = pixel_distance(*b, true_left) + pixel_distance(*a, true_right);
    if (swapped < straight) std::swap(for_left, for_right);
  } else if (a == nullptr) {
    for_left = b;  // the single emitted joint serves whichever true joint is visible
    for_right = b;
  } else {
    for_right = a;
  }
  JointAccuracy& any = report.any_side[pair.any_name];
  score_joint(report.joints[pair.first_name], for_left, true_left, image_size);
  score_joint(report.joints[pair.second_name], for_right, true_right, image_size);
  score_joint(any, for_left, true_left, image_size);
  score_joint(any, for_right, true_right, image_size);
}

void score_swap(EvaluationReport& report, const core::Skeleton& skeleton, const capture::GroundTruthRow& row) {
  const auto& left = skeleton[Keypoint::kFootLeft];
  const auto& right = skeleton[Keypoint::kFootRight];
  const auto& true_left = truth_of(row, Keypoint::kFootLeft);
  const auto& true_right = truth_of(row, Keypoint::kFootRight);
  if (!left.found || !right.found) return;
  ++report.left_right_frames;
  const double straight = pixel_distance(left, true_left) + pixel_distance(right, true_right);
  const double swapped = pixel_distance(left, true_right) + pixel_distance(right, true_left);
  if (swapped < straight) ++report.left_right_swaps;
}

nlohmann::json accuracy_json(const JointAccuracy& a) {
  // A joint never visible (the far hip in a side view) has no detection rate: null, not 0.
  nlohmann::json j = {{"visible", a.visible},
                      {"detected", a.visible > 0 ? nlohmann::json(a.detection_rate()) : nlohmann::json(nullptr)},
                      {"frames_over_20px", a.over_20px}};
  if (a.pixel_error.count() > 0) {
    j["mean_px"] = a.pixel_error.mean();
    j["min_px"] = a.pixel_error.min();
    j["max_px"] = a.pixel_error.max();
    j["std_px"] = a.pixel_error.stddev();
  } else {
    j["mean_px"] = nullptr;
  }
  j["mean_mm"] = a.position_error.count() > 0 ? nlohmann::json(a.position_error.mean()) : nlohmann::json(nullptr);
  return j;
}

}  // namespace

void ErrorStats::add(double value) {
  if (count_ == 0) {
    min_ = max_ = value;
  } else {
    min_ = std::min(min_, value);
    max_ = std::max(max_, value);
  }
  ++count_;
  sum_ += value;
  sum_squares_ += value * value;
}

double ErrorStats::stddev() const {
  if (count_ < 2) return 0.0;
  const double m = mean();
  return std::sqrt(std::max(0.0, (sum_squares_ - count_ * m * m) / (count_ - 1)));
}

EvaluationReport score(const std::vector<core::FrameResult>& results, const std::vector<capture::GroundTruthRow>& truth,
                       cv::Size image_size, int speed_window_frames) {
  EvaluationReport report;
  std::map<std::int64_t, const capture::GroundTruthRow*> truth_by_frame;
  for (const capture::GroundTruthRow& row : truth) {
    if (row.person == 0) truth_by_frame[row.frame] = &row;
  }
  for (int i = 0; i < core::kJointCount; ++i)
    report.joints[std::string(core::kKeypointNames[static_cast<std::size_t>(i)])];
  for (const core::FrameResult& result : results) {
    const auto found = truth_by_frame.find(result.index);
    if (found == truth_by_frame.end()) continue;
    const capture::GroundTruthRow& row = *found->second;
    ++report.frames;
    const core::PersonResult* person = result.people.empty() ? nullptr : &result.people.front();
    if (person != nullptr) ++report.frames_with_person;
    const core::Skeleton* skeleton = person != nullptr ? &person->skeleton : nullptr;
    for (int i = 0; i < core::kJointCount; ++i) {
      const auto k = static_cast<Keypoint>(i);
      score_joint(report.joints[std::string(core::name_of(k))], skeleton != nullptr ? &(*skeleton)[k] : nullptr,
                  truth_of(row, k), image_size);
    }
    for (const Pair& pair : kPairs) score_pair_ignoring_sides(report, pair, skeleton, row, image_size);
    if (skeleton != nullptr) score_swap(report, *skeleton, row);
    // Ground-truth speed of the waist over the same window as eq. 3.11-3.14.
    const auto earlier = truth_by_frame.find(result.index - speed_window_frames);
    if (person != nullptr && std::isfinite(person->metrics.speed_mps) && earlier != truth_by_frame.end()) {
      const capture::GroundTruthRow& then = *earlier->second;
      const double dt = row.time_s - then.time_s;
      if (dt > 0) {
        const double true_speed =
            cv::norm(truth_of(row, Keypoint::kWaist).position_m - truth_of(then, Keypoint::kWaist).position_m) / dt;
        report.speed_error_mps.add(std::abs(person->metrics.speed_mps - true_speed));
      }
    }
  }
  return report;
}

EvaluationReport evaluate_recording(const std::filesystem::path& recording, const pipeline::Config& config) {
  const std::vector<capture::GroundTruthRow> truth =
      capture::load_groundtruth(capture::RecordingPaths{recording}.groundtruth());
  std::vector<core::FrameResult> results;
  pipeline::process_recording(
      recording, config, {},
      [&](const core::FrameResult& frame, const pipeline::FramePipeline&, double) { results.push_back(frame); });
  const cv::Size image_size = capture::load_recording_info(recording).eye_size;
  return score(results, truth, image_size, config.metrics.speed_window_frames);
}

nlohmann::json EvaluationReport::to_json() const {
  nlohmann::json joints_json = nlohmann::json::object();
  for (const auto& [name, accuracy] : joints) joints_json[name] = accuracy_json(accuracy);
  for (const auto& [name, accuracy] : any_side) joints_json[name] = accuracy_json(accuracy);
  return {{"frames", frames},
          {"frames_with_person", frames_with_person},
          {"joints", joints_json},
          {"left_right_swap_rate", left_right_swap_rate()},
          {"speed", {{"mean_abs_error_mps", speed_error_mps.mean()}, {"frames", speed_error_mps.count()}}}};
}

std::string EvaluationReport::to_table() const {
  std::ostringstream out;
  char line[160];
  std::snprintf(line, sizeof line, "%-16s %9s %9s %9s %9s %9s %9s\n", "Significant point", "Average", "Min.", "Max.",
                "Std. dev.", "3D mm", "Detected");
  out << line;
  const auto row = [&](const std::string& label, const JointAccuracy& a) {
    if (a.visible == 0 && a.pixel_error.count() == 0) return;
    std::snprintf(line, sizeof line, "%-16s %9.2f %9.2f %9.2f %9.2f %9.0f", label.c_str(), a.pixel_error.mean(),
                  a.pixel_error.min(), a.pixel_error.max(), a.pixel_error.stddev(), a.position_error.mean());
    out << line;
    if (a.visible > 0) {
      std::snprintf(line, sizeof line, " %8.1f%%\n", 100.0 * a.detection_rate());
    } else {
      std::snprintf(line, sizeof line, " %9s\n", "hidden");
    }
    out << line;
  };
  for (const char* name : {"head", "neck", "waist"}) row(name, joints.at(name));
  row("Hip 1 *", joints.at("hip_1"));
  row("Hip 2 *", joints.at("hip_2"));
  row("Foot 1 *", joints.at("foot_1"));
  row("Foot 2 *", joints.at("foot_2"));
  row("Left hip", joints.at("hip_left"));
  row("Right hip", joints.at("hip_right"));
  row("Left foot", joints.at("foot_left"));
  row("Right foot", joints.at("foot_right"));
  for (const char* name : {"knee_left", "knee_right", "shoulder_left", "shoulder_right", "hand_left", "hand_right"}) {
    if (joints.at(name).detected > 0) row(name, joints.at(name));
  }
  out << "(pixel errors in the rectified left image; * ignoring whether left and right are told apart)\n";
  std::snprintf(line, sizeof line,
                "frames %lld, with a person %lld; left/right swapped in %.1f %% of %lld frames; "
                "speed error %.3f m/s\n",
                static_cast<long long>(frames), static_cast<long long>(frames_with_person),
                100.0 * left_right_swap_rate(), static_cast<long long>(left_right_frames), speed_error_mps.mean());
  out << line;
  return out.str();
}

}  // namespace smc::eval
