#include "pose/limb_finders.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/validation.h"
#include "pose/joint_finders.h"

namespace smc::pose {
namespace {

constexpr double kStepPx = 0.5;
constexpr double kEdgeGapPx = 1.0;                  // a scan to an edge steps over one background pixel
constexpr double kKneeSearchRatio = 0.10;           // how far across the leg's line the knee's run may lie
constexpr double kMinKneeT = 0.2, kMaxKneeT = 0.8;  // the knee lies between hip and foot
constexpr double kFrontShoulderHalfRatio = 0.145;   // neck to the silhouette edge seen from the front
// A raised arm: a piece of the silhouette apart from the head's, in the part from this far above the neck (body
// heights; the shoulders' tops reach about 0.04) up to a hand's reach above it, of at least this area there (a
// forearm and hand are about 0.03 x 0.15 body heights; less is a fattened edge or noise).
constexpr double kRaisedHandAboveNeckRatio = 0.06;
constexpr double kRaisedHandReachRatio = 0.45;
constexpr double kMinRaisedArmAreaRatio = 0.0012;

cv::Point2d across_of(const cv::Point2d& up) { return {-up.y, up.x}; }

// The nearest silhouette point to p on the line through p along direction, within max_px of it.
std::optional<cv::Point2d> nearest_inside_along(const cv::Mat& mask, const cv::Point2d& p, const cv::Point2d& direction,
                                                double max_px) {
  for (double offset = 0.0; offset <= max_px; offset += kStepPx) {
    if (inside(mask, p + direction * offset)) return p + direction * offset;
    if (offset > 0.0 && inside(mask, p - direction * offset)) return p - direction * offset;
  }
  return std::nullopt;
}

// Distance from `from` to the silhouette edge along direction (0 when from is not inside).
double distance_to_edge(const cv::Mat& mask, const cv::Point2d& from, const cv::Point2d& direction) {
  const std::optional<cv::Point2d> edge = march_to_edge(mask, from, direction, kEdgeGapPx);
  return edge ? (*edge - from).dot(direction) : 0.0;
}

// The best-scoring silhouette pixel of one side of a hand search.
struct HandSearch {
  std::optional<cv::Point2d> tip;
  double score = 0.0;
  void offer(const cv::Point2d& p, double candidate_score) {
    if (candidate_score > score) {
      score = candidate_score;
      tip = p;
    }
  }
};

}  // namespace

std::vector<std::string> LimbOptions::validate() const {
  core::Validator v("pose.limbs");
  v.in_range("knee_height_ratio", knee_height_ratio, 0.1, 0.5);
  v.in_range("max_leg_width_ratio", max_leg_width_ratio, 0.02, 0.3);
  v.in_range("knee_inset_ratio", knee_inset_ratio, 0.0, 0.1);
  v.in_range("edge_fattening_px", edge_fattening_px, 0.0, 20.0);
  v.in_range("shoulder_inset_ratio", shoulder_inset_ratio, 0.0, 0.1);
  v.in_range("shoulder_max_half_ratio", shoulder_max_half_ratio, 0.05, 0.5);
  v.in_range("shoulder_band_ratio", shoulder_band_ratio, 0.0, 0.1);
  v.in_range("hand_top_ratio", hand_top_ratio, 0.0, 0.6);
  v.in_range("hand_bottom_ratio", hand_bottom_ratio, hand_top_ratio, 0.8);
  v.in_range("hand_inset_ratio", hand_inset_ratio, 0.0, 0.1);
  v.in_range("min_hand_reach_ratio", min_hand_reach_ratio, 0.0, 0.3);
  return v.take();
}

std::optional<cv::Point2d> find_knee(const cv::Mat& mask, const cv::Point2d& hip, const cv::Point2d& foot,
                                     double bottom_y, const cv::Point2d& up, double height_px,
                                     const LimbOptions& options) {
  const cv::Point2d across = across_of(up);
  // Where the hip-foot line reaches the knee's height (half way when the foot is level with the hip).
  const double knee_y = bottom_y - options.knee_height_ratio * height_px;
  const double t = foot.y > hip.y ? std::clamp((knee_y - hip.y) / (foot.y - hip.y), kMinKneeT, kMaxKneeT) : 0.5;
  const cv::Point2d guess = hip + (foot - hip) * t;
  const std::optional<cv::Point2d> start = nearest_inside_along(mask, guess, across, kKneeSearchRatio * height_px);
  if (!start) return std::nullopt;
  // The silhouette's run across the leg at the knee's height.
  const cv::Point2d low = *start - across * distance_to_edge(mask, *start, -across);
  const cv::Point2d high = *start + across * distance_to_edge(mask, *start, across);
  const double width_px = (high - low).dot(across) + 1.0;
  if (width_px <= options.max_leg_width_ratio * height_px) return 0.5 * (low + high);  // the leg's medial line
  // Both legs in one run: the knee lies just inside the edge on its own leg's side.
  const double inset_px = std::min(options.knee_inset_ratio * height_px + options.edge_fattening_px, 0.5 * width_px);
  return (guess - low).dot(across) < (high - guess).dot(across) ? low + across * inset_px : high - across * inset_px;
}

std::optional<std::array<cv::Point2d, 2>> find_shoulders(const cv::Mat& mask, const cv::Point2d& neck,
                                                         const cv::Point2d& up, double height_px, double side_share,
                                                         const LimbOptions& options) {
  if (!near_inside(mask, neck)) return std::nullopt;
  const cv::Point2d across = across_of(up);
  const double band_px = options.shoulder_band_ratio * height_px;
  std::array<double, 2> half{};  // widest half width on the -across and +across sides
  for (std::size_t side = 0; side < 2; ++side) {
    const cv::Point2d direction = side == 0 ? -across : across;
    for (double along = -band_px; along <= band_px; along += 1.0) {
      half[side] = std::max(half[side], distance_to_edge(mask, neck + up * along, direction));
    }
  }
  // An arm held out widens its side far beyond the shoulder: that side takes the other's width, or the front
  // view's when both are held out.
  const double max_half_px = options.shoulder_max_half_ratio * height_px;
  const double front_half_px = kFrontShoulderHalfRatio * height_px;
  const std::array<bool, 2> held_out = {half[0] > max_half_px, half[1] > max_half_px};
  for (std::size_t side = 0; side < 2; ++side) {
    if (held_out[side]) half[side] = held_out[1 - side] ? front_half_px : half[1 - side];
  }
  if (half[0] <= 0.0 && half[1] <= 0.0) return std::nullopt;
  // Seen from the side the edges are the chest and the back, fattened by the SAD window like every edge; seen
  // from the front, shoulder_inset_ratio (fitted there) already holds it.
  const double inset_px = options.shoulder_inset_ratio * height_px + side_share * options.edge_fattening_px;
  return std::array<cv::Point2d, 2>{neck - across * std::max(0.0, half[0] - inset_px),
                                    neck + across * std::max(0.0, half[1] - inset_px)};
}

// The end of a raised arm on the -across and +across sides, where there is one.
std::array<std::optional<cv::Point2d>, 2> raised_hands(const cv::Mat& mask, const cv::Point2d& neck,
                                                       const cv::Point2d& head, const cv::Point2d& up,
                                                       double height_px) {
  std::array<std::optional<cv::Point2d>, 2> raised;
  std::array<int, 2> raised_area{};
  // Above the shoulders the silhouette is the head and, apart from it, any raised arm: the pieces of that part
  // of the mask, the head's being the one under the head point.
  const cv::Rect image(0, 0, mask.cols, mask.rows);
  const int top = static_cast<int>(std::floor(neck.y - kRaisedHandReachRatio * height_px));
  const int bottom = static_cast<int>(std::floor(neck.y - kRaisedHandAboveNeckRatio * height_px));
  const int reach = static_cast<int>(std::ceil(kRaisedHandReachRatio * height_px));
  const cv::Rect above =
      cv::Rect(static_cast<int>(std::floor(neck.x)) - reach, top, 2 * reach + 1, bottom - top + 1) & image;
  const cv::Point head_at(static_cast<int>(std::lround(head.x)) - above.x,
                          static_cast<int>(std::lround(head.y)) - above.y);
  if (above.empty() || !cv::Rect(0, 0, above.width, above.height).contains(head_at)) return raised;
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask(above), labels, stats, centroids, 8, CV_32S);
  const int head_label = labels.at<int>(head_at);
  if (head_label == 0) return raised;  // the head point is off the silhouette: no head to tell an arm from
  const cv::Point2d across = across_of(up);
  const int min_area = static_cast<int>(std::ceil(kMinRaisedArmAreaRatio * height_px * height_px));
  for (int label = 1; label < count; ++label) {
    const int area = stats.at<int>(label, cv::CC_STAT_AREA);
    if (label == head_label || area < min_area) continue;
    // The piece's highest row, at the middle of its pixels there: the hand's end.
    const int y = stats.at<int>(label, cv::CC_STAT_TOP);
    const int* row = labels.ptr<int>(y);
    int first = -1, last = -1;
    for (int x = 0; x < labels.cols; ++x) {
      if (row[x] != label) continue;
      if (first < 0) first = x;
      last = x;
    }
    const cv::Point2d tip(above.x + 0.5 * (first + last), above.y + y);
    const cv::Point2d centre(above.x + centroids.at<double>(label, 0), above.y + centroids.at<double>(label, 1));
    const std::size_t side = (centre - head).dot(across) < 0.0 ? 0 : 1;
    if (area > raised_area[side]) {  // the larger piece on a side is the arm
      raised_area[side] = area;
      raised[side] = tip;
    }
  }
  return raised;
}

