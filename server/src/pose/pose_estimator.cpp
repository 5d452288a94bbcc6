#include "pose/pose_estimator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <optional>

#include "core/check.h"
#include "pose/joint_depth.h"
#include "pose/joint_finders.h"
#include "pose/left_right.h"
#include "pose/leg_depth_split.h"
#include "pose/limb_finders.h"
#include "pose/moments.h"
#include "stereo/stereo_options.h"

namespace smc::pose {
namespace {

using core::Keypoint;

constexpr double kHeadGapRatio = 0.05;  // holes in the neck or head that the march walks over
constexpr double kMinHeadGapPx = 3.0;
constexpr double kHeadStartRatio = 0.25;        // the march may start this far (body heights) below the body
constexpr double kHipGapPx = 1.0;               // the hip scan must not jump over to a hanging arm
constexpr double kMinHeadRiseRatio = 0.2;       // the head top lies at least this far above the waist
constexpr double kMinFootSpreadRatio = 0.12;    // feet closer than this (in x, of the height) may be one foot
constexpr double kLegSpacingRatio = 0.12;       // the legs' spacing across, walking, body heights
constexpr double kHeadWindowRatio = 0.06;       // half width of the head search around its column, body heights
constexpr double kSideDepthRadiusRatio = 0.04;  // ROI radius of the left/right depth comparison
constexpr double kFootDepthRaiseRatio = 0.12;   // feet: depth compared on the shin, this far above the foot
constexpr double kMinHalfWidthPx = 1.0;
constexpr double kCrownWindowRatio = 0.12;    // half width (body heights) around the centroid's column for the crown
constexpr double kCrownBandRatio = 0.02;      // the crown's edge is measured this far (body heights) either side
constexpr double kMinCrownStep = 6.0;         // grey levels: a weaker step is texture, not the head's outline
constexpr double kCrownAboveTopRatio = 0.04;  // a crown this far (body heights) above the head march's end wins
// A head's lost top (PoseOptions::lost_crown_share) is searched up to this far above the crown (body heights).
constexpr double kMaxLostCrownRatio = 0.15;
constexpr int kMinBackgroundSamples = 10;             // disparities outside the mask above the head: fewer say nothing
constexpr double kMaxLeanRad = 25.0 * CV_PI / 180.0;  // an axis farther from vertical is pulled by the arms
constexpr double kConfidenceDirect = 1.0, kConfidenceRoi = 0.8, kConfidenceBody = 0.5, kConfidenceNoDepth = 0.25;

using Pair = std::array<cv::Point2d, 2>;  // side candidates: index 0 at smaller image x

// What model levels 2-5 are built from; each search only runs when the level below it is valid.
struct Body {
  const cv::Mat& mask;
  const cv::Mat& feet_mask;  // mask with the feet's lowest rows restored (segment::Silhouette::feet_mask)
  cv::Rect feet_bbox;
  BodyRegions regions;
  cv::Point2d com;    // where the head, feet and limb searches start
  cv::Point2d waist;  // the reported waist; the hips lie on its row
  cv::Point2d crown;  // the top of the head: the highest row near the centroid's column, its pixels' middle
  // The crown raised over the head's top rows the mask lost (lost_crown_rows): where the head is searched from. The
  // waist keeps the crown, which waist_height_ratio was measured from.
  cv::Point2d head_top;
  const cv::Mat* image = nullptr;  // the rectified left image (grey), when the caller has it
  core::PrincipalAxis axis;
  AxisExtent extent;
  double height_px = 0;  // extent along the principal axis (level 1: the box height)
};

int box_bottom(const cv::Rect& r) { return r.y + r.height - 1; }

// The silhouette's highest row within half_width columns of centre_x, at the middle of its pixels there: the
// crown, not a hand raised beside the head.
cv::Point2d crown_point(const cv::Mat& mask, const cv::Rect& bbox, double centre_x, double half_width) {
  const int first = std::max(bbox.x, static_cast<int>(std::floor(centre_x - half_width)));
  const int last = std::min(bbox.x + bbox.width - 1, static_cast<int>(std::ceil(centre_x + half_width)));
  if (first > last) return {centre_x, static_cast<double>(bbox.y)};
  for (int y = bbox.y; y < bbox.y + bbox.height; ++y) {
    const unsigned char* row = mask.ptr<unsigned char>(y);
    double sum_x = 0;
    int count = 0;
    for (int x = first; x <= last; ++x) {
      if (row[x] == 0) continue;
      sum_x += x;
      ++count;
    }
    if (count > 0) return {sum_x / count, static_cast<double>(y)};
  }
  return {centre_x, static_cast<double>(bbox.y)};
}

// How many rows above the crown belong to the head although the mask lost them (PoseOptions::lost_crown_share):
// counted up from the crown while the median disparity of the crown's columns stays above the background's (the
// median outside the mask around the head) by min_share of the gap to the person's.
int lost_crown_rows(const stereo::DepthLookup& depth, const cv::Point2d& crown, double height_px,
                    double person_disparity_px, double min_share) {
  const int max_rows = static_cast<int>(std::lround(kMaxLostCrownRatio * height_px));
  if (min_share <= 0 || max_rows <= 0 || !(person_disparity_px > 0)) return 0;
  const int half_width_px = std::max(1, static_cast<int>(std::lround(kCrownBandRatio * height_px)));
  const int around_px = static_cast<int>(std::lround(kCrownWindowRatio * height_px));
  const int u = static_cast<int>(std::lround(crown.x)), v = static_cast<int>(std::lround(crown.y));
  const cv::Rect above_head(u - around_px, v - 2 * max_rows, 2 * around_px + 1, 2 * max_rows);
  const std::optional<double> background = depth.median_outside_mask(above_head, kMinBackgroundSamples);
  if (!background || person_disparity_px <= *background) return 0;
  const double threshold_px = *background + min_share * (person_disparity_px - *background);
  int rows = 0;
  for (int r = 1; r <= max_rows; ++r) {
    const cv::Rect row(u - half_width_px, v - r, 2 * half_width_px + 1, 1);
    const std::optional<double> disparity_px = depth.median_outside_mask(row, half_width_px + 1);
    if (!disparity_px || *disparity_px < threshold_px) break;
    rows = r;
  }
  return rows;
}

// The upward unit vector of an axis angle, when it lies within kMaxLeanRad of the image vertical.
std::optional<cv::Point2d> upward(double angle_rad) {
  cv::Point2d up = axis_direction(angle_rad);
  if (up.y > 0) up = -up;
  if (-up.y < std::cos(kMaxLeanRad)) return std::nullopt;
  return up;
}

// The first of the axes that is elongated (has a direction) and lies within kMaxLeanRad of the image
// vertical, as an upward unit vector; the vertical when none does. Raised or stretched arms turn the upper-body
// and whole-body axes toward themselves (a march along them leaves the torso sideways); the legs do not.
cv::Point2d body_up(std::initializer_list<const core::PrincipalAxis*> axes, double min_elongation) {
  for (const core::PrincipalAxis* axis : axes) {
    if (!axis->valid || axis->elongation < min_elongation) continue;
    if (const std::optional<cv::Point2d> up = upward(axis->angle_rad)) return *up;
  }
  return {0.0, -1.0};
}

// The head as the top blob of the silhouette: from the end of the march, up the columns near it to the
// topmost row of the silhouette there, then the centroid of the pixels of the rows below it down to one head
// height, each row's run through the head's column only (not a raised hand or a shoulder beside it).
std::optional<cv::Point2d> head_blob_centre(const cv::Mat& mask, const cv::Point2d& top, double height_px,
                                            double head_height_ratio) {
  const int half_window = std::max(2, static_cast<int>(std::lround(kHeadWindowRatio * height_px)));
  const int x0 = static_cast<int>(std::lround(top.x));
  int y_top = static_cast<int>(std::lround(top.y));
  const auto row_has = [&](int y) {
    if (y < 0 || y >= mask.rows) return false;
    const unsigned char* row = mask.ptr<unsigned char>(y);
    for (int x = std::max(0, x0 - half_window); x <= std::min(mask.cols - 1, x0 + half_window); ++x) {
      if (row[x] != 0) return true;
    }
    return false;
  };
  while (row_has(y_top - 1)) --y_top;
  const int rows = std::max(2, static_cast<int>(std::lround(head_height_ratio * height_px)));
  double sx = 0, sy = 0, n = 0;
  double centre_x = x0;
  for (int y = y_top; y < std::min(mask.rows, y_top + rows); ++y) {
    const unsigned char* row = mask.ptr<unsigned char>(y);
    // The run through the head's column (the nearest set pixel within the window starts it).
    int seed = -1;
    for (int d = 0; d <= half_window && seed < 0; ++d) {
      const int c = static_cast<int>(std::lround(centre_x));
      for (const int x : {c - d, c + d}) {
        if (x >= 0 && x < mask.cols && row[x] != 0) {
          seed = x;
          break;
        }
      }
    }
    if (seed < 0) continue;
    int first = seed, last = seed;
    while (first > 0 && row[first - 1] != 0 && seed - first < half_window) --first;
    while (last < mask.cols - 1 && row[last + 1] != 0 && last - seed < half_window) ++last;
    const double count = last - first + 1;
    sx += count * (first + last) / 2.0;
    sy += count * y;
    n += count;
    centre_x = sx / n;  // follow the head, not the first column
  }
  if (n <= 0) return std::nullopt;
  return cv::Point2d(sx / n, sy / n);
}

// The silhouette's top moved inward onto the image's intensity edge (joint_finders.h, intensity_edge_along): the
// head's outline, not the SAD window's fattening past it. On seed 306 the fattening ran 5 px above the dark hair
// into a striped wall and the whole skeleton was 3-4.5 px high.
cv::Point2d on_image_edge(const Body& body, const PoseOptions& options, const cv::Point2d& top,
                          const cv::Point2d& inward) {
  if (body.image == nullptr || options.crown_edge_inset_px <= 0) return top;
  const int half_band_px = std::max(1, static_cast<int>(std::lround(kCrownBandRatio * body.height_px)));
  return intensity_edge_along(*body.image, top, inward, half_band_px, options.crown_edge_inset_px, kMinCrownStep)
      .value_or(top);
}

std::optional<cv::Point2d> find_head(const Body& body, const PoseOptions& options) {
  // Report 3.4: along the upper body's principal axis; else the legs' (arms raised), else the vertical.
  const core::PrincipalAxis upper = principal_axis(body.regions.upper);
  const core::PrincipalAxis lower = principal_axis(body.regions.lower);
  const cv::Point2d up = body_up({&upper, &lower}, options.min_elongation);
  const std::optional<cv::Point2d> top =
      march_to_edge(body.mask, body.com, up, std::max(kMinHeadGapPx, kHeadGapRatio * body.height_px),
                    kHeadStartRatio * body.height_px);
  // SAD fattening into a plain background beside a near person's shoulder tilts the upper body's axis toward
  // it, and the march ends on that hump, below the head: then the head is found from the crown instead (the
  // head's error on walk-away, seeds 201-203, 4.77 -> 2.2 px).
  // The head must rise above the centre of mass from where it is searched: a march ended low on the hump no
  // longer drops a head the crown finds (walk-toward's detection 94.5 -> 96.3 % on seeds 201-203).
  if (!top) return std::nullopt;
  const cv::Point2d start = on_image_edge(
      body, options, top->y - body.head_top.y > kCrownAboveTopRatio * body.height_px ? body.head_top : *top, -up);
  if (body.com.y - start.y < kMinHeadRiseRatio * body.height_px) return std::nullopt;
  // Report: "a pre-specified value subtracted"; proportional to the body height, so right at any distance.
  const cv::Point2d offset = start - up * (options.head_offset_ratio * body.height_px);
  if (options.head_blob_weight > 0) {
    if (const std::optional<cv::Point2d> centre =
            head_blob_centre(body.mask, start, body.height_px, 2.0 * options.head_offset_ratio)) {
      return *centre * options.head_blob_weight + offset * (1.0 - options.head_blob_weight);
    }
  }
  return offset;
}

// The report's test for a principal axis (an elongated region), passed by the silhouette or by it with its
// restored foot rows: far away the floor removal can take a walker's lower legs and leave a squat blob
// (walk-diagonal at 6 m: elongation 1.40-1.45 without the legs, 1.76-1.83 with them).
bool elongated_enough(const Body& body, double min_elongation) {
  if (body.axis.elongation >= min_elongation) return true;
  if (body.feet_mask.data == body.mask.data) return false;  // nothing restored
  return principal_axis(region_moments(body.feet_mask, body.feet_bbox)).elongation >= min_elongation;
}

// In a side view the trailing foot's outermost lower pixel is its heel (its toes point the way the body goes),
// behind its foot point (ankle-toe midpoint): that foot, the one behind the other, moves ahead by shift_px.
void move_trailing_foot_ahead(cv::Point2d& a, cv::Point2d& b, core::Direction direction, double shift_px) {
  if (!core::is_lateral(direction)) return;
  const double ahead = direction == core::Direction::kLeftToRight ? 1.0 : -1.0;
  cv::Point2d& trailing = ahead * (a.x - b.x) <= 0 ? a : b;
  trailing.x += ahead * shift_px;
}

// A heading ((x, z) on the floor) more along the depth than across the view.
bool along_depth(const cv::Point2d& heading) { return std::abs(heading.y) > std::abs(heading.x); }

// Walking toward the camera more than across it.
bool walks_toward_camera(const std::optional<cv::Point2d>& heading) {
  return heading && heading->y < 0 && along_depth(*heading);
}

// Walking away from the camera more than across it.
bool walks_away_from_camera(const std::optional<cv::Point2d>& heading) {
  return heading && heading->y > 0 && along_depth(*heading);
}

// Seen from the front or back the outermost foot pixels of eq. 3.8/3.9 lie in the SAD window's fattening: the feet
// move toward each other by inset_px, at most a quarter of their spread (they never cross), unless they are too
// close together to be told apart.
void move_feet_inward(cv::Point2d& a, cv::Point2d& b, double inset_px, double height_px) {
  const double spread_px = std::abs(a.x - b.x);
  if (spread_px < kMinFootSpreadRatio * height_px) return;
  const double step_px = std::min(inset_px, 0.25 * spread_px);
  cv::Point2d& image_left = a.x <= b.x ? a : b;
  cv::Point2d& image_right = a.x <= b.x ? b : a;
  image_left.x += step_px;
  image_right.x -= step_px;
}

// How the legs are seen, for the feet's tips.
enum class LegView {
  kFront,     // walking toward the camera: the legs side by side
  kBackNear,  // walking away, near enough for the gap between the legs to show (legs_resolved)
  kOther,     // from the side, diagonally, standing, or walking away far off
};

// Walking away, the gap between the legs (about kLegSpacingRatio of the height across, the feet's spacing) shows
// once it is wider than both legs' edge fattening (pose/limb_finders.h). Farther off the split at the gap put both
// tips on one leg (walk-away's swap rate 7.6 -> 14.5 % on seeds 101/102 without this limit).
bool legs_resolved(double height_px) { return kLegSpacingRatio * height_px > 2.0 * LimbOptions{}.edge_fattening_px; }

LegView leg_view(const std::optional<cv::Point2d>& heading, double height_px) {
  if (walks_toward_camera(heading)) return LegView::kFront;
  if (walks_away_from_camera(heading) && legs_resolved(height_px)) return LegView::kBackNear;
  return LegView::kOther;
}

// The feet's tips: seen from the front each leg's end below the gap between the legs, else eq. 3.8/3.9. Walking
// away the far foot, higher in the image, ends its leg beside the near foot, nearer the centre of mass than the
// near foot's inner edge: when eq. 3.8/3.9 put both tips on one foot, the legs are split at their gap instead
// (walk-away's feet 6.81 -> 6.52 px and frames with a joint over 20 px 12.8 -> 11.4 % on seeds 201-203).
std::array<std::optional<cv::Point>, 2> foot_tips(const Body& body, LegView view) {
  const auto split_legs = [&body] {
    return frontal_leg_tips(body.feet_mask, body.feet_bbox, body.regions.split_row, body.height_px);
  };
  if (view == LegView::kFront) {
    if (const auto legs = split_legs()) return *legs;
  }
  const std::array<std::optional<cv::Point>, 2> tips =
      farthest_lower_pixels(body.feet_mask, body.feet_bbox, body.com, body.regions.split_row);  // eq. 3.8, 3.9
  if (view == LegView::kBackNear && tips_on_one_foot(tips, body.height_px)) {
    if (const auto legs = split_legs()) return *legs;
  }
  return separate_feet(body.feet_mask, body.feet_bbox, tips, body.height_px);
}

// The foot's point at a leg's end: the foot's own pixels near the tip (the rows of the leg above the foot would pull
// the point up, most in a frontal view, where the shin stands right over the foot), dropped onto the foot's centre.
cv::Point2d foot_point(const Body& body, const PoseOptions& options, const cv::Point& tip) {
  const double radius_px = std::max(1.0, options.foot_radius_ratio * body.height_px);
  const int foot_rows = static_cast<int>(std::lround(options.foot_height_ratio * body.height_px));
  cv::Point2d foot = local_centroid(body.feet_mask, tip, radius_px, tip.y - foot_rows);
  foot.y += options.foot_drop_ratio * body.height_px;
  return foot;
}

std::optional<Pair> find_feet(const Body& body, const PoseOptions& options, LegView view) {
  const std::array<std::optional<cv::Point>, 2> tips = foot_tips(body, view);
  Pair feet;
  for (std::size_t i = 0; i < 2; ++i) {
    // A foot on the frame's edge may be cut off: the true foot is not in the image.
    if (!tips[i] || on_image_border(body.feet_mask, *tips[i])) return std::nullopt;
    feet[i] = foot_point(body, options, *tips[i]);
    if (feet[i].y - body.com.y < options.min_leg_ratio * body.height_px) return std::nullopt;
  }
  return feet;
}

// The feet found (index 0 at smaller x) with the far leg's foot in place of a point on the near foot
// (point_on_the_far_foots_place, PoseOptions::far_foot_from_leg_classes): find_feet's point for the far leg's end.
Pair with_far_foot(const Pair& feet, const LegDepthClasses& legs, const Body& body, const PoseOptions& options) {
  const std::optional<std::size_t> moved_index = point_on_the_far_foots_place(legs, feet, body.height_px);
  if (!moved_index) return feet;
  Pair moved = feet;
  moved[*moved_index] = foot_point(body, options, legs.far_foot);
  if (moved[0].x > moved[1].x) std::swap(moved[0], moved[1]);
  return moved;
}

// Seen from the side (walking parallel to the camera) both hip joints lie near the middle of the body's
// width; seen from the front they lie about a quarter of the width in from each edge.
double hip_inward_ratio(const PoseOptions& options, core::Direction direction) {
  const bool lateral = core::is_lateral(direction);
  return lateral ? options.hip_inward_ratio_lateral : options.hip_inward_ratio;
}

// The width of the background strip left of the person that only the left camera sees, pixels: the person's disparity
// minus the background's. The background's is read over the upper body's rows in a band wider than the SAD window
// (whose fattening at the box's edge would otherwise fill it), ending 2 px left of the silhouette's box; 0 where no
// background disparity is there (the matchable area's edge, a plain wall) or it is not behind the person.
double left_occlusion_px(const segment::Silhouette& person, const cv::Rect& bbox, const stereo::DepthLookup& depth) {
  constexpr int kGapPx = 2;
  const int width_px = depth.options().block_size + 3;
  const cv::Rect strip(bbox.x - kGapPx - width_px, bbox.y + bbox.height / 4, width_px, bbox.height / 4 + 1);
  const std::optional<double> background = depth.median_outside_mask(strip, strip.area() / 32);
  if (!background || !(*background < person.disparity_px)) return 0.0;
  return person.disparity_px - *background;
}

// The view the hips are found in: the direction class; while it still says stationary, a walker assumed to walk
// into the view (HeadingTracker::assume_entering, no heading measured yet) is seen from the side, as the trunk's
// depth model sees them (walk-right-left's first frames had the hips 16 px apart, a front view's, against 5).
core::Direction hip_view(core::Direction direction, const std::optional<cv::Point2d>& side_heading,
                         const std::optional<cv::Point2d>& known_heading) {
  if (direction != core::Direction::kStationary || !side_heading || known_heading || along_depth(*side_heading)) {
    return direction;
  }
  return side_heading->x > 0 ? core::Direction::kLeftToRight : core::Direction::kRightToLeft;
}

std::optional<Pair> find_hips(const Body& body, const PoseOptions& options, core::Direction movement) {
  if (!near_inside(body.mask, body.waist)) return std::nullopt;
  // Orthogonal to the principal axis (report 3.4): the lower body's, where the hips are and the arms are not,
  // else the whole body's, else the vertical.
  const core::PrincipalAxis lower = principal_axis(body.regions.lower);
  const cv::Point2d up = body_up({&lower, &body.axis}, options.min_elongation);
  const cv::Point2d across(-up.y, up.x);
  Pair hips;
  for (int side = 0; side < 2; ++side) {
    const cv::Point2d direction = side == 0 ? -across : across;
    const std::optional<cv::Point2d> edge = march_to_edge(body.mask, body.waist, direction, kHipGapPx);
    if (!edge || cv::norm(*edge - body.waist) < kMinHalfWidthPx) return std::nullopt;
    // Report: "a pre-specified value added ... to ensure the hip position is inside the silhouette".
    hips[static_cast<std::size_t>(side)] = *edge + (body.waist - *edge) * hip_inward_ratio(options, movement);
  }
  if (hips[0].x > hips[1].x) std::swap(hips[0], hips[1]);
  return hips;
}

// The ROI radius of the left/right depth comparisons (feet, hips and hands).
int side_depth_radius_px(double height_px) {
  return std::max(2, static_cast<int>(std::lround(kSideDepthRadiusRatio * height_px)));
}

// Orders a pair as (left, right) of the person: this frame's rule as evidence for the keeper when there is one.
// Depth is compared at the points raised by raise_ratio body heights toward the waist: a foot's own disparity
// blends into the floor, the shin above it does not.
Pair left_right(const Pair& candidates, const stereo::DepthLookup& depth, core::Direction direction, double height_px,
                const Body& body, double raise_ratio, SideKeeper* keeper, const std::optional<cv::Point2d>& heading) {
  bool lateral = core::is_lateral(direction);
  const int radius_px = side_depth_radius_px(height_px);
  std::array<std::optional<double>, 2> d;
  std::array<cv::Point2d, 2> at;
  for (std::size_t i = 0; i < 2; ++i) {
    const cv::Point2d toward = body.com - candidates[i];
    const double length = cv::norm(toward);
    at[i] = length > 0 ? candidates[i] + toward * (raise_ratio * height_px / length) : candidates[i];
    d[i] = depth.roi_average(at[i], radius_px);
  }
  SideVote vote;
  if (heading && d[0] && d[1]) {  // the heading holds before the direction class leaves stationary
    const stereo::RectifiedGeometry& g = depth.geometry();
    vote = heading_vote({g.reproject(at[0], *d[0]), g.reproject(at[1], *d[1])}, *heading);
    lateral = std::abs(heading->x) > std::abs(heading->y);
  } else {
    const double difference_px = lateral && d[0] && d[1] ? *d[1] - *d[0] : core::kNaN;
    vote = side_vote(direction, difference_px, cv::norm(candidates[1] - candidates[0]), height_px);
  }
  const int left = keeper != nullptr ? keeper->assign(candidates, vote, lateral, height_px) : vote.left;
  const auto l = static_cast<std::size_t>(left);
  return {candidates[l], candidates[1 - l]};
}

// The hands as (left, right) of the arm model, swapped where their own depths clearly say otherwise.
void order_hands_by_depth(std::array<cv::Point2d, 2>& hands, const stereo::DepthLookup& depth,
                          const cv::Point2d& heading, double height_px) {
  const int radius_px = side_depth_radius_px(height_px);
  const std::optional<double> d_left = depth.roi_average(hands[0], radius_px);
  const std::optional<double> d_right = depth.roi_average(hands[1], radius_px);
  if (!d_left || !d_right) return;
  const stereo::RectifiedGeometry& g = depth.geometry();
  if (hands_contradict_their_labels({g.reproject(hands[0], *d_left), g.reproject(hands[1], *d_right)}, heading)) {
    std::swap(hands[0], hands[1]);
  }
}

// Moves a point of the camera frame away from the camera along its ray.
cv::Point3d pushed_back(const cv::Point3d& p, double offset_m) {
  const double range_m = cv::norm(p);
  return range_m > 0 ? p * ((range_m + offset_m) / range_m) : p;
}

void emit(core::Skeleton& skeleton, Keypoint k, const cv::Point2d& pixel, const segment::Silhouette& person,
          stereo::DepthLookup& depth, double joint_depth_offset_m, const JointDepth* body_parts) {
  core::KeypointEstimate& e = skeleton[k];
  e.found = true;
  e.pixel = pixel;
  core::DepthSource source = core::DepthSource::kNone;
  if (const std::optional<cv::Point3d> part = body_parts != nullptr ? body_parts->point_of(k, pixel) : std::nullopt) {
    // The interior of the joint's body part (pose/joint_depth.h), already at the joint's depth.
    e.position_m = *part;
    e.depth = core::DepthSource::kRoiAverage;
    e.confidence = kConfidenceDirect;
    depth.count_body_part_depth();
    return;
  }
  if (k == Keypoint::kWaist && person.disparity_px > 0) {
    // The centre of mass of the region, at the region's depth: not a pixel's, which may be a swinging hand.
    e.position_m = depth.geometry().reproject(pixel, person.disparity_px);
    e.depth = core::DepthSource::kBodyDepth;
    e.confidence = kConfidenceDirect;
  } else if (const std::optional<cv::Point3d> point = depth.point_at(pixel, &source)) {
    e.position_m = *point;
    e.depth = source;
    e.confidence = source == core::DepthSource::kDirect ? kConfidenceDirect : kConfidenceRoi;
  } else if (person.disparity_px > 0) {
    // No disparity near the point: the person's own depth (report 3.3 keeps the model whole).
    e.position_m = depth.geometry().reproject(pixel, person.disparity_px);
    e.depth = core::DepthSource::kBodyDepth;
    e.confidence = kConfidenceBody;
    depth.count_body_depth_fallback();
  } else {
    e.depth = core::DepthSource::kNone;
    e.confidence = kConfidenceNoDepth;
    return;
  }
  e.position_m = pushed_back(e.position_m, joint_depth_offset_m);
}

}  // namespace

PoseEstimator::PoseEstimator(const PoseOptions& options) : options_(options) {
  const std::vector<std::string> errors = options.validate();
  SMC_CHECK(errors.empty(), errors.front());
}

core::Skeleton PoseEstimator::estimate(const segment::Silhouette& person, stereo::DepthLookup& depth,
                                       core::Direction direction, SideKeepers* keepers,
                                       const cv::Mat* left_gray) const {
  core::Skeleton skeleton;
  if (!person.found || person.mask.empty() || person.bbox.empty()) return skeleton;
  SMC_CHECK(person.mask.type() == CV_8UC1, "CV_8U silhouette mask expected");
  const cv::Rect bbox = person.bbox & cv::Rect(0, 0, person.mask.cols, person.mask.rows);
  // The feet are searched in the mask with their lowest rows restored, when the segmentation gives one.
  const bool feet_restored = !person.feet_mask.empty() && person.feet_mask.size() == person.mask.size();
  const cv::Mat& feet_mask = feet_restored ? person.feet_mask : person.mask;
  const cv::Rect feet_bbox = feet_restored ? person.feet_bbox & cv::Rect(0, 0, feet_mask.cols, feet_mask.rows) : bbox;
  Body body{person.mask, feet_mask, feet_bbox, body_regions(person.mask, bbox), {}, {}, {}, {}, nullptr, {}, {}, 0};
  if (left_gray != nullptr && left_gray->size() == person.mask.size() && left_gray->type() == CV_8UC1) {
    body.image = left_gray;
  }
  if (body.regions.whole.area_px <= 0) return skeleton;
  body.com = body.regions.whole.centroid;  // the waist (report 3.4, "Centre of Mass")
  body.waist = body.com;
  body.height_px = bbox.height;
  const bool lateral = core::is_lateral(direction);

  const int max_level = options_.model_level == 0 ? core::kMaxModelLevel : options_.model_level;
  std::array<cv::Point2d, core::kKeypointCount> at{};
  // The point of a key point in at[] (every later stage reads and moves them there).
  auto point = [&at](Keypoint k) -> cv::Point2d& { return at[static_cast<std::size_t>(core::index_of(k))]; };
  auto set = [&point](Keypoint k, const cv::Point2d& p) { point(k) = p; };

  // Level 1: a vertical bar through the centre of mass from the highest to the lowest row.
  int level = 1;
  set(Keypoint::kWaist, body.com);
  set(Keypoint::kAxisTop, {body.com.x, static_cast<double>(bbox.y)});
  set(Keypoint::kAxisBottom, {body.com.x, static_cast<double>(box_bottom(bbox))});

  // Level 2: one principal-axis bone over the region's extent; needs an elongated region.
  body.axis = principal_axis(body.regions.whole);
  if (max_level >= 2 && body.axis.valid && elongated_enough(body, options_.min_elongation)) {
    body.extent = axis_extent(person.mask, bbox, body.com, body.axis.angle_rad);
    if (body.extent.valid) {
      body.height_px = body.extent.length_along();
      const cv::Point2d d = axis_direction(body.axis.angle_rad);
      cv::Point2d top = body.com + d * body.extent.min_along, bottom = body.com + d * body.extent.max_along;
      if (top.y > bottom.y) std::swap(top, bottom);
      set(Keypoint::kAxisTop, top);
      set(Keypoint::kAxisBottom, bottom);
      // The waist (and the hip scan line through it) from the centre of mass raised toward the head end: along
      // the legs' axis when plausible (a raised arm tilts the whole-body axis and would move it sideways).
      // Only in side views: there the spread legs put the centroid below the hips; seen from the front the
      // centroid is at hip height already.
      const core::PrincipalAxis lower = principal_axis(body.regions.lower);
      const double offset_ratio = lateral ? options_.waist_offset_ratio : 0.0;
      body.com += body_up({&lower, &body.axis}, options_.min_elongation) * (offset_ratio * body.height_px);
      body.waist = body.com;
      body.crown = crown_point(person.mask, bbox, body.regions.whole.centroid.x, kCrownWindowRatio * body.height_px);
      body.head_top = body.crown;
      body.head_top.y -=
          lost_crown_rows(depth, body.crown, body.height_px, person.disparity_px, options_.lost_crown_share);
      if (options_.waist_height_ratio > 0) {
        // The centroid's height depends on the view (spread legs pull it down from the side) and on how much of
        // a far walker's lower legs the floor removal took; the crown and the restored soles do not.
        body.waist.y = body.crown.y + options_.waist_height_ratio * (box_bottom(feet_bbox) - body.crown.y);
      }
      set(Keypoint::kWaist, body.waist);
      level = 2;
    }
  }

  // Level 3: head, neck at neck_ratio of the way to it, and the lower bone to the lowest point.
  if (max_level >= 3 && level == 2 && body.regions.lower.area_px > 0) {
    if (const std::optional<cv::Point2d> head = find_head(body, options_)) {
      set(Keypoint::kHead, *head);
      // From the centroid: the limbs' arm model is fitted to this neck (from the lower waist, stand-wave's waving
      // hand was lost in a third of its frames on seed 202).
      set(Keypoint::kNeck, body.com + (*head - body.com) * options_.neck_ratio);
      set(Keypoint::kLowerEnd, {body.regions.lower.centroid.x, static_cast<double>(box_bottom(bbox))});
      level = 3;
    }
  }

  // The heading for left/right, from the person's track (their centre at their disparity): measured, with the
  // early one along the depth (known_heading), and with the entering guess too (side_heading, the feet's votes).
  std::optional<cv::Point2d> heading, side_heading, known_heading;
  if (keepers != nullptr && person.disparity_px > 0) {
    if (keepers->heading.empty()) {
      keepers->heading.assume_entering(
          person.bbox, stereo::matchable_area(person.mask.size(), depth.options(), person.disparity_px));
    }
    keepers->heading.observe(depth.geometry().reproject(person.com_px, person.disparity_px));
    heading = keepers->heading.heading();
    side_heading = keepers->heading.side_heading();
    known_heading = keepers->heading.measured_or_early_heading();
  }

  // The side votes take a person the heading tracker does not see walking as standing (facing the camera),
  // whatever the direction class says: the class, a speed over half a second, takes the centre's shift when a
  // standing person raises an arm for a walk (stand-wave), and the lateral rule then swaps the hips and feet.
  const auto vote_direction = [&](const std::optional<cv::Point2d>& walking) {
    return keepers != nullptr && !walking ? core::Direction::kStationary : direction;
  };

  // Level 4: the feet, left/right from the movement direction.
  std::array<std::optional<double>, 2> feet_disparity;  // left, right: from their legs' depth classes
  if (max_level >= 4 && level == 3) {
    // Walking toward the camera the legs are seen from the front, side by side. Walking away they are split only
    // where eq. 3.8/3.9 fail, near the camera (leg_view): split always, the labels swapped in 9.9 % of frames
    // instead of 6.6 (seeds 301-308), most of them far off, where the gap between the legs closes. Standing or
    // walking across, the eq. 3.8/3.9 tips are kept.
    if (std::optional<Pair> feet = find_feet(body, options_, leg_view(known_heading, body.height_px))) {
      const bool toward = walks_toward_camera(known_heading);
      const bool frontal = toward || walks_away_from_camera(known_heading);
      const std::optional<LegDepthClasses> legs =
          frontal && (options_.feet_depth_from_leg_classes || options_.far_foot_from_leg_classes)
              ? leg_depth_classes(body.feet_mask, body.feet_bbox, depth, body.regions.split_row, body.height_px)
              : std::nullopt;
      if (legs && toward && options_.far_foot_from_leg_classes) feet = with_far_foot(*feet, *legs, body, options_);
      const Pair sides = left_right(*feet, depth, vote_direction(side_heading), body.height_px, body,
                                    kFootDepthRaiseRatio, keepers == nullptr ? nullptr : &keepers->feet, side_heading);
      if (legs && options_.feet_depth_from_leg_classes) {
        const std::array<double, 2> disparities = depth_ordered_disparities(*legs, sides);
        feet_disparity = {disparities[0], disparities[1]};
      }
      set(Keypoint::kFootLeft, sides[0]);
      set(Keypoint::kFootRight, sides[1]);
      level = 4;
    }
  }

  // Level 5: the hips.
  if (max_level >= 5 && level == 4) {
    if (const std::optional<Pair> hips = find_hips(body, options_, hip_view(direction, side_heading, known_heading))) {
      const Pair sides = left_right(*hips, depth, vote_direction(known_heading), body.height_px, body, 0.0,
                                    keepers == nullptr ? nullptr : &keepers->hips, known_heading);
      set(Keypoint::kHipLeft, sides[0]);
      set(Keypoint::kHipRight, sides[1]);
      level = 5;
    }
  }

  // Level 6: knees, shoulders and hands from the level-5 joints (pose/limb_finders.h); only when asked for,
  // auto stays at level 5 until the limbs are reliable (tests/e2e/accuracy_test.cpp measures them).
  if (options_.model_level >= 6 && level == 5) {
    const LimbInputs limb_inputs{point(Keypoint::kWaist),
                                 point(Keypoint::kNeck),
                                 point(Keypoint::kHead),
                                 {point(Keypoint::kHipLeft), point(Keypoint::kHipRight)},
                                 {point(Keypoint::kFootLeft), point(Keypoint::kFootRight)},
                                 body.height_px,
                                 heading ? std::pow(heading->x, 4) : (lateral ? 1.0 : 0.0),
                                 heading,
                                 keepers != nullptr ? keepers->feet.velocities() : std::array<cv::Point2d, 2>{}};
    if (const std::optional<Limbs> limbs = find_limbs(body.feet_mask, limb_inputs, LimbOptions{})) {
      set(Keypoint::kKneeLeft, limbs->knees[0]);
      set(Keypoint::kKneeRight, limbs->knees[1]);
      set(Keypoint::kShoulderLeft, limbs->shoulders[0]);
      set(Keypoint::kShoulderRight, limbs->shoulders[1]);
      std::array<cv::Point2d, 2> hands = limbs->hands;
      if (heading) order_hands_by_depth(hands, depth, *heading, body.height_px);
      set(Keypoint::kHandLeft, hands[0]);
      set(Keypoint::kHandRight, hands[1]);
      level = 6;
    }
  }

  // The silhouette's left edge is fattened more than its right (PoseOptions::occlusion_shift_ratio): the joints found
  // from its centroid and its edges move back, in every view (seen from the front the hips', knees' and feet's
  // midpoints lay 0.5-1.4 px left of the truth on seeds 201-203). Not the head and neck (from the crown's intensity
  // edge) nor the shoulders, inset from the torso's edges by their own fitted share (moved, 3.58 -> 3.63 px).
  if (level >= 2 && options_.occlusion_shift_ratio > 0) {
    const double shift_px = options_.occlusion_shift_ratio * left_occlusion_px(person, bbox, depth);
    for (const Keypoint k :
         {Keypoint::kWaist, Keypoint::kHipLeft, Keypoint::kHipRight, Keypoint::kKneeLeft, Keypoint::kKneeRight,
          Keypoint::kFootLeft, Keypoint::kFootRight, Keypoint::kHandLeft, Keypoint::kHandRight}) {
      point(k).x += shift_px;
    }
  }
  // The trunk's forward lean puts the centre of mass ahead of the pelvis in side views: the waist and the hips
  // move back. Only the reported joints: the head, feet and limbs were found from the silhouette's own centroid.
  if (lateral && level >= 2) {
    const double behind = direction == core::Direction::kLeftToRight ? -1.0 : 1.0;
    for (const Keypoint k : {Keypoint::kWaist, Keypoint::kHipLeft, Keypoint::kHipRight}) {
      point(k).x += behind * options_.waist_lean_ratio * body.height_px;
    }
    // The neck lies on the line from the pelvis to the head, not from the centre of mass ahead of it.
    if (level >= 3) {
      const cv::Point2d waist = point(Keypoint::kWaist), head = point(Keypoint::kHead);
      point(Keypoint::kNeck) = waist + (head - waist) * options_.neck_ratio;
    }
  }
  // Likewise the trailing foot's heel: the limbs were found from the silhouette's own foot pixels (the knee on
  // the line to them, the arms' sides from the feet's order).
  if (level >= 4) {
    move_trailing_foot_ahead(point(Keypoint::kFootLeft), point(Keypoint::kFootRight), direction,
                             options_.trailing_foot_ahead_ratio * body.height_px);
    // Not toward the camera, where the feet are each leg's end below the gap (frontal_leg_tips), nor walking across
    // or diagonally, where the outermost pixels are a heel and a toe.
    const bool front_or_back = !lateral && (!side_heading || along_depth(*side_heading));
    if (front_or_back && !walks_toward_camera(heading)) {
      move_feet_inward(point(Keypoint::kFootLeft), point(Keypoint::kFootRight),
                       options_.foot_inset_block_ratio * depth.options().block_size, body.height_px);
    }
  }

  skeleton.model_level = level;
  std::optional<JointDepth> body_parts;
  if (options_.trunk_depth_from_torso) {
    // The depth model takes the entering guess too: a walker first seen cut by the view's edge was otherwise
    // taken to face the camera for the half second before the heading is measured, the trunk's centre line 0.08 m
    // behind the surface instead of 0.15 m, and their first frames' waist 0.13 m too near (seeds 201-203).
    body_parts.emplace(options_, depth,
                       TrunkInputs{level >= 3 ? std::optional<cv::Point2d>(point(Keypoint::kNeck)) : std::nullopt,
                                   level >= 3 ? std::optional<cv::Point2d>(point(Keypoint::kHead)) : std::nullopt,
                                   point(Keypoint::kWaist), body.com, body.height_px, person.disparity_px, direction,
                                   side_heading, feet_disparity});
    // The hips and shoulders where the trunk's model puts them (JointDepth::side_joint_pixel): after the side
    // evidence, which took their pixels' order, and before their depth, which is looked up at the pixel.
    for (const Keypoint k : core::keypoints_of_level(level)) point(k) = body_parts->side_joint_pixel(k, point(k));
  }
  for (const Keypoint k : core::keypoints_of_level(level)) {
    emit(skeleton, k, point(k), person, depth, options_.joint_depth_offset_m, body_parts ? &*body_parts : nullptr);
  }
  return skeleton;
}

}  // namespace smc::pose
