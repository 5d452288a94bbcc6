#include "segment/segmenter.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

#include "core/check.h"
#include "segment/mask_stats.h"
#include "segment/reused_mask.h"
#include "segment/silhouette.h"
#include "stereo/depth_lookup.h"
#include "stereo/matcher.h"

namespace smc::segment {
namespace {

// The motion spans at least this share of the person's height when the whole body moves: walking, the double
// difference marks the person from head to feet; a waving arm or the legs of a first step span much less.
constexpr double kWholeBodyMotionShare = 0.7;

constexpr double kSeedQuantile = 0.75;  // of the disparities under the motion mask: the nearest surface
constexpr int kMinSeedSamples = 10;
constexpr double kPersonBoxMargin = 0.1;  // of the box height: the person's box grown for a frame's movement
// The tallest person the window must hold above the motion's lowest row: where only the legs move (the first
// steps, a person walking away), the window grown around the motion alone stops below the head.
constexpr double kTallestPersonM = 2.1;
// A still person's silhouette (a detection's) is between these heights: a child or a crouching adult and a tall
// one with a raised hand, plus the band's fattening of the outline.
constexpr double kShortestStillPersonM = 1.0;
constexpr double kPersonHeightSlackM = 0.4;
constexpr double kStillPersonUpperShare = 0.6;  // of the detection's core: down to about the knees

cv::Rect grown_box(const cv::Rect& box) {
  const int margin = static_cast<int>(std::lround(kPersonBoxMargin * box.height));
  return {box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin};
}

const SegmentOptions& checked(const SegmentOptions& options) {
  const std::vector<std::string> errors = options.validate();
  SMC_CHECK(errors.empty(), errors.front());
  return options;
}

}  // namespace

Segmenter::Segmenter(const SegmentOptions& options, const stereo::StereoOptions& stereo_options,
                     const stereo::RectifiedGeometry& geometry)
    : options_(checked(options)),
      stereo_options_(stereo_options),
      geometry_(geometry),
      filter_(options.close_kernel_px),
      detector_(options.still_person_min_score),
      // Half the SAD window on either side: how far the matcher spreads a surface's disparity beyond its edge.
      motion_kernel_(cv::getStructuringElement(
          cv::MORPH_ELLIPSE, {2 * (stereo_options.block_size / 2) + 1, 2 * (stereo_options.block_size / 2) + 1})) {}

void Segmenter::reset() {
  floor_.reset();
  memory_ = Memory{};
  detector_wait_frames_ = 0;
  previous_disparity16_.release();
  result_ = SegmentationResult{};
}

cv::Rect Segmenter::grown_window(const cv::Rect& box) const {
  const int margin = static_cast<int>(std::lround(options_.search_margin * box.height));
  const cv::Rect grown(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin);
  return grown & cv::Rect(0, 0, image_size_.width, image_size_.height);
}

std::optional<double> Segmenter::nearest_quartile_disparity(const cv::Mat& disparity16, const cv::Rect& box,
                                                            const cv::Mat& mask) {
  const int max16 = (stereo_options_.min_disparity + stereo_options_.num_disparities) * stereo::kDisparityScale;
  histogram_.assign(static_cast<std::size_t>(max16 + 1), 0);
  int count = 0;
  for (int y = box.y; y < box.y + box.height; ++y) {
    const unsigned char* m_row = mask.empty() ? nullptr : mask.ptr<unsigned char>(y);
    const short* d_row = disparity16.ptr<short>(y);
    for (int x = box.x; x < box.x + box.width; ++x) {
      if ((m_row != nullptr && m_row[x] == 0) || d_row[x] <= 0 || d_row[x] > max16) continue;
      ++histogram_[static_cast<std::size_t>(d_row[x])];
      ++count;
    }
  }
  if (count < kMinSeedSamples) return std::nullopt;
  const int wanted = static_cast<int>(std::ceil(kSeedQuantile * count));
  int seen = 0;
  for (std::size_t d = 0; d < histogram_.size(); ++d) {
    seen += histogram_[d];
    if (seen >= wanted) return static_cast<double>(d) / stereo::kDisparityScale;
  }
  return std::nullopt;  // unreachable: the histogram holds count values
}

bool Segmenter::motion_seed(const cv::Mat& motion, const cv::Mat& previous_disparity16, Seed& seed) {
  const MaskStats stats = mask_stats(motion, cv::Rect(0, 0, motion.cols, motion.rows));  // eq. 3.1, 3.2
  const double fraction = stats.count / static_cast<double>(motion.total());
  // Too little is noise; too much is a global change (illumination, camera shake), not a person.
  if (stats.count == 0 || fraction < options_.min_motion_fraction || fraction > options_.max_motion_fraction) {
    return false;
  }
  seed.com_px = stats.com_px;
  // The motion mask marks the mover where it was in frame n-1 (eq. 2.8), so its disparity is read from frame
  // n-1. Mostly those pixels are the mover; the others are what it uncovers or, for a limb swinging back and
  // forth, where it was two frames ago: background, always farther. So the upper quartile, not the mean.
  std::optional<double> disparity_px = nearest_quartile_disparity(previous_disparity16, stats.bbox, motion);
  if (!disparity_px) {
    // Too few moving pixels with a disparity (a textureless mover): the ROI look-up at the centre (report 3.3).
    stereo::DepthLookup plain(previous_disparity16, geometry_, stereo_options_);
    if (const std::optional<stereo::DepthSample> sample = plain.disparity_at(seed.com_px)) {
      disparity_px = sample->disparity_px;
    }
  }
  if (!disparity_px || !(*disparity_px > 0)) return false;
  seed.disparity_px = *disparity_px;
  seed.window = grown_window(stats.bbox);
  // Up to a tall person's height above the motion's lowest row, at the mover's depth (H f / Z = H d / B).
  const int tallest_px = static_cast<int>(std::ceil(kTallestPersonM * seed.disparity_px / geometry_.baseline_m));
  const int top = std::max(0, stats.bbox.y + stats.bbox.height - tallest_px);
  if (top < seed.window.y) seed.window = cv::Rect(seed.window.x, top, seed.window.width, seed.window.br().y - top);
  seed.person_box = grown_box(stats.bbox);
  // The remembered body too, so that it is segmented whole even when only an arm moves.
  if (memory_.valid) {
    seed.window |= grown_window(memory_.bbox);
    seed.person_box |= grown_box(memory_.bbox);
  }
  seed.from_motion = true;
  seed.motion_box = stats.bbox;
  return true;
}

bool Segmenter::memory_seed(Seed& seed) const {
  if (!memory_.valid || memory_.frames_without_motion >= options_.memory_frames) return false;
  seed.com_px = memory_.com_px;
  seed.disparity_px = memory_.disparity_px;
  seed.window = grown_window(memory_.bbox);
  seed.person_box = grown_box(memory_.bbox);
  seed.from_motion = false;
  return true;
}

bool Segmenter::still_person_seed(const cv::Mat& left_gray, const cv::Mat& disparity16, Seed& seed) {
  if (!options_.detect_still_people) return false;
  if (detector_wait_frames_ > 0) {
    --detector_wait_frames_;
    return false;
  }
  detector_wait_frames_ = options_.still_person_interval_frames - 1;
  const std::optional<PersonDetection> detection = detector_.detect(left_gray);
  if (!detection) return false;
  const cv::Rect image(0, 0, image_size_.width, image_size_.height);
  const cv::Rect core = person_core(detection->box) & image;
  // The rows above the knees: lower down the floor behind the legs (farther) and in front of the feet (nearer)
  // fill the box. There the nearest quartile is the person, as under the motion mask.
  const cv::Rect upper(core.x, core.y, core.width, static_cast<int>(std::lround(kStillPersonUpperShare * core.height)));
  const std::optional<double> disparity_px = nearest_quartile_disparity(disparity16, upper, cv::Mat());
  if (!disparity_px || !(*disparity_px > 0)) return false;
  seed.com_px = cv::Point2d(core.x + core.width / 2.0, core.y + core.height / 2.0);
  seed.disparity_px = *disparity_px;
  seed.window = grown_window(detection->box & image);
  seed.person_box = grown_box(detection->box) & image;
  seed.from_motion = false;
  return true;
}

bool Segmenter::plausible_still_person(const Silhouette& person, const Seed& seed) const {
  // The detector's false alarms (a door, a coat stand) have a silhouette of the wrong size, or elsewhere.
  const double height_m = silhouette_height_m(person, geometry_);
  return seed.person_box.contains(cv::Point(static_cast<int>(person.com_px.x), static_cast<int>(person.com_px.y))) &&
         height_m >= kShortestStillPersonM && height_m <= kTallestPersonM + kPersonHeightSlackM;
}

bool Segmenter::segment_from(const Seed& seed, const cv::Mat& motion, const cv::Mat& disparity16,
                             const FloorPlane* floor, Silhouette& person) {
  const DisparityBand whole_band = band_around(seed.disparity_px, options_.depth_band_m, geometry_);
  const DisparityBand band =
      cut_before_background(whole_band, seed.disparity_px, disparity16, seed.window, seed.person_box, floor, geometry_,
                            options_.background_peak_fraction, histogram_);
  const cv::Mat& filtered = filter_.filter(disparity16, seed.window, band, floor, options_.floor_margin_m);
  const bool near_background = band.low16 > whole_band.low16;
  const cv::Mat& region =
      options_.trim_to_motion_near_background && near_background && whole_body_moves(seed, filter_.region_rect())
          ? trimmed_to_motion(filtered, filter_.region_rect(), motion)
          : filtered;

  const int min_area_px =
      std::max(1, static_cast<int>(std::ceil(options_.min_person_fraction * static_cast<double>(motion.total()))));
  // One image-size buffer for every frame (issue 7): select() needs it zero, so only what it last wrote is cleared.
  clear_written(person_mask_, image_size_, person_written_);
  const cv::Mat seed_motion = seed.from_motion ? motion : cv::Mat();
  cv::Rect kept_box;
  const cv::Rect remembered = memory_.valid ? memory_.bbox : cv::Rect();
  const int area = selector_.select(region, filter_.region_rect(), seed.window, seed_motion, seed.com_px, remembered,
                                    memory_.area_px, min_area_px, person_mask_, kept_box);
  person_written_ = kept_box;  // holds every pixel written; empty when nothing was
  if (area == 0) return false;
  describe_mask(person_mask_, kept_box, person);
  if (!person.found) return false;
  person.disparity_px =
      robust_disparity(disparity16, person_mask_, person.bbox, band, histogram_).value_or(seed.disparity_px);
  person.depth_m = geometry_.depth_at_disparity(person.disparity_px);
  person.mask = person_mask_;  // a header: valid until the next segment()
  restore_feet(disparity16, band, floor, person);
  return true;
}

bool Segmenter::whole_body_moves(const Seed& seed, const cv::Rect& region_box) const {
  if (!seed.from_motion) return false;
  const int body_px = memory_.valid ? memory_.bbox.height : region_box.height;
  return seed.motion_box.height >= kWholeBodyMotionShare * body_px;
}

const cv::Mat& Segmenter::trimmed_to_motion(const cv::Mat& region, const cv::Rect& roi, const cv::Mat& motion) {
  clear_written(trimmed_, image_size_, trimmed_written_);
  trimmed_written_ = roi;
  if (roi.empty()) return trimmed_;
  // Dilating the roi of the whole mask reads the motion just outside it too.
  cv::dilate(motion(roi), grown_motion_, motion_kernel_);
  cv::bitwise_and(region(roi), grown_motion_, trimmed_(roi));
  return trimmed_;
}

void Segmenter::restore_feet(const cv::Mat& disparity16, const DisparityBand& band, const FloorPlane* floor,
                             Silhouette& person) {
  if (!options_.restore_feet) {
    person.feet_mask = cv::Mat();
    person.feet_bbox = person.bbox;
    return;
  }
  clear_written(feet_mask_, image_size_, feet_written_);
  person_mask_(person.bbox).copyTo(feet_mask_(person.bbox));
  person.feet_bbox = person.bbox;
  if (floor != nullptr) {
    // The closing bridges holes of the SAD disparity this wide; the restored rows may have the same.
    const int max_gap_px = options_.close_kernel_px / 2;
    const cv::Rect restored = restore_floor_contact(disparity16, person_mask_, person.bbox, band, *floor,
                                                    options_.floor_margin_m, max_gap_px, feet_mask_, column_bottoms_);
    if (!restored.empty()) person.feet_bbox |= restored;
  }
  feet_written_ = person.feet_bbox;
  person.feet_mask = feet_mask_;  // a header, like mask
}

const SegmentationResult& Segmenter::segment(const cv::Mat& left_gray, const DoubleFrameDifference& difference,
                                             const cv::Mat& disparity16) {
  SMC_CHECK(left_gray.type() == CV_8UC1, "grey 8-bit image expected, type " << left_gray.type());
  SMC_CHECK(disparity16.type() == CV_16SC1, "CV_16S disparity expected, type " << disparity16.type());
  SMC_CHECK(left_gray.size() == disparity16.size(), left_gray.size() << " vs " << disparity16.size());
  // Catches a caller that did not push this frame (a reset or never-pushed difference has no motion buffer).
  SMC_CHECK(difference.motion().size() == left_gray.size(),
            "push left_gray into the difference first: motion " << difference.motion().size());
  if (left_gray.size() != image_size_) {
    reset();
    image_size_ = left_gray.size();
  }
  result_.people.clear();

  const cv::Mat& motion = difference.motion();
  result_.motion_mask = motion;  // a header, no copy: the preview copies what it hands to its thread
  result_.floor_valid =
      options_.remove_floor &&
      floor_.update(disparity16, geometry_, memory_.valid ? memory_.bbox : cv::Rect(), options_.floor_refresh_frames);

  const bool first_frame = previous_disparity16_.empty();
  const FloorPlane* floor = result_.floor_valid ? &floor_ : nullptr;
  if (first_frame && options_.remove_floor && floor == nullptr) {
    if (difference.ready()) {
      // The first fit reads the whole lower image, where the mover's legs can leave the floor just short of its
      // inlier share. A fit without the motion's box serves this frame only: adopted as the model, which later
      // fits are smoothed against, it made the next frames' feet worse (swaps 4.8 -> 5.3 % on seeds 201-203).
      first_frame_floor_.reset();
      const cv::Rect motion_box = mask_stats(motion, cv::Rect(0, 0, motion.cols, motion.rows)).bbox;
      if (first_frame_floor_.update(disparity16, geometry_, motion_box, options_.floor_refresh_frames)) {
        floor = &first_frame_floor_;
      }
    }
    if (floor == nullptr) {
      // No floor yet: the silhouette would take the floor with it and the tracks would start from that; the
      // next frame tries again.
      disparity16.copyTo(previous_disparity16_);
      return result_;
    }
  }
  result_.floor_valid = floor != nullptr;
  // One person for now (report 5.1); each seed is tried in turn, motion first.
  Silhouette person;
  Seed seed;
  // The first frame segmented after a reset has no earlier disparity: its own shows the mover under the motion
  // too (the difference's other frame has the background there, which is farther).
  const cv::Mat& seed_disparity = first_frame ? disparity16 : previous_disparity16_;
  bool found = difference.ready() && motion_seed(motion, seed_disparity, seed) &&
               segment_from(seed, motion, disparity16, floor, person);
  // While someone is followed the detector waits; once nobody is, it runs at once.
  if (found) {
    memory_.frames_without_motion = 0;
    detector_wait_frames_ = 0;
  } else if (memory_seed(seed)) {
    ++memory_.frames_without_motion;
    found = segment_from(seed, motion, disparity16, floor, person);
    if (found) detector_wait_frames_ = 0;
  } else {
    // Nobody moves and nobody is remembered (any more): someone may stand still.
    memory_.valid = false;
    // Only once the difference could show motion: before that a walker is not still, and the detector's box
    // would seed them where the motion's would not.
    found = difference.ready() && still_person_seed(left_gray, disparity16, seed) &&
            segment_from(seed, motion, disparity16, floor, person) && plausible_still_person(person, seed);
    memory_.frames_without_motion = 0;  // seen by the detector: remembered as long again
  }
  if (found) {
    memory_.valid = true;
    memory_.com_px = person.com_px;
    memory_.disparity_px = person.disparity_px;
    memory_.bbox = person.bbox;
    memory_.area_px = person.area_px;
    result_.people.push_back(std::move(person));
  }
  disparity16.copyTo(previous_disparity16_);
  return result_;
}

}  // namespace smc::segment