std::optional<std::array<cv::Point2d, 2>> find_hands(const cv::Mat& mask, const cv::Point2d& neck,
                                                     const cv::Point2d& waist, const cv::Point2d& head,
                                                     const cv::Point2d& up, double height_px,
                                                     const LimbOptions& options) {
  const cv::Point2d across = across_of(up);
  const double top_px = options.hand_top_ratio * height_px, bottom_px = options.hand_bottom_ratio * height_px;
  // The body's axis: the line through neck and waist (the trunk), along which "beside" is measured.
  cv::Point2d axis = waist - neck;
  const double axis_length = cv::norm(axis);
  axis = axis_length > 0.0 ? axis * (1.0 / axis_length) : -up;
  const cv::Point2d axis_across(-axis.y, axis.x);
  const double sign = axis_across.dot(across) >= 0.0 ? 1.0 : -1.0;  // measure along +across
  // The rows the band can cover (the axis leans at most ~25 degrees).
  const int first_row = std::max(0, static_cast<int>(std::floor(neck.y + 0.85 * top_px)) - 1);
  const int last_row = std::min(mask.rows - 1, static_cast<int>(std::ceil(neck.y + bottom_px)) + 1);
  std::array<HandSearch, 2> band;  // outermost pixel on the -across and +across sides
  for (int y = first_row; y <= last_row; ++y) {
    const unsigned char* row = mask.ptr<unsigned char>(y);
    for (int x = 0; x < mask.cols; ++x) {
      if (row[x] == 0) continue;
      const cv::Point2d p(x, y);
      const double below = (p - neck).dot(-up);
      if (below < top_px || below > bottom_px) continue;
      const double beside = sign * (p - neck).dot(axis_across);
      band[beside < 0.0 ? 0 : 1].offer(p, std::abs(beside));
    }
  }
  const std::array<std::optional<cv::Point2d>, 2> raised = raised_hands(mask, neck, head, up, height_px);
  const double min_reach_px = options.min_hand_reach_ratio * height_px;
  const double inset_px = options.hand_inset_ratio * height_px;
  std::array<cv::Point2d, 2> hands;
  for (std::size_t side = 0; side < 2; ++side) {
    if (raised[side]) {
      hands[side] = *raised[side] - up * inset_px;  // the hand's centre lies down the raised arm
    } else if (band[side].tip && band[side].score >= min_reach_px) {
      hands[side] = *band[side].tip + (side == 0 ? across : -across) * inset_px;
    } else {
      return std::nullopt;
    }
  }
  return hands;
}

