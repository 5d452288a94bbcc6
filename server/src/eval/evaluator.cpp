#include "eval/evaluator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <map>
#include <set>
#include <sstream>

#include "core/check.h"
#include "pipeline/offline_runner.h"

namespace smc::eval {
namespace {

using core::Keypoint;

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

// The person's height in the image: the ground-truth distance from the head centre to the midpoint of the feet
// over kHeadToFeetFraction; 0 when a joint lies behind the camera.
double person_height_px(const capture::GroundTruthRow& row) {
  const capture::GroundTruthJoint& head = truth_of(row, Keypoint::kHead);
  const capture::GroundTruthJoint& left = truth_of(row, Keypoint::kFootLeft);
  const capture::GroundTruthJoint& right = truth_of(row, Keypoint::kFootRight);
  if (head.position_m.z <= 0 || left.position_m.z <= 0 || right.position_m.z <= 0) return 0.0;
  return cv::norm(head.pixel - 0.5 * (left.pixel + right.pixel)) / kHeadToFeetFraction;
}

double position_distance_mm(const core::KeypointEstimate& estimate, const capture::GroundTruthJoint& truth) {
  return 1000.0 * cv::norm(estimate.position_m - truth.position_m);
}

// placed: the estimate whose 3D point is scored (the pixel's estimate unless sides are ignored).
void add_match(JointAccuracy& accuracy, const core::KeypointEstimate& estimate, const core::KeypointEstimate& placed,
               const capture::GroundTruthJoint& truth, double height_px) {
  const double error_px = pixel_distance(estimate, truth);
  accuracy.pixel_error.add(error_px);
  if (height_px > 0) accuracy.normalised_error.add(error_px / height_px);
  if (error_px > kOutlierPx) ++accuracy.over_20px;
  if (placed.depth == core::DepthSource::kNone) return;
  const double error_mm = position_distance_mm(placed, truth);
  accuracy.position_error.add(error_mm);
  accuracy.position_error_by_depth[depth_band_m(truth.position_m.z)].add(error_mm);
}

bool inside(const cv::Point2d& pixel, cv::Size size) {
  return pixel.x >= 0 && pixel.y >= 0 && pixel.x < size.width && pixel.y < size.height;
}

// What the scoring of one frame needs besides the joints.
struct FrameContext {
  cv::Size image_size;
  double height_px = 0;  // person_height_px of the frame's truth
  const StereoView& stereo_view;
};

// True when the joint was emitted and scored more than kOutlierPx off. placed (default: estimate) is the
// emitted joint whose 3D point is scored.
bool score_joint(JointAccuracy& accuracy, const core::KeypointEstimate* estimate,
                 const capture::GroundTruthJoint& truth, const FrameContext& frame,
                 const core::KeypointEstimate* placed = nullptr) {
  const bool emitted = estimate != nullptr && estimate->found;
  if (truth.visible) {
    ++accuracy.visible;
    if (emitted) ++accuracy.detected;
    if (frame.stereo_view.sees(truth)) {
      ++accuracy.in_stereo_view;
      if (emitted) ++accuracy.detected_in_stereo_view;
    }
  }
  if (!emitted || !inside(truth.pixel, frame.image_size)) return false;
  add_match(accuracy, *estimate, placed != nullptr ? *placed : *estimate, truth, frame.height_px);
  return pixel_distance(*estimate, truth) > kOutlierPx;
}

// The one-to-one assignment of the emitted pair (a, b) to the true pair (left, right) that fits best under
// distance: true when b serves the left joint and a the right.
template <typename Distance>
bool crossed_fits_better(const core::KeypointEstimate& a, const core::KeypointEstimate& b,
                         const capture::GroundTruthJoint& left, const capture::GroundTruthJoint& right,
                         Distance distance) {
  return distance(b, left) + distance(a, right) < distance(a, left) + distance(b, right);
}

// Left/right ignored (report Table 4.1 rows marked *): each visible true joint of the pair is matched to the
// emitted joint of the pair that fits best, one to one when both are there. The pixel error takes the best fit
// in the image and the 3D error the best fit in space: seen from the side both hips project to nearly the same
// pixel, so the image's fit says nothing about which is the near one.
void score_pair_ignoring_sides(EvaluationReport& report, const Pair& pair, const core::Skeleton* skeleton,
                               const capture::GroundTruthRow& row, const FrameContext& frame) {
  const capture::GroundTruthJoint& true_left = truth_of(row, pair.left);
  const capture::GroundTruthJoint& true_right = truth_of(row, pair.right);
  const core::KeypointEstimate* a =
      skeleton != nullptr && (*skeleton)[pair.left].found ? &(*skeleton)[pair.left] : nullptr;
  const core::KeypointEstimate* b =
      skeleton != nullptr && (*skeleton)[pair.right].found ? &(*skeleton)[pair.right] : nullptr;
  const core::KeypointEstimate* for_left = a;
  const core::KeypointEstimate* for_right = b;
  const core::KeypointEstimate* placed_left = a;
  const core::KeypointEstimate* placed_right = b;
  if (a != nullptr && b != nullptr) {
    if (crossed_fits_better(*a, *b, true_left, true_right, pixel_distance)) std::swap(for_left, for_right);
    if (crossed_fits_better(*a, *b, true_left, true_right, position_distance_mm)) {
      std::swap(placed_left, placed_right);
    }
  } else {
    // The single emitted joint serves whichever true joint is visible.
    const core::KeypointEstimate* single = a != nullptr ? a : b;
    for_left = for_right = placed_left = placed_right = single;
  }
  JointAccuracy& any = report.any_side[pair.any_name];
  score_joint(report.joints[pair.first_name], for_left, true_left, frame, placed_left);
  score_joint(report.joints[pair.second_name], for_right, true_right, frame, placed_right);
  score_joint(any, for_left, true_left, frame, placed_left);
  score_joint(any, for_right, true_right, frame, placed_right);
}

void score_swap(EvaluationReport& report, const core::Skeleton& skeleton, const capture::GroundTruthRow& row,
                cv::Size image_size) {
  const auto& left = skeleton[Keypoint::kFootLeft];
  const auto& right = skeleton[Keypoint::kFootRight];
  const auto& true_left = truth_of(row, Keypoint::kFootLeft);
  const auto& true_right = truth_of(row, Keypoint::kFootRight);
  if (!left.found || !right.found) return;
  if (!inside(true_left.pixel, image_size) || !inside(true_right.pixel, image_size)) return;
  const double straight = pixel_distance(left, true_left) + pixel_distance(right, true_right);
  const double swapped = pixel_distance(left, true_right) + pixel_distance(right, true_left);
  SwapCount& band = report.left_right_by_depth[depth_band_m(0.5 * (true_left.position_m.z + true_right.position_m.z))];
  ++band.frames;
  if (swapped < straight) ++band.swaps;
}

nlohmann::json accuracy_json(const JointAccuracy& a) {
  // A joint never visible (the far hip in a side view) has no detection rate: null, not 0.
  nlohmann::json j = {{"visible", a.visible},
                      {"detected", a.visible > 0 ? nlohmann::json(a.detection_rate()) : nlohmann::json(nullptr)},
                      {"in_stereo_view", a.in_stereo_view},
                      {"detected_in_stereo_view",
                       a.in_stereo_view > 0 ? nlohmann::json(a.stereo_view_detection_rate()) : nlohmann::json(nullptr)},
                      {"frames_over_20px", a.over_20px},
                      {"frames_scored", a.pixel_error.count()}};
  const nlohmann::json none(nullptr);
  if (a.pixel_error.count() > 0) {
    j["mean_px"] = a.pixel_error.mean();
    j["min_px"] = a.pixel_error.min();
    j["max_px"] = a.pixel_error.max();
    j["std_px"] = a.pixel_error.stddev();
    j["fraction_over_20px"] = a.over_20px_rate();
  } else {
    j["mean_px"] = none;
    j["fraction_over_20px"] = none;
  }
  j["mean_norm"] = a.normalised_error.count() > 0 ? nlohmann::json(a.normalised_error.mean()) : none;
  j["mean_mm"] = a.position_error.count() > 0 ? nlohmann::json(a.position_error.mean()) : none;
  nlohmann::json by_depth = nlohmann::json::object();
  for (const auto& [band, stats] : a.position_error_by_depth) {
    by_depth[std::to_string(band)] = {{"mean_mm", stats.mean()}, {"frames", stats.count()}};
  }
  j["mean_mm_by_depth"] = std::move(by_depth);
  return j;
}

// Both sides of a joint pooled (left and right as labelled).
JointAccuracy pooled(const EvaluationReport& report, std::initializer_list<const char*> names) {
  JointAccuracy all;
  for (const char* name : names) {
    if (const auto found = report.joints.find(name); found != report.joints.end()) all.merge(found->second);
    if (const auto found = report.any_side.find(name); found != report.any_side.end()) all.merge(found->second);
  }
  return all;
}

std::string merged_text(const std::string& a, const std::string& b) { return a == b ? a : "mixed"; }

// A synthetic recording longer than its walk starts the walk again: the truth jumps back across the room in one
// frame. No person moves faster than this, so a speed window holding such a step has no true speed to score.
constexpr double kMaxHumanSpeedMps = 12.0;

bool truth_continuous(const std::map<std::int64_t, const capture::GroundTruthRow*>& truth_by_frame, std::int64_t from,
                      std::int64_t to) {
  for (std::int64_t frame = from; frame < to; ++frame) {
    const auto a = truth_by_frame.find(frame), b = truth_by_frame.find(frame + 1);
    if (a == truth_by_frame.end() || b == truth_by_frame.end()) continue;
    const double dt = b->second->time_s - a->second->time_s;
    const double step_m =
        cv::norm(truth_of(*b->second, Keypoint::kWaist).position_m - truth_of(*a->second, Keypoint::kWaist).position_m);
    if (dt > 0 && step_m / dt > kMaxHumanSpeedMps) return false;
  }
  return true;
}

}  // namespace

int depth_band_m(double depth_m) { return static_cast<int>(std::floor(depth_m + 0.5)); }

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

void ErrorStats::merge(const ErrorStats& other) {
  if (other.count_ == 0) return;
  min_ = count_ > 0 ? std::min(min_, other.min_) : other.min_;
  max_ = count_ > 0 ? std::max(max_, other.max_) : other.max_;
  count_ += other.count_;
  sum_ += other.sum_;
  sum_squares_ += other.sum_squares_;
}

void JointAccuracy::merge(const JointAccuracy& other) {
  pixel_error.merge(other.pixel_error);
  normalised_error.merge(other.normalised_error);
  position_error.merge(other.position_error);
  for (const auto& [band, stats] : other.position_error_by_depth) position_error_by_depth[band].merge(stats);
  visible += other.visible;
  detected += other.detected;
  in_stereo_view += other.in_stereo_view;
  detected_in_stereo_view += other.detected_in_stereo_view;
  over_20px += other.over_20px;
}

SwapCount EvaluationReport::left_right() const {
  SwapCount all;
  for (const auto& [band, count] : left_right_by_depth) all.merge(count);
  return all;
}

void EvaluationReport::merge(const EvaluationReport& other) {
  recording = merged_text(recording, other.recording);
  source = merged_text(source, other.source);
  scenario = merged_text(scenario, other.scenario);
  recordings += other.recordings;
  frames += other.frames;
  frames_with_person += other.frames_with_person;
  for (const auto& [name, accuracy] : other.joints) joints[name].merge(accuracy);
  for (const auto& [name, accuracy] : other.any_side) any_side[name].merge(accuracy);
  for (const auto& [band, count] : other.left_right_by_depth) left_right_by_depth[band].merge(count);
  frames_with_outlier += other.frames_with_outlier;
  for (std::size_t i = 0; i < level_frames.size(); ++i) level_frames[i] += other.level_frames[i];
  speed_error_mps.merge(other.speed_error_mps);
  speed_filtered_error_mps.merge(other.speed_filtered_error_mps);
}

int EvaluationReport::level_in_use() const {
  int best = 0;
  std::int64_t best_count = 0;
  for (int level = 1; level <= core::kMaxModelLevel; ++level) {
    const std::int64_t count = level_frames[static_cast<std::size_t>(level)];
    if (count > 0 && count >= best_count) {
      best = level;
      best_count = count;
    }
  }
  return best;
}

namespace {

// The lowest rate among the joints of the level in use that counted() says have frames to rate.
template <typename Counted, typename Rate>
double lowest_level_rate(const EvaluationReport& report, Counted counted, Rate rate) {
  double lowest = 1.0;
  for (const Keypoint k : core::keypoints_of_level(report.level_in_use())) {
    if (!core::is_joint(k)) continue;
    const auto found = report.joints.find(std::string(core::name_of(k)));
    if (found != report.joints.end() && counted(found->second)) lowest = std::min(lowest, rate(found->second));
  }
  return lowest;
}

}  // namespace

double EvaluationReport::lowest_level_detection_rate() const {
  return lowest_level_rate(
      *this, [](const JointAccuracy& a) { return a.visible > 0; },
      [](const JointAccuracy& a) { return a.detection_rate(); });
}

double EvaluationReport::lowest_level_stereo_view_detection_rate() const {
  return lowest_level_rate(
      *this, [](const JointAccuracy& a) { return a.in_stereo_view > 0; },
      [](const JointAccuracy& a) { return a.stereo_view_detection_rate(); });
}

bool StereoView::sees(const capture::GroundTruthJoint& truth) const {
  if (!(focal_baseline_px_m > 0)) return true;
  if (!(truth.position_m.z > 0)) return false;
  const cv::Point2d& p = truth.pixel;
  return p.x >= focal_baseline_px_m / truth.position_m.z + half_window_px && p.x < image_size.width - half_window_px &&
         p.y >= half_window_px && p.y < image_size.height - half_window_px;
}

double ErrorStats::stddev() const {
  if (count_ < 2) return 0.0;
  const double m = mean();
  return std::sqrt(std::max(0.0, (sum_squares_ - count_ * m * m) / (count_ - 1)));
}

EvaluationReport score(const std::vector<core::FrameResult>& results, const std::vector<capture::GroundTruthRow>& truth,
                       cv::Size image_size, int speed_window_frames, const StereoView& stereo_view) {
  EvaluationReport report;
  std::map<std::int64_t, const capture::GroundTruthRow*> truth_by_frame;
  for (const capture::GroundTruthRow& row : truth) {
    if (row.person == 0) truth_by_frame[row.frame] = &row;
  }
  // Every row exists, scored or not: the tables list them even for a recording without a person.
  for (int i = 0; i < core::kJointCount; ++i)
    report.joints[std::string(core::kKeypointNames[static_cast<std::size_t>(i)])];
  for (const Pair& pair : kPairs) {
    report.joints[pair.first_name];
    report.joints[pair.second_name];
    report.any_side[pair.any_name];
  }
  for (const core::FrameResult& result : results) {
    const auto found = truth_by_frame.find(result.index);
    if (found == truth_by_frame.end()) continue;
    const capture::GroundTruthRow& row = *found->second;
    ++report.frames;
    const core::PersonResult* person = result.people.empty() ? nullptr : &result.people.front();
    if (person != nullptr) ++report.frames_with_person;
    const int level = person != nullptr ? std::clamp(person->skeleton.model_level, 0, core::kMaxModelLevel) : 0;
    ++report.level_frames[static_cast<std::size_t>(level)];
    const core::Skeleton* skeleton = person != nullptr ? &person->skeleton : nullptr;
    const FrameContext frame{image_size, person_height_px(row), stereo_view};
    bool outlier = false;
    for (int i = 0; i < core::kJointCount; ++i) {
      const auto k = static_cast<Keypoint>(i);
      outlier |= score_joint(report.joints[std::string(core::name_of(k))],
                             skeleton != nullptr ? &(*skeleton)[k] : nullptr, truth_of(row, k), frame);
    }
    if (outlier) ++report.frames_with_outlier;
    for (const Pair& pair : kPairs) score_pair_ignoring_sides(report, pair, skeleton, row, frame);
    if (skeleton != nullptr) score_swap(report, *skeleton, row, image_size);
    // Ground-truth speed of the waist over the same window as eq. 3.11-3.14.
    const auto earlier = truth_by_frame.find(result.index - speed_window_frames);
    if (person != nullptr && earlier != truth_by_frame.end() &&
        truth_continuous(truth_by_frame, result.index - speed_window_frames, result.index)) {
      const capture::GroundTruthRow& then = *earlier->second;
      const double dt = row.time_s - then.time_s;
      if (dt > 0) {
        const double true_speed =
            cv::norm(truth_of(row, Keypoint::kWaist).position_m - truth_of(then, Keypoint::kWaist).position_m) / dt;
        const core::Metrics& m = person->metrics;
        if (std::isfinite(m.speed_mps)) report.speed_error_mps.add(std::abs(m.speed_mps - true_speed));
        if (std::isfinite(m.speed_filtered_mps)) {
          report.speed_filtered_error_mps.add(std::abs(m.speed_filtered_mps - true_speed));
        }
      }
    }
  }
  return report;
}

namespace {

// The pipeline matches at its processing size; the ground truth is in the camera's rectified pixels.
StereoView stereo_view_of(const pipeline::FramePipeline& pipeline) {
  const stereo::RectifiedGeometry& geometry = pipeline.geometry();
  if (geometry.image_size.width <= 0) return {};
  const double to_camera = static_cast<double>(pipeline.camera_size().width) / geometry.image_size.width;
  return {to_camera * geometry.focal_px * geometry.baseline_m,
          static_cast<int>(std::lround(to_camera * (pipeline.config().stereo.block_size / 2))), pipeline.camera_size()};
}

}  // namespace

EvaluationReport evaluate_recording(const std::filesystem::path& recording, const pipeline::Config& config) {
  const std::filesystem::path truth_file = capture::RecordingPaths{recording}.groundtruth();
  const std::vector<capture::GroundTruthRow> truth = capture::load_groundtruth(truth_file);
  if (truth.empty()) throw core::InputError(truth_file.string() + ": no ground-truth rows, nothing to compare with");
  std::vector<core::FrameResult> results;
  StereoView stereo_view;
  pipeline::process_recording(recording, config, {},
                              [&](const core::FrameResult& frame, const pipeline::FramePipeline& pipeline, double) {
                                results.push_back(frame);
                                if (!(stereo_view.focal_baseline_px_m > 0)) stereo_view = stereo_view_of(pipeline);
                              });
  const capture::RecordingInfo info = capture::load_recording_info(recording);
  EvaluationReport report = score(results, truth, info.eye_size, config.metrics.speed_window_frames, stereo_view);
  report.recording = recording.string();
  report.source = info.source;
  report.scenario = scenario_of(info, recording);
  return report;
}

std::string scenario_of(const capture::RecordingInfo& info, const std::filesystem::path& folder) {
  std::istringstream words(info.source);
  std::string tool, scenario;
  if (words >> tool >> scenario && tool == "synth") return scenario;
  const std::filesystem::path name = folder.filename().empty() ? folder.parent_path().filename() : folder.filename();
  return name.string();
}

std::vector<EvaluationReport> pool_by_scenario(const std::vector<EvaluationReport>& reports) {
  std::vector<EvaluationReport> pools;
  for (const EvaluationReport& report : reports) {
    const auto found = std::find_if(pools.begin(), pools.end(),
                                    [&report](const EvaluationReport& p) { return p.scenario == report.scenario; });
    if (found == pools.end()) {
      pools.push_back(report);
    } else {
      found->merge(report);
    }
  }
  return pools;
}

std::string summary_table(const std::vector<EvaluationReport>& reports) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%-16s %3s %5s %6s %6s %6s %6s %6s %6s %6s %6s %6s %5s %5s %6s %6s %6s %6s\n",
                "scenario", "rec", "frames", "head", "neck", "waist", "hip*", "foot*", "foot", "knee", "should", "hand",
                "mm", "mmft", "swap%", "det%", ">20%", "fr>20%");
  out << line;
  const auto px = [](const JointAccuracy& a) { return a.pixel_error.count() > 0 ? a.pixel_error.mean() : core::kNaN; };
  for (const EvaluationReport& r : reports) {
    const auto joint = [&r](const char* name) { return pooled(r, {name}); };
    double mm_core = 0;
    for (const char* name : {"head", "neck", "waist", "hip_any"})
      mm_core = std::max(mm_core, joint(name).position_error.mean());
    double max_outliers = 0.0;
    for (int i = 0; i < core::kJointCount; ++i) {
      const JointAccuracy& a = r.joints.at(std::string(core::kKeypointNames[static_cast<std::size_t>(i)]));
      max_outliers = std::max(max_outliers, a.over_20px_rate());
    }
    const double min_detected = r.lowest_level_detection_rate();
    std::snprintf(line, sizeof line,
                  "%-16s %3lld %5lld %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %6.2f %5.0f %5.0f %6.1f %6.1f "
                  "%6.1f %6.1f\n",
                  r.scenario.c_str(), static_cast<long long>(r.recordings), static_cast<long long>(r.frames),
                  px(joint("head")), px(joint("neck")), px(joint("waist")), px(joint("hip_any")), px(joint("foot_any")),
                  px(pooled(r, {"foot_left", "foot_right"})), px(pooled(r, {"knee_left", "knee_right"})),
                  px(pooled(r, {"shoulder_left", "shoulder_right"})), px(pooled(r, {"hand_left", "hand_right"})),
                  mm_core, joint("foot_any").position_error.mean(), 100.0 * r.left_right_swap_rate(),
                  100.0 * min_detected, 100.0 * max_outliers, 100.0 * r.outlier_frame_rate());
    out << line;
  }
  out << "(mean pixel errors; * left/right ignored; foot, knee, should(er), hand: both sides as labelled; mm: largest "
         "mean 3D error of head, neck, waist, hips*; mmft: feet*; det%: lowest detection rate of the joints of the "
         "model level of most frames; "
         ">20%: largest fraction of a joint's frames more than 20 px off; fr>20%: frames with any joint so)\n";
  return out.str();
}

