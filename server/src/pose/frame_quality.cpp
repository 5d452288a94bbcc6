#include "pose/frame_quality.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "core/check.h"
#include "pose/moments.h"
#include "segment/silhouette.h"
#include "stereo/matcher.h"

namespace smc::pose {
namespace {

using core::Keypoint;

constexpr int kAreaHistoryFrames = 15;  // the running median area: half a second at 30 fps
constexpr int kMinHistory = 3;          // a median of fewer frames is no reference yet
constexpr int kCentreLevel = 1;         // the centre of mass and its vertical bar: what a limb in view keeps
constexpr int kReportLevel3 = 3;        // head, neck, waist and the lower bone: what a poor frame keeps

// The joint a joint's bone hangs from; nullopt for the waist (the root), the hips and the shoulders: their
// offset from the waist or neck is a fraction of the silhouette's width, which changes with the view (near 0
// from the side), so its relative change measures the view, not an error (measured: at level 6 the shoulders'
// detection fell from 0.93-0.98 to 0.50-0.66 with it).
std::optional<Keypoint> parent_of(Keypoint k) {
  switch (k) {
    case Keypoint::kHead:
      return Keypoint::kNeck;
    case Keypoint::kNeck:
    case Keypoint::kFootLeft:
    case Keypoint::kFootRight:
      return Keypoint::kWaist;
    case Keypoint::kKneeLeft:
      return Keypoint::kHipLeft;
    case Keypoint::kKneeRight:
      return Keypoint::kHipRight;
    case Keypoint::kHandLeft:
      return Keypoint::kShoulderLeft;
    case Keypoint::kHandRight:
      return Keypoint::kShoulderRight;
    default:
      return std::nullopt;
  }
}

double median_of(const std::deque<double>& values) {
  std::vector<double> sorted(values.begin(), values.end());
  const auto middle = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), middle, sorted.end());
  return *middle;
}

void push_bounded(std::deque<double>& history, double value, std::size_t capacity) {
  history.push_back(value);
  while (history.size() > capacity) history.pop_front();
}

double one_if_nan(double value) { return std::isfinite(value) ? value : 1.0; }

// A joint's confidence falls with the share of the person in view down to this factor, not to 0: the cut share
// counts every row that touches the edge, so a person with only the leading arm and leg beyond it already scores
// near 0 while the head and the trunk are still right (dropping them cost 6-8 points of detection on
// walk-right-left seed 13); the quality takes the share whole.
constexpr double kMinInViewFactor = 0.3;

// Drops the joints that model_level does not have, and sets the skeleton's level to it.
void keep_only_level(core::Skeleton& skeleton, int model_level) {
  const std::span<const Keypoint> kept = core::keypoints_of_level(model_level);
  for (int i = 0; i < core::kKeypointCount; ++i) {
    const auto k = static_cast<Keypoint>(i);
    if (std::find(kept.begin(), kept.end(), k) == kept.end()) skeleton[k].found = false;
  }
  skeleton.model_level = model_level;
}

}  // namespace

double combined_quality(const FrameMeasures& m) {
  const double silhouette =
      one_if_nan(m.area) * one_if_nan(m.compactness) * one_if_nan(m.disparity) * one_if_nan(m.in_view);
  const double agreement = 0.5 * (one_if_nan(m.consistency) + one_if_nan(m.limbs));
  return std::clamp(silhouette * agreement, 0.0, 1.0);
}

int cut_off_px(const cv::Mat& mask, const cv::Rect& bbox, const cv::Rect& matchable) {
  constexpr int kEdgeTolerancePx = 1;  // the closing may leave the silhouette's edge a pixel short of it
  const cv::Rect box = bbox & cv::Rect(cv::Point(), mask.size());
  if (box.empty()) return 0;
  const int left_edge = matchable.x + kEdgeTolerancePx;
  const int right_edge = matchable.x + matchable.width - 1 - kEdgeTolerancePx;
  const int top_edge = matchable.y + kEdgeTolerancePx;
  // The box's columns at or beyond each side edge: [box.x, left_end) and [right_start, box end).
  const int box_end = box.x + box.width;
  const int left_end = std::min(left_edge + 1, box_end);
  const int right_start = std::max(right_edge, box.x);
  int left = 0, right = 0, top = 0;
  if (left_end > box.x || right_start < box_end) {
    for (int y = box.y; y < box.y + box.height; ++y) {
      const cv::Mat row = mask.row(y);
      if (left_end > box.x && cv::countNonZero(row.colRange(box.x, left_end)) > 0) ++left;
      if (right_start < box_end && cv::countNonZero(row.colRange(right_start, box_end)) > 0) ++right;
    }
  }
  for (int y = box.y; y <= std::min(top_edge, box.y + box.height - 1); ++y) {
    top = std::max(top, cv::countNonZero(mask.row(y).colRange(box.x, box.x + box.width)));
  }
  return std::max({left, right, top});
}

