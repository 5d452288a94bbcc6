#include "pose/joint_depth.h"

#include <algorithm>
#include <cmath>

namespace smc::pose {
namespace {

using core::Keypoint;

// A point of the rectified left frame at pixel with depth z (eq. 2.3 through the disparity of that depth).
cv::Point3d at_depth(const stereo::RectifiedGeometry& geometry, const cv::Point2d& pixel, double depth_m) {
  return geometry.reproject(pixel, geometry.disparity_at_depth(depth_m));
}

// Without a heading the movement direction tells front view (or standing, taken as facing the camera) from side view.
double view_without_heading(const TrunkInputs& trunk) { return core::is_lateral(trunk.direction) ? 0.0 : 1.0; }

// How much of the person's side the camera sees: 1 from the side, 0 from the front or back.
double side_fraction(const TrunkInputs& trunk) {
  const double front = frontal_fraction(trunk);
  return std::sqrt(std::max(0.0, 1.0 - front * front));
}

// The head's centre line carried to the torso's middle row along the trunk's slope: the head's band from the
// crown (half a head above the head's centre) down to the neck, moved back by the head's half width; none without
// a head, a neck or a disparity.
std::optional<double> head_centre_depth_m(const PoseOptions& options, const stereo::DepthLookup& depth,
                                          const TrunkInputs& trunk, double centre_row_px, double slope_m_per_px) {
  if (options.head_depth_weight <= 0 || !trunk.head || !trunk.neck) return std::nullopt;
  const cv::Point2d crown = *trunk.head + 0.5 * (*trunk.head - *trunk.neck);
  const std::optional<double> disparity_px = depth.band_disparity(crown, *trunk.neck, options.torso_inner_fraction);
  if (!disparity_px || !(*disparity_px > 0)) return std::nullopt;
  const double band_row_px = 0.5 * (crown.y + trunk.neck->y);
  return depth.geometry().depth_at_disparity(*disparity_px) + options.head_half_width_m +
         slope_m_per_px * (centre_row_px - band_row_px);
}

}  // namespace

double frontal_fraction(const TrunkInputs& trunk) {
  return trunk.heading_xz ? std::abs(trunk.heading_xz->y) : view_without_heading(trunk);
}

double facing_fraction(const TrunkInputs& trunk) {
  return trunk.heading_xz ? std::max(0.0, -trunk.heading_xz->y) : view_without_heading(trunk);
}

double centre_offset_m(double half_depth_m, double half_width_m, const TrunkInputs& trunk) {
  return std::hypot(half_depth_m * frontal_fraction(trunk), half_width_m * side_fraction(trunk));
}

double trunk_centre_offset_m(const PoseOptions& options, const TrunkInputs& trunk) {
  return centre_offset_m(options.trunk_half_depth_m, options.trunk_half_width_m, trunk);
}

double leg_centre_offset_m(const PoseOptions& options, const TrunkInputs& trunk) {
  return centre_offset_m(options.leg_half_depth_m, options.leg_half_width_m, trunk);
}

JointDepth::JointDepth(const PoseOptions& options, const stereo::DepthLookup& depth, const TrunkInputs& trunk)
    : options_(options), depth_(depth), trunk_(trunk), centre_row_px_(trunk.waist.y) {
  const stereo::RectifiedGeometry& geometry = depth.geometry();
  std::optional<double> disparity_px;
  if (trunk.neck) {
    const cv::Point2d middle = 0.5 * (*trunk.neck + trunk.waist);
    disparity_px = depth.band_disparity(*trunk.neck, trunk.waist, options.torso_inner_fraction);
    centre_row_px_ = middle.y;
    const std::optional<double> upper = depth.band_disparity(*trunk.neck, middle, options.torso_inner_fraction);
    const std::optional<double> lower = depth.band_disparity(middle, trunk.waist, options.torso_inner_fraction);
    const double rows = 0.5 * (trunk.waist.y - trunk.neck->y);  // between the halves' centres
    if (disparity_px && upper && lower && *upper > 0 && *lower > 0 && rows > 0) {
      const double slope = (geometry.depth_at_disparity(*lower) - geometry.depth_at_disparity(*upper)) / rows;
      // A metre of trunk spans f / z rows: the tilt's tangent in metres per row.
      const double limit = std::tan(options.max_trunk_tilt_deg * CV_PI / 180.0) *
                           geometry.depth_at_disparity(*disparity_px) / geometry.focal_px;
      slope_m_per_px_ = std::clamp(slope, -limit, limit) * facing_fraction(trunk);
    }
  }
  if (!disparity_px && trunk.person_disparity_px > 0) disparity_px = trunk.person_disparity_px;
  if (disparity_px && *disparity_px > 0) {
    centre_depth_m_ = geometry.depth_at_disparity(*disparity_px) + trunk_centre_offset_m(options, trunk);
    if (const std::optional<double> head_m =
            head_centre_depth_m(options, depth, trunk, centre_row_px_, slope_m_per_px_)) {
      const double weight = options.head_depth_weight * side_fraction(trunk);
      centre_depth_m_ = (1.0 - weight) * *centre_depth_m_ + weight * *head_m;
    }
  }
}

double JointDepth::signed_half_width_m(Keypoint k) const {
  double half_width_ratio = 0.0, sign = 0.0;
  switch (k) {
    case Keypoint::kHipLeft:
    case Keypoint::kHipRight:
      half_width_ratio = options_.hip_half_width_ratio;
      sign = k == Keypoint::kHipLeft ? 1.0 : -1.0;
      break;
    case Keypoint::kShoulderLeft:
    case Keypoint::kShoulderRight:
      half_width_ratio = options_.shoulder_half_width_ratio;
      sign = k == Keypoint::kShoulderLeft ? 1.0 : -1.0;
      break;
    default:
      return 0.0;
  }
  return centre_depth_m_ ? sign * half_width_ratio * trunk_height_m() : 0.0;
}

double JointDepth::side_offset_m(Keypoint k) const {
  // Standing still there is no heading: which side is nearer is unknown, so none is moved.
  if (!trunk_.heading_xz) return 0.0;
  // The person's left axis on the floor is (-heading.z, heading.x) (pose/left_right.h): its z part is heading.x.
  return signed_half_width_m(k) * trunk_.heading_xz->x;
}

cv::Point2d JointDepth::side_joint_pixel(Keypoint k, const cv::Point2d& pixel) const {
  const bool hip = k == Keypoint::kHipLeft || k == Keypoint::kHipRight;
  const bool shoulder = k == Keypoint::kShoulderLeft || k == Keypoint::kShoulderRight;
  const std::optional<cv::Point2d> centre_px = hip ? std::optional<cv::Point2d>(trunk_.waist) : trunk_.neck;
  if (!trunk_.heading_xz || !(hip || shoulder) || !centre_px) return pixel;
  const std::optional<cv::Point3d> centre = point_of(hip ? Keypoint::kWaist : Keypoint::kNeck, *centre_px);
  const std::optional<cv::Point3d> joint = point_of(k, pixel);
  if (!centre || !joint) return pixel;
  // The left axis's x part is -heading.z (side_offset_m takes its z part).
  const double x_m = centre->x - signed_half_width_m(k) * trunk_.heading_xz->y;
  return {depth_.geometry().project(cv::Point3d(x_m, joint->y, joint->z)).x, pixel.y};
}

double JointDepth::trunk_height_m() const { return trunk_.height_px * *centre_depth_m_ / depth_.geometry().focal_px; }

double JointDepth::forward_offset_m(Keypoint k) const {
  if (k != Keypoint::kHead || !centre_depth_m_) return 0.0;
  const double facing_z = trunk_.heading_xz ? trunk_.heading_xz->y : -view_without_heading(trunk_);
  return facing_z * options_.head_forward_ratio * trunk_height_m();
}

std::optional<double> JointDepth::leg_band_disparity(const cv::Point2d& from, const cv::Point2d& to) const {
  if (options_.leg_band_half_width_ratio <= 0) return depth_.band_disparity(from, to, options_.torso_inner_fraction);
  const double half_width_px = options_.leg_band_half_width_ratio * trunk_.height_px;
  return depth_.strip_disparity(from, to, std::max(1, static_cast<int>(std::lround(half_width_px))));
}

std::optional<double> JointDepth::leg_depth_m(Keypoint k, const cv::Point2d& pixel) const {
  const double length_px = options_.foot_band_ratio * trunk_.height_px;
  if (length_px <= 0) return std::nullopt;
  std::optional<double> disparity_px;
  if (k == Keypoint::kFootLeft || k == Keypoint::kFootRight) {
    // The shin above the foot: the foot itself blends into the floor (and is cut off by the floor removal).
    const cv::Point2d toward = trunk_.com - pixel;
    const double norm = cv::norm(toward);
    if (norm <= 0) return std::nullopt;
    const std::optional<double>& classed = trunk_.feet_disparity_px[k == Keypoint::kFootLeft ? 0 : 1];
    disparity_px = classed ? classed : leg_band_disparity(pixel, pixel + toward * (length_px / norm));
    if (!disparity_px || !(*disparity_px > 0)) return std::nullopt;
    const double shin_m = depth_.geometry().depth_at_disparity(*disparity_px);
    const double facing_z = trunk_.heading_xz ? trunk_.heading_xz->y : -1.0;
    const double height_m = trunk_.height_px * shin_m / depth_.geometry().focal_px;
    const double offset_m = leg_centre_offset_m(options_, trunk_) + facing_z * options_.foot_forward_ratio * height_m;
    return shin_m + (classed ? options_.leg_class_offset_share : 1.0) * offset_m;
  } else {
    const cv::Point2d half(0.0, 0.5 * length_px);
    disparity_px = leg_band_disparity(pixel - half, pixel + half);
  }
  if (!disparity_px || !(*disparity_px > 0)) return std::nullopt;
  return depth_.geometry().depth_at_disparity(*disparity_px) + leg_centre_offset_m(options_, trunk_);
}

std::optional<cv::Point3d> JointDepth::point_of(Keypoint k, const cv::Point2d& pixel) const {
  switch (k) {
    case Keypoint::kHead:
    case Keypoint::kNeck:
    case Keypoint::kWaist:
    case Keypoint::kHipLeft:
    case Keypoint::kHipRight:
    case Keypoint::kShoulderLeft:
    case Keypoint::kShoulderRight: {
      if (!centre_depth_m_) return std::nullopt;
      // Only above the torso's middle (head, neck, shoulders): at the waist the lower half's arms and hands
      // make the slope cost more than it gains (measured on the synthetic recordings). Not beyond the torso
      // either: the head takes the line at the neck's row and its own offset ahead of the neck (the slope carried
      // up to the head was noise: a standing person's head 68 -> 46 mm in 3D on seeds 201-203).
      const double row_px = k == Keypoint::kHead && trunk_.neck ? trunk_.neck->y : pixel.y;
      const double along_m = slope_m_per_px_ * std::min(0.0, row_px - centre_row_px_);
      return at_depth(depth_.geometry(), pixel, *centre_depth_m_ + along_m + side_offset_m(k) + forward_offset_m(k));
    }
    case Keypoint::kFootLeft:
    case Keypoint::kFootRight:
    case Keypoint::kKneeLeft:
    case Keypoint::kKneeRight: {
      const std::optional<double> z = leg_depth_m(k, pixel);
      if (!z) return std::nullopt;
      return at_depth(depth_.geometry(), pixel, *z);
    }
    default:
      return std::nullopt;
  }
}

}  // namespace smc::pose
