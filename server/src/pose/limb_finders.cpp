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
// An arm held out sideways, its hand between that part and the hands' band: the outermost pixel of those rows
// when it lies this far beside the body's axis (body heights; the shoulders' edge seen from the front lies at
// 0.145, fattened by a few pixels) and this much farther out than the band's outermost pixel (the SAD
// fattening beside a near person's shoulder reaches as far out lower down too).
constexpr double kHeldOutArmRatio = 0.25;
constexpr double kHeldOutBeyondBandRatio = 0.1;
// The hands' left/right (left_hand_leads): the shoulder joints are 0.21 body heights apart and the hip joints
// 0.1 (synth/body_model.h), so the shoulders' offset is 2.1 times the hips'; the hands' forward separation is
// a fraction of the feet's (fitted at 0.5 on the synthetic walks: the swing lags the stride and the feet's
// image positions carry the level-5 labels' noise).
constexpr double kShoulderSeparationRatio = 0.21;
constexpr double kShouldersPerHips = 2.1;
constexpr double kArmSwingPerStride = 0.5;
// The arm swings with the opposite thigh's angle, and the thigh leads the foot's position (it swings forward first,
// the knee straightens after): walking, the feet are read where their image velocities take them this many frames
// ahead. Where the feet pass each other their positions alone say little about the arms, which are already apart.
// At 1 frame (30 fps) the hands more than 20 px off (left and right summed) went 136 -> 113 on seeds 201-203 and
// 610 -> 487 on 301-308/101/102, the frames with any joint so 184 -> 167 and 763 -> 677, no scenario with more of
// either; 0.5 and 1.5 frames measured 111 and 122 on 201-203, and a lag (-2 frames) 261. Standing (no heading) the
// feet's velocities are noise and the waving arm does not follow them: on stand-wave (301-308/101/102) they went 86 ->
// 106 until left out.
constexpr double kArmLeadFrames = 1.0;
// The share of edge_fattening_px by which a hand's edge seen from the front is fattened (fitted on walk-toward
// and walk-away at 320x240).
constexpr double kFrontHandFattening = 0.5;
constexpr double kHiddenHandShare = 0.5;    // a hidden hand moves this share of the way from the edge to the axis
constexpr double kNeckHeightRatio = 0.818;  // the neck (between the shoulder joints) over the floor, body heights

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

// A silhouette pixel of the hands' band: how far below the neck and beside the body's axis it lies.
struct BandPixel {
  cv::Point2d at;
  double below = 0.0, beside = 0.0;
  std::size_t side = 0;  // 0 on the -across side of the axis, 1 on the +across side
};

}  // namespace

std::vector<std::string> LimbOptions::validate() const {
  core::Validator v("pose.limbs");
  v.in_range("knee_height_ratio", knee_height_ratio, 0.1, 0.5);
  v.in_range("knee_height_ratio_walking", knee_height_ratio_walking, 0.1, 0.5);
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
  v.in_range("hand_edge_tolerance_px", hand_edge_tolerance_px, 0.0, 20.0);
  v.in_range("hand_side_lift_share", hand_side_lift_share, 0.0, 2.0);
  v.in_range("hand_over_trunk_ratio", hand_over_trunk_ratio, 0.0, 0.5);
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

// The hand of a raised arm on the -across and +across sides, where there is one: inset_px from the arm's end
// toward its piece's centroid (down the forearm, so the point stays on the arm when it leans).
std::array<std::optional<cv::Point2d>, 2> raised_hands(const cv::Mat& mask, const cv::Point2d& neck,
                                                       const cv::Point2d& head, const cv::Point2d& up, double height_px,
                                                       double inset_px) {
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
      const double to_centre = cv::norm(centre - tip);
      const cv::Point2d down_arm = to_centre > 0.0 ? (centre - tip) * (1.0 / to_centre) : -up;
      raised[side] = tip + down_arm * inset_px;
    }
  }
  return raised;
}