double disparity_density(const cv::Mat& disparity16, const cv::Mat& mask, int min_valid16) {
  if (disparity16.empty() || mask.empty() || disparity16.size() != mask.size()) return core::kNaN;
  SMC_CHECK(disparity16.type() == CV_16SC1 && mask.type() == CV_8UC1, "CV_16S disparity and CV_8U mask expected");
  double inside = 0, valid = 0;
  for (int y = 0; y < mask.rows; ++y) {
    const unsigned char* m = mask.ptr<unsigned char>(y);
    const short* d = disparity16.ptr<short>(y);
    for (int x = 0; x < mask.cols; ++x) {
      if (m[x] == 0) continue;
      ++inside;
      if (d[x] >= min_valid16) ++valid;
    }
  }
  return inside > 0 ? valid / inside : core::kNaN;
}

double ratio_score(double value, double reference) {
  if (!(value > 0) || !(reference > 0)) return 0.0;
  const double ratio = std::min(value, reference) / std::max(value, reference);  // 1 equal, 0.5 half or double
  return std::clamp(2.0 * ratio - 1.0, 0.0, 1.0);
}

double length_consistency(double length, double reference, double tolerance) {
  if (!(reference > 0) || !(tolerance > 0)) return 1.0;
  return 1.0 - std::min(1.0, std::abs(length - reference) / (tolerance * reference));
}

FrameQuality::FrameQuality(const PoseOptions& options, const stereo::StereoOptions& stereo,
                           const stereo::RectifiedGeometry& geometry)
    : options_(options),
      stereo_(stereo),
      min_valid16_(std::max(1, stereo.min_disparity * stereo::kDisparityScale + 1)),
      geometry_(geometry) {
  const std::vector<std::string> errors = options.validate();
  SMC_CHECK(errors.empty(), errors.front());
}

void FrameQuality::reset() {
  areas_.clear();
  for (std::deque<double>& history : lengths_) history.clear();
  has_time_ = false;
}

double FrameQuality::limb_length_m(const core::Skeleton& skeleton, Keypoint joint, double depth_m) const {
  const std::optional<Keypoint> parent = parent_of(joint);
  if (!parent || !skeleton[joint].found || !skeleton[*parent].found || geometry_.focal_px <= 0) return core::kNaN;
  return cv::norm(skeleton[joint].pixel - skeleton[*parent].pixel) * depth_m / geometry_.focal_px;
}

// Limb consistency of each joint into its confidence; the mean over the joints that had a reference.
double FrameQuality::score_limbs(core::Skeleton& skeleton, double depth_m) {
  double sum = 0;
  int count = 0;
  std::array<double, core::kJointCount> lengths{};
  for (int i = 0; i < core::kJointCount; ++i) {
    const auto k = static_cast<Keypoint>(i);
    lengths[static_cast<std::size_t>(i)] = depth_m > 0 ? limb_length_m(skeleton, k, depth_m) : core::kNaN;
  }
  for (int i = 0; i < core::kJointCount; ++i) {
    const auto index = static_cast<std::size_t>(i);
    const double length = lengths[index];
    if (!std::isfinite(length)) continue;
    std::deque<double>& history = lengths_[index];
    core::KeypointEstimate& joint = skeleton[static_cast<Keypoint>(i)];
    if (static_cast<int>(history.size()) >= kMinHistory) {
      const double consistency = length_consistency(length, median_of(history), options_.limb_tolerance_ratio);
      joint.confidence *= consistency;
      sum += consistency;
      ++count;
    }
    // Only measurements build the reference: a predicted joint would confirm the track with itself.
    if (joint.track != core::TrackState::kPredicted) {
      push_bounded(history, length, static_cast<std::size_t>(options_.limb_history_frames));
    }
  }
  return count > 0 ? sum / count : core::kNaN;
}