nlohmann::json EvaluationReport::to_json() const {
  nlohmann::json joints_json = nlohmann::json::object();
  for (const auto& [name, accuracy] : joints) joints_json[name] = accuracy_json(accuracy);
  for (const auto& [name, accuracy] : any_side) joints_json[name] = accuracy_json(accuracy);
  const SwapCount left_right_all = left_right();
  nlohmann::json swaps_by_depth = nlohmann::json::object();
  for (const auto& [band, count] : left_right_by_depth) {
    swaps_by_depth[std::to_string(band)] = {{"rate", count.rate()}, {"frames", count.frames}};
  }
  return {{"recording", recording},
          {"source", source},
          {"scenario", scenario},
          {"recordings", recordings},
          {"frames", frames},
          {"frames_with_person", frames_with_person},
          {"joints", joints_json},
          {"left_right_swap_rate", left_right_all.rate()},
          {"left_right_frames", left_right_all.frames},
          {"left_right_swaps", left_right_all.swaps},
          {"left_right_swap_rate_by_depth", std::move(swaps_by_depth)},
          {"frames_with_joint_over_20px", frames_with_outlier},
          {"model_level_frames", level_frames},
          {"model_level", level_in_use()},
          {"lowest_level_detection_rate", lowest_level_detection_rate()},
          {"lowest_level_detection_rate_in_stereo_view", lowest_level_stereo_view_detection_rate()},
          {"fraction_frames_with_joint_over_20px", outlier_frame_rate()},
          {"speed",
           {{"mean_abs_error_mps", speed_error_mps.mean()},
            {"frames", speed_error_mps.count()},
            {"filtered_mean_abs_error_mps", speed_filtered_error_mps.count() > 0
                                                ? nlohmann::json(speed_filtered_error_mps.mean())
                                                : nlohmann::json(nullptr)},
            {"filtered_frames", speed_filtered_error_mps.count()}}}};
}