namespace {

// A band of rows on either side of the body's axis: the outermost distance from the axis, and of the pixels
// within the edge's raggedness of it the lowest (a hand's end) and their mean distance below the neck.
struct HandBand {
  cv::Point2d outward_of_first;  // unit direction away from the axis on the -across side
  std::array<double, 2> outermost{};
  std::array<std::optional<BandPixel>, 2> tip;
  std::array<double, 2> outer_below_sum{};
  std::array<int, 2> outer_count{};
};

// Calls visit(pixel) for every silhouette pixel from from_px to to_px below the neck, with its distance beside
// the axis (axis_across, pointing along +across); the band is walked again rather than stored, so that no pixel
// list is allocated per frame.
template <typename Visit>
void for_each_pixel_between(const cv::Mat& mask, const cv::Point2d& neck, const cv::Point2d& up,
                            const cv::Point2d& axis_across, double from_px, double to_px, Visit visit) {
  // The rows the part can cover (the axis leans at most ~25 degrees; a part starting above the neck reaches up
  // by more than its distance along the axis, one below it by less).
  const int first_row = std::max(0, static_cast<int>(std::floor(neck.y + (from_px < 0.0 ? 1.15 : 0.85) * from_px)) - 1);
  const int last_row = std::min(mask.rows - 1, static_cast<int>(std::ceil(neck.y + to_px)) + 1);
  for (int y = first_row; y <= last_row; ++y) {
    const unsigned char* row = mask.ptr<unsigned char>(y);
    for (int x = 0; x < mask.cols; ++x) {
      if (row[x] == 0) continue;
      const cv::Point2d p(x, y);
      const double below = (p - neck).dot(-up);
      if (below < from_px || below > to_px) continue;
      const double beside = (p - neck).dot(axis_across);
      visit(BandPixel{p, below, std::abs(beside), beside < 0.0 ? std::size_t{0} : std::size_t{1}});
    }
  }
}

// The unit direction across the body's axis (the line through neck and waist, the trunk), along +across.
cv::Point2d axis_across_of(const cv::Point2d& neck, const cv::Point2d& waist, const cv::Point2d& up) {
  cv::Point2d axis = waist - neck;
  const double axis_length = cv::norm(axis);
  axis = axis_length > 0.0 ? axis * (1.0 / axis_length) : -up;
  const cv::Point2d axis_across(-axis.y, axis.x);
  return axis_across.dot(across_of(up)) < 0.0 ? -axis_across : axis_across;
}

// The rows from from_px to to_px below the neck (negative: above it).
HandBand scan_hand_band(const cv::Mat& mask, const cv::Point2d& neck, const cv::Point2d& waist, const cv::Point2d& up,
                        double from_px, double to_px, const LimbOptions& options) {
  const cv::Point2d axis_across = axis_across_of(neck, waist, up);
  HandBand band;
  band.outward_of_first = -axis_across;
  for_each_pixel_between(mask, neck, up, axis_across, from_px, to_px, [&band](const BandPixel& px) {
    band.outermost[px.side] = std::max(band.outermost[px.side], px.beside);
  });
  // The hand's end: across, the outermost pixel; along the body, the lowest pixel within the edge's raggedness
  // of it (a hanging arm's outer edge runs nearly along the axis, so the outermost pixel alone lies anywhere
  // from the elbow down; the hand is the arm's lowest part).
  for_each_pixel_between(mask, neck, up, axis_across, from_px, to_px, [&band, &options](const BandPixel& px) {
    const std::optional<BandPixel>& best = band.tip[px.side];
    if (px.beside < band.outermost[px.side] - options.hand_edge_tolerance_px) return;
    if (!best || px.below > best->below) band.tip[px.side] = px;
    band.outer_below_sum[px.side] += px.below;
    ++band.outer_count[px.side];
  });
  return band;
}

// The end of an arm held out sideways on each side, where there is one: in the rows from the raised arms' part
// down to the hands' band (`arms`), the outermost pixel's distance beside the axis, at the mean height of the
// pixels within the edge's raggedness of it, when that lies beyond kHeldOutArmRatio of the height and
// kHeldOutBeyondBandRatio beyond the hands' band's own outermost pixel.
std::array<std::optional<cv::Point2d>, 2> held_out_hands(const HandBand& arms, const HandBand& band,
                                                         const cv::Point2d& neck, const cv::Point2d& up,
                                                         double height_px) {
  std::array<std::optional<cv::Point2d>, 2> ends;
  for (std::size_t side = 0; side < 2; ++side) {
    const double outermost = arms.outermost[side];
    const bool held_out = outermost >= kHeldOutArmRatio * height_px &&
                          outermost >= band.outermost[side] + kHeldOutBeyondBandRatio * height_px;
    if (arms.outer_count[side] == 0 || !held_out) continue;
    const cv::Point2d outward = side == 0 ? arms.outward_of_first : -arms.outward_of_first;
    ends[side] = neck - up * (arms.outer_below_sum[side] / arms.outer_count[side]) + outward * outermost;
  }
  return ends;
}

}  // namespace