void FrameQuality::choose_level(core::Skeleton& skeleton, const segment::Silhouette& person, double quality) const {
  for (int i = 0; i < core::kJointCount; ++i) {
    const auto k = static_cast<Keypoint>(i);
    core::KeypointEstimate& joint = skeleton[k];
    if (k != Keypoint::kWaist && joint.found && joint.confidence < options_.min_joint_confidence) joint.found = false;
  }
  // A dropped joint leaves the level as it is: lowering it for one joint would drop the others of the level
  // too (measured: detection fell by 2-5 % in tour, turn, walk-away). An explicit level is what was asked for.
  if (options_.model_level != 0 || skeleton.model_level <= kReportLevel3) return;
  if (!(quality < options_.min_frame_quality)) return;
  keep_only_level(skeleton, kReportLevel3);
  // Level 3 needs its lower bone end (report 3.4): the lower body's centre column at the lowest row.
  const BodyRegions regions = body_regions(person.mask, person.bbox & cv::Rect(cv::Point(), person.mask.size()));
  core::KeypointEstimate& end = skeleton[Keypoint::kLowerEnd];
  const core::KeypointEstimate& waist = skeleton[Keypoint::kWaist];
  end = core::KeypointEstimate{};
  end.found = true;
  end.pixel = {regions.lower.area_px > 0 ? regions.lower.centroid.x : waist.pixel.x,
               static_cast<double>(person.bbox.y + person.bbox.height - 1)};
  if (person.disparity_px > 0) {
    end.position_m = geometry_.reproject(end.pixel, person.disparity_px);
    end.depth = core::DepthSource::kBodyDepth;
  }
  end.confidence = waist.confidence * quality;
}

FrameMeasures FrameQuality::apply(core::Skeleton& skeleton, const segment::Silhouette& person,
                                  const cv::Mat& disparity16, double time_s) {
  FrameMeasures m;
  if (skeleton.model_level <= 0 || !person.found) return m;
  if (has_time_ && (time_s <= last_time_s_ || time_s - last_time_s_ > kMaxGapS)) reset();
  has_time_ = true;
  last_time_s_ = time_s;

  if (static_cast<int>(areas_.size()) >= kMinHistory) m.area = ratio_score(person.area_px, median_of(areas_));
  push_bounded(areas_, person.area_px, kAreaHistoryFrames);
  const double box_area = static_cast<double>(person.bbox.area());
  if (box_area > 0) m.compactness = std::min(1.0, person.area_px / box_area / options_.full_fill_ratio);
  // Only the silhouette's box holds mask pixels: the rest of the frame need not be read.
  const cv::Rect box = person.bbox & cv::Rect(cv::Point(), person.mask.size());
  const double density = disparity16.size() == person.mask.size()
                             ? disparity_density(disparity16(box), person.mask(box), min_valid16_)
                             : core::kNaN;
  if (std::isfinite(density)) m.disparity = std::min(1.0, density / options_.full_disparity_density);
  bool limb_only = false;
  if (!box.empty()) {
    const cv::Rect matchable = stereo::matchable_area(person.mask.size(), stereo_, person.disparity_px);
    const int cut_px = cut_off_px(person.mask, box, matchable);
    m.in_view = 1.0 - std::min(1.0, static_cast<double>(cut_px) / box.height);
    limb_only = cut_px > 0 && segment::silhouette_height_m(person, geometry_) < options_.min_cut_height_m;
  }

  double innovation_sum = 0;
  int compared = 0;
  for (int i = 0; i < core::kJointCount; ++i) {
    const core::KeypointEstimate& joint = skeleton[static_cast<Keypoint>(i)];
    if (!joint.found || !std::isfinite(joint.innovation)) continue;
    innovation_sum += 1.0 - std::min(1.0, joint.innovation);
    ++compared;
  }
  if (compared > 0) m.consistency = innovation_sum / compared;

  const double depth_m = person.depth_m > 0 ? person.depth_m : skeleton[Keypoint::kWaist].position_m.z;
  m.limbs = score_limbs(skeleton, depth_m);
  skeleton.quality = combined_quality(m);
  for (int i = 0; i < core::kJointCount; ++i) {
    core::KeypointEstimate& joint = skeleton[static_cast<Keypoint>(i)];
    joint.confidence = std::clamp(joint.confidence * std::max(kMinInViewFactor, one_if_nan(m.in_view)), 0.0, 1.0);
  }
  if (limb_only) {
    keep_only_level(skeleton, kCentreLevel);
  } else {
    choose_level(skeleton, person, skeleton.quality);
  }
  return m;
}

}  // namespace smc::pose
