#include "metrics/metrics_tracker.h"

#include "core/check.h"
#include "pose/moments.h"

namespace smc::metrics {

MetricsTracker::MetricsTracker(const MetricsOptions& options)
    : options_(options),
      kinematics_(options.speed_window_frames, options.max_gap_s),
      filtered_kinematics_(options.filtered_speed_window_s, options.max_gap_s, options.max_filtered_step_speed_mps,
                           options.speed_window_frames) {
  const std::vector<std::string> errors = options.validate();
  SMC_CHECK(errors.empty(), errors.front());
}

void MetricsTracker::reset() {
  kinematics_.reset();
  filtered_kinematics_.reset();
}

core::Metrics MetricsTracker::update(const segment::Silhouette& person, const core::Skeleton& skeleton,
                                     stereo::DepthLookup& depth, double time_s) {
  core::Metrics m;
  if (!person.found || person.mask.empty()) return m;
  SMC_CHECK(person.mask.type() == CV_8UC1, "CV_8U silhouette mask expected");
  const cv::Rect bbox = person.bbox & cv::Rect(0, 0, person.mask.cols, person.mask.rows);
  const pose::BodyRegions regions = pose::body_regions(person.mask, bbox);
  if (regions.whole.area_px <= 0) return m;

  // Principal axes and 2D boxes of the whole, upper and lower body (report 3.5).
  m.axis_whole = pose::principal_axis(regions.whole);
  m.axis_upper = pose::principal_axis(regions.upper);
  m.axis_lower = pose::principal_axis(regions.lower);
  m.box_whole = region_boxes(person.mask, bbox, m.axis_whole);
  m.box_upper = region_boxes(person.mask, regions.upper_rect, m.axis_upper);
  m.box_lower = region_boxes(person.mask, regions.lower_rect, m.axis_lower);
  m.box_3d = box_3d_.estimate(person.mask, bbox, depth);
  m.cyclic_area_px = cyclic_area_px(person.mask, regions.lower_rect);  // eq. 3.10

  // The centre of mass is the waist (report 3.4); its 3D track gives speed and acceleration.
  const core::KeypointEstimate& waist = skeleton[core::Keypoint::kWaist];
  m.com_px = waist.found ? waist.pixel : regions.whole.centroid;
  if (waist.found && waist.depth != core::DepthSource::kNone) {
    m.has_com = true;
    m.com_m = waist.position_m;
    // Raw: the report's formulas on this frame's measurement (the filtered value when tracking replaced it).
    if (waist.track == core::TrackState::kUntracked || waist.has_measured) {
      const Kinematics k = kinematics_.update(waist.has_measured ? waist.measured_m : waist.position_m, time_s);
      m.speed_mps = k.speed_mps;
      m.accel_mps2 = k.accel_mps2;
    }
    if (waist.track != core::TrackState::kUntracked) {
      // The path's fit smooths the steps itself: it takes the measurement the tracker accepted (the Kalman
      // filter's value lags in a turn, and the path cut short there is too slow), the prediction otherwise.
      const bool accepted = waist.track == core::TrackState::kFiltered && waist.has_measured;
      const Kinematics k = filtered_kinematics_.update(accepted ? waist.measured_m : waist.position_m, time_s);
      m.speed_filtered_mps = k.speed_mps;
      m.accel_filtered_mps2 = k.accel_mps2;
    }
  }
  return m;
}

}  // namespace smc::metrics