std::optional<std::array<cv::Point2d, 2>> find_hands(const cv::Mat& mask, const cv::Point2d& neck,
                                                     const cv::Point2d& waist, const cv::Point2d& head,
                                                     const cv::Point2d& up, double height_px, double side_share,
                                                     const LimbOptions& options) {
  const HandBand band = scan_hand_band(mask, neck, waist, up, options.hand_top_ratio * height_px,
                                       options.hand_bottom_ratio * height_px, options);
  // The silhouette's edge lies outside the hand by the edge's fattening, as at the knees, and so does a raised
  // hand's top (its fingertips). Seen from the front a hanging hand is edge-on, a couple of pixels thick, and the
  // SAD window over it is mostly background, so it fattens less. Seen from the side the swung hand's lowest
  // pixel is its fattened lower edge (seen from the front the band ends above the hanging hand's lower edge):
  // its centre lies above it by part of the fattening.
  const double hand_half_px = options.hand_inset_ratio * height_px;
  const double fattening_share = kFrontHandFattening + (1.0 - kFrontHandFattening) * side_share;
  const double inset_px = hand_half_px + fattening_share * options.edge_fattening_px;
  const double lift_px = side_share * options.hand_side_lift_share * options.edge_fattening_px;
  const std::array<std::optional<cv::Point2d>, 2> raised = raised_hands(mask, neck, head, up, height_px, inset_px);
  const HandBand arms = scan_hand_band(mask, neck, waist, up, -kRaisedHandAboveNeckRatio * height_px,
                                       options.hand_top_ratio * height_px, options);
  const std::array<std::optional<cv::Point2d>, 2> held_out = held_out_hands(arms, band, neck, up, height_px);
  std::array<cv::Point2d, 2> hands;
  for (std::size_t side = 0; side < 2; ++side) {
    const cv::Point2d outward = side == 0 ? band.outward_of_first : -band.outward_of_first;
    if (raised[side]) {
      hands[side] = *raised[side];
    } else if (held_out[side]) {
      hands[side] = *held_out[side] - outward * inset_px;  // in from the arm's end onto the hand's centre
    } else if (band.tip[side] && band.outermost[side] >= options.min_hand_reach_ratio * height_px) {
      // The lowest outer pixel moved out to the outermost distance, then in onto the hand's centre.
      const BandPixel& tip = *band.tip[side];
      hands[side] = tip.at + outward * (band.outermost[side] - tip.beside - inset_px) + up * lift_px;
      // An edge within the trunk's own half width is the trunk's: the hand is over or behind the trunk,
      // anywhere between the axis and that edge; half way errs least.
      if (band.outermost[side] < options.hand_over_trunk_ratio * height_px) {
        hands[side] -= outward * (kHiddenHandShare * (hands[side] - neck).dot(outward));
      }
    } else {
      return std::nullopt;
    }
  }
  return hands;
}