std::string EvaluationReport::depth_table() const {
  std::vector<std::pair<std::string, const JointAccuracy*>> rows;
  const auto add_row = [&rows](const char* label, const std::map<std::string, JointAccuracy>& from, const char* name) {
    if (const auto found = from.find(name); found != from.end()) rows.emplace_back(label, &found->second);
  };
  add_row("head", joints, "head");
  add_row("neck", joints, "neck");
  add_row("waist", joints, "waist");
  add_row("Hips *", any_side, "hip_any");
  add_row("Feet *", any_side, "foot_any");
  std::set<int> bands;
  for (const auto& [label, accuracy] : rows) {
    for (const auto& [band, stats] : accuracy->position_error_by_depth) bands.insert(band);
  }
  if (bands.empty()) return "";
  for (const auto& [band, count] : left_right_by_depth) bands.insert(band);
  std::ostringstream out;
  char cell[64];
  out << "3D error by the joint's true distance from the camera (mean mm, frames in brackets), and the feet's "
         "left/right swap rate by their mean distance:\n";
  std::snprintf(cell, sizeof cell, "%-16s", "Significant point");
  out << cell;
  for (const int band : bands) {
    std::snprintf(cell, sizeof cell, " %12s", (std::to_string(band) + " m").c_str());
    out << cell;
  }
  out << "\n";
  // One row: the label, then per band the cell format writes for by_band's entry, or "-".
  const auto write_row = [&](const std::string& label, const auto& by_band, const auto& format) {
    std::snprintf(cell, sizeof cell, "%-16s", label.c_str());
    out << cell;
    for (const int band : bands) {
      if (const auto found = by_band.find(band); found != by_band.end()) {
        format(found->second);
      } else {
        std::snprintf(cell, sizeof cell, " %12s", "-");
      }
      out << cell;
    }
    out << "\n";
  };
  for (const auto& [label, accuracy] : rows) {
    write_row(label, accuracy->position_error_by_depth, [&cell](const ErrorStats& stats) {
      std::snprintf(cell, sizeof cell, " %5.0f (%4lld)", stats.mean(), static_cast<long long>(stats.count()));
    });
  }
  if (!left_right_by_depth.empty()) {
    write_row("Feet swapped %", left_right_by_depth, [&cell](const SwapCount& count) {
      std::snprintf(cell, sizeof cell, " %5.1f (%4lld)", 100.0 * count.rate(), static_cast<long long>(count.frames));
    });
  }
  return out.str();
}