std::optional<Limbs> find_limbs(const cv::Mat& mask, const LimbInputs& in, const LimbOptions& options) {
  const double trunk_px = cv::norm(in.neck - in.waist);
  if (in.height_px <= 0.0 || trunk_px <= 0.0) return std::nullopt;
  const cv::Point2d up = (in.neck - in.waist) * (1.0 / trunk_px);
  const cv::Rect box = cv::boundingRect(mask);
  if (box.empty()) return std::nullopt;
  const double bottom_y = box.y + box.height - 1;
  Limbs limbs;
  for (std::size_t side = 0; side < 2; ++side) {
    const std::optional<cv::Point2d> knee =
        find_knee(mask, in.hips[side], in.feet[side], bottom_y, up, in.height_px, options);
    if (!knee) return std::nullopt;
    limbs.knees[side] = *knee;
  }
  const std::optional<std::array<cv::Point2d, 2>> shoulders =
      find_shoulders(mask, in.neck, up, in.height_px, in.side_share, options);
  const std::optional<std::array<cv::Point2d, 2>> hands =
      find_hands(mask, in.neck, in.waist, in.head, up, in.height_px, options);
  if (!shoulders || !hands) return std::nullopt;
  const cv::Point2d across = across_of(up);
  // Candidates are ordered along +across; index 0 is the person's left when the left hip is on that side.
  const bool left_hip_first = (in.hips[0] - in.hips[1]).dot(across) <= 0.0;
  const std::size_t left_shoulder = left_hip_first ? 0 : 1;
  limbs.shoulders = {(*shoulders)[left_shoulder], (*shoulders)[1 - left_shoulder]};
  // Seen from the side, the left arm swings forward with the right leg: the left hand is on the right foot's side.
  const bool left_hand_first = in.side_view ? (in.feet[1] - in.feet[0]).dot(across) <= 0.0 : left_hip_first;
  const std::size_t left_hand = left_hand_first ? 0 : 1;
  limbs.hands = {(*hands)[left_hand], (*hands)[1 - left_hand]};
  return limbs;
}

}  // namespace smc::pose