namespace {

// The body height the hands' band is measured in: an arm raised above the head stretches the silhouette's extent
// along its axis, so the height is at most the neck's over the floor (the shoulder joints at 0.818 of it).
double hands_height_px(const LimbInputs& in, double bottom_y) {
  const double neck_over_floor_px = bottom_y - in.neck.y;
  return neck_over_floor_px > 0.0 ? std::min(in.height_px, neck_over_floor_px / kNeckHeightRatio) : in.height_px;
}

// Whether the left hand lies farther along +across than the right, from where the arm model puts the hands:
// the left one is out by the shoulders' separation on the person's left, and forward as far as the right foot
// is ahead of the left a frame from now (the arm swings with the other side's leg, kArmLeadFrames). The person's left
// on the image is read from the hips' order (scaled to the shoulders' separation) and, with a heading, from the heading
// itself (its left, (-z, x) on the floor, has image x -z); seen from the side the lateral terms vanish and the feet
// decide, seen from the front the feet stand side by side and the lateral terms decide, and on a diagonal both count.
bool left_hand_leads(const LimbInputs& in, const cv::Point2d& across) {
  const double hips_lateral = kShouldersPerHips * (in.hips[0] - in.hips[1]).dot(across);
  const double heading_lateral = in.heading ? kShoulderSeparationRatio * in.height_px * -in.heading->y * across.x : 0.0;
  const double lead_frames = in.heading ? kArmLeadFrames : 0.0;
  const cv::Point2d left_foot = in.feet[0] + lead_frames * in.feet_velocity[0];
  const cv::Point2d right_foot = in.feet[1] + lead_frames * in.feet_velocity[1];
  const double swing = kArmSwingPerStride * (right_foot - left_foot).dot(across);
  return hips_lateral + heading_lateral + swing > 0.0;
}

}  // namespace

std::optional<Limbs> find_limbs(const cv::Mat& mask, const LimbInputs& in, const LimbOptions& options) {
  const double trunk_px = cv::norm(in.neck - in.waist);
  if (in.height_px <= 0.0 || trunk_px <= 0.0) return std::nullopt;
  const cv::Point2d up = (in.neck - in.waist) * (1.0 / trunk_px);
  const cv::Rect box = cv::boundingRect(mask);
  if (box.empty()) return std::nullopt;
  const double bottom_y = box.y + box.height - 1;
  LimbOptions knee_options = options;
  if (in.heading) knee_options.knee_height_ratio = options.knee_height_ratio_walking;
  Limbs limbs;
  for (std::size_t side = 0; side < 2; ++side) {
    const std::optional<cv::Point2d> knee =
        find_knee(mask, in.hips[side], in.feet[side], bottom_y, up, in.height_px, knee_options);
    if (!knee) return std::nullopt;
    limbs.knees[side] = *knee;
  }
  const std::optional<std::array<cv::Point2d, 2>> shoulders =
      find_shoulders(mask, in.neck, up, in.height_px, in.side_share, options);
  const std::optional<std::array<cv::Point2d, 2>> hands =
      find_hands(mask, in.neck, in.waist, in.head, up, hands_height_px(in, bottom_y), in.side_share, options);
  if (!shoulders || !hands) return std::nullopt;
  const cv::Point2d across = across_of(up);
  // Candidates are ordered along +across; index 0 is the person's left when the left hip is on that side.
  const bool left_hip_first = (in.hips[0] - in.hips[1]).dot(across) <= 0.0;
  const std::size_t left_shoulder = left_hip_first ? 0 : 1;
  limbs.shoulders = {(*shoulders)[left_shoulder], (*shoulders)[1 - left_shoulder]};
  const std::size_t left_hand = left_hand_leads(in, across) ? 1 : 0;
  limbs.hands = {(*hands)[left_hand], (*hands)[1 - left_hand]};
  return limbs;
}

}  // namespace smc::pose