std::string EvaluationReport::to_table() const {
  std::ostringstream out;
  char line[200];
  if (!scenario.empty()) {
    out << "Scenario " << scenario;
    if (!source.empty()) out << " (" << source << ")";
    if (recordings > 1) out << ", " << recordings << " recordings pooled";
    if (!recording.empty() && recordings == 1) out << ": " << recording;
    out << "\n";
  }
  std::snprintf(line, sizeof line, "%-16s %9s %9s %9s %9s %9s %9s %9s %9s\n", "Significant point", "Average", "Min.",
                "Max.", "Std. dev.", "% height", "3D mm", ">20 px", "Detected");
  out << line;
  const auto row = [&](const std::string& label, const JointAccuracy& a) {
    if (a.visible == 0 && a.pixel_error.count() == 0) return;
    std::snprintf(line, sizeof line, "%-16s %9.2f %9.2f %9.2f %9.2f %9.2f %9.0f %9lld", label.c_str(),
                  a.pixel_error.mean(), a.pixel_error.min(), a.pixel_error.max(), a.pixel_error.stddev(),
                  100.0 * a.normalised_error.mean(), a.position_error.mean(), static_cast<long long>(a.over_20px));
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
  out << "(pixel errors in the rectified left image; * ignoring whether left and right are told apart; % height: "
         "error over the person's height in the image)\n";
  out << depth_table();
  std::snprintf(line, sizeof line,
                "frames %lld, with a person %lld; left/right feet swapped in %.1f %% of %lld frames; a joint more "
                "than 20 px off in %.1f %% of frames; speed error %.3f m/s (filtered %.3f m/s)\n",
                static_cast<long long>(frames), static_cast<long long>(frames_with_person),
                100.0 * left_right_swap_rate(), static_cast<long long>(left_right().frames),
                100.0 * outlier_frame_rate(), speed_error_mps.mean(), speed_filtered_error_mps.mean());
  out << line;
  out << "model level (frames):";
  for (int level = 1; level <= core::kMaxModelLevel; ++level) {
    if (level_frames[static_cast<std::size_t>(level)] > 0)
      out << " " << level << " (" << level_frames[static_cast<std::size_t>(level)] << ")";
  }
  std::snprintf(line, sizeof line,
                "; lowest detection rate of the level-%d joints %.1f %% (%.1f %% where both cameras see them)\n",
                level_in_use(), 100.0 * lowest_level_detection_rate(),
                100.0 * lowest_level_stereo_view_detection_rate());
  out << line;
  return out.str();
}

}  // namespace smc::eval
