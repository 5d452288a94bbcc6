// Segmentation of the moving person (report 2.2.1 eq. 2.6-2.8 and 3.2): from the double frame difference of the
// rectified left images (frame_difference.h, owned and pushed by the caller, which needs the same motion before
// stereo: issue 7, one difference per frame), its centre of mass, the mover's disparity, a disparity band
// around it inside a window around the motion, removal of the floor (its plane fitted in disparity space,
// floor_plane.h), clean-up (disparity_filter.h), the person's connected components (components.h), and the
// centre of mass of the result. The mover's disparity is read from the previous frame's disparity (where the
// motion mask shows it; the frame's own when it is the first segmented after a reset) as the upper quartile
// under the mask: what a mover uncovers is always farther.
// Remembers the last silhouette: a person who stops moving, or of whom only an arm moves, stays segmented
// whole for memory_frames; a global illumination change (no or whole-frame "motion") is bridged the same way.
// While nobody moves and nobody is remembered, a people detector (still_person_detector.h) looks for a person
// standing still, and its detection seeds the disparity band as the motion would.
// Thread-safety: not thread-safe (keeps the previous frame's disparity and the result buffers).
#pragma once

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

#include "segment/components.h"
#include "segment/disparity_filter.h"
#include "segment/floor_plane.h"
#include "segment/frame_difference.h"
#include "segment/still_person_detector.h"
#include "stereo/rectification.h"
#include "stereo/stereo_options.h"

namespace smc::segment {

struct SegmentOptions {
  // Grey levels, eq. 2.7's threshold: the least one; the frame difference raises it to 3 sigma of the image
  // noise (segment/frame_difference.h). Above the noise, a higher floor only loses the small image motion of
  // a person far away walking toward the camera (at 8, the first 1.5 m of a walk from 6 m were missed).
  int difference_threshold = 5;
  double min_motion_fraction = 0.0005;  // motion pixels / image pixels below which there is no motion
  double max_motion_fraction = 0.4;     // above this the "motion" is a scene change (illumination): use memory
  double depth_band_m = 0.6;            // disparity band: person depth +- this (report 3.2 step 4)
  double search_margin = 0.35;          // spatial window around the motion box, as a fraction of its height
  bool remove_floor = true;             // drop pixels near the fitted floor plane: within floor_margin_m or
  double floor_margin_m = 0.04;         // 1.5 sigma of the floor's measured disparity noise, whichever is more
  int floor_refresh_frames = 10;        // the floor plane is refitted (and smoothed) every this many frames
  int close_kernel_px = 5;              // morphological closing of the filtered region (odd)
  double min_person_fraction = 0.002;   // silhouette area / image area below which nobody is there
  int memory_frames = 45;               // frames the last person is kept while nothing moves
  // Report 5.1, a person near the background: a far surface in the band holding this share of the search
  // window's disparities outside the person cuts the band's far end (cut_before_background); 1 disables it.
  double background_peak_fraction = 0.15;
  // A person who stands still from the start, or for longer than memory_frames, is found by a people detector
  // (segment/still_person_detector.h) while nobody is followed, every still_person_interval_frames frames, at
  // an SVM score of still_person_min_score or more.
  bool detect_still_people = true;
  int still_person_interval_frames = 5;
  double still_person_min_score = 0.5;
  // The foot rows the floor removal takes are restored in Silhouette::feet_mask (restore_floor_contact); false:
  // feet_mask is the mask.
  bool restore_feet = true;
  // Report 5.1 again: where the band was cut before a background close behind the person, the SAD window still
  // spreads the person's disparity over that background beside them (the fattening reaches half the window), and
  // the band keeps it. Then, while the whole body moves, the region is intersected with the motion grown by half
  // the SAD window, as report 2.2.1 intersects the double difference with the disparity filter.
  bool trim_to_motion_near_background = true;

  std::vector<std::string> validate() const;
};

struct Silhouette {
  bool found = false;
  cv::Mat mask;        // CV_8U, 255 inside the person, image size (Segmenter: its reused buffer, see segment())
  cv::Rect bbox;       // of mask
  cv::Point2d com_px;  // centre of mass of mask (eq. 3.1, 3.2)
  double area_px = 0;
  double disparity_px = 0;  // person's disparity: interquartile mean of the mask's valid disparities
  double depth_m = 0;
  // The mask with the feet's lowest rows, which the floor removal takes, restored (restore_floor_contact): for
  // the feet only, since the rest of the model is tuned to the mask's centre of mass. Empty: use mask.
  cv::Mat feet_mask;
  cv::Rect feet_bbox;  // of feet_mask
};

struct SegmentationResult {
  cv::Mat motion_mask;             // double difference result (CV_8U), for the mask preview; a header, see segment()
  std::vector<Silhouette> people;  // at most one person for now
  bool floor_valid = false;
};

class Segmenter {
 public:
  Segmenter(const SegmentOptions& options, const stereo::StereoOptions& stereo_options,
            const stereo::RectifiedGeometry& geometry);

  // left_gray: rectified left image (CV_8U); disparity16: CV_16S fixed point of the same frame. difference: the
  // caller's double difference, into which left_gray has already been pushed (so difference.motion() is this
  // frame's; in its first frame, no motion); the caller also resets it wherever it resets the segmenter.
  // The result and its masks are valid until the next segment() or push() into difference, whichever comes first:
  // the person's mask is a buffer of the segmenter rewritten by the next call, and motion_mask a header of
  // difference.motion(). A consumer that keeps a mask longer must clone it (issue 7: no per-frame allocation).
  // geometry must outlive the segmenter.
  const SegmentationResult& segment(const cv::Mat& left_gray, const DoubleFrameDifference& difference,
                                    const cv::Mat& disparity16);
  // Forgets the previous frame, the floor and the remembered person; the caller's DoubleFrameDifference is not
  // touched.
  void reset();
  // Where the next segment() reads its frame's disparity for the floor (FloorPlane::due_region): the floor's
  // sample rows on a frame that refits the plane or collects a band for it, else empty (issue 7:
  // region-of-interest stereo matches them only then).
  cv::Rect floor_region_due(cv::Size image) const {
    return options_.remove_floor ? floor_.due_region(options_.floor_refresh_frames, image) : cv::Rect();
  }

 private:
  // Where to look for a person: a centre, its disparity and a spatial window.
  struct Seed {
    cv::Point2d com_px;
    double disparity_px = 0;
    cv::Rect window;
    cv::Rect person_box;  // where the person may be: the rest of the window is background
    bool from_motion = false;
    cv::Rect motion_box;  // of the motion mask, when from_motion
  };
  // The last silhouette, used as the seed while nothing moves (report 3.2: the disparity filter segments the
  // whole body even when only part of it moves).
  struct Memory {
    bool valid = false;
    cv::Point2d com_px;
    double disparity_px = 0;
    cv::Rect bbox;
    double area_px = 0;
    int frames_without_motion = 0;
  };

  // previous_disparity16: the disparity of frame n-1, where the motion mask shows the mover.
  bool motion_seed(const cv::Mat& motion, const cv::Mat& previous_disparity16, Seed& seed);
  bool memory_seed(Seed& seed) const;
  // Nobody moves and nobody is remembered: a person standing still, found by the people detector, every
  // still_person_interval_frames frames.
  bool still_person_seed(const cv::Mat& left_gray, const cv::Mat& disparity16, Seed& seed);
  // A detection's silhouette holds a person: its centre in the detection, its height a person's.
  bool plausible_still_person(const Silhouette& person, const Seed& seed) const;
  // The nearest quartile of the valid disparities in box (only under mask unless it is empty).
  std::optional<double> nearest_quartile_disparity(const cv::Mat& disparity16, const cv::Rect& box,
                                                   const cv::Mat& mask);
  cv::Rect grown_window(const cv::Rect& box) const;  // box grown by search_margin * its height, clipped
  // floor: the plane to remove, if any.
  bool segment_from(const Seed& seed, const cv::Mat& motion, const cv::Mat& disparity16, const FloorPlane* floor,
                    Silhouette& person);
  // Whether the motion spans most of the person's height (walking), not a waving arm or the first steps' legs:
  // then the motion can bound the silhouette. region_box: the disparity region's, the person's height when nobody
  // is remembered.
  bool whole_body_moves(const Seed& seed, const cv::Rect& region_box) const;
  // region (zero outside roi) intersected with the motion grown by half the SAD window, in trimmed_.
  const cv::Mat& trimmed_to_motion(const cv::Mat& region, const cv::Rect& roi, const cv::Mat& motion);
  // Fills person.feet_mask and feet_bbox from the person's mask (in person_mask_).
  void restore_feet(const cv::Mat& disparity16, const DisparityBand& band, const FloorPlane* floor, Silhouette& person);

  SegmentOptions options_;
  stereo::StereoOptions stereo_options_;
  const stereo::RectifiedGeometry& geometry_;
  FloorPlane floor_;
  FloorPlane first_frame_floor_;  // a first frame's own fit when floor_'s failed (segment())
  DisparityFilter filter_;
  ComponentSelector selector_;
  StillPersonDetector detector_;
  int detector_wait_frames_ = 0;  // frames until the detector runs again while nobody is followed
  Memory memory_;
  cv::Size image_size_;
  cv::Mat previous_disparity16_;
  cv::Mat person_mask_;      // the silhouette's buffer, reused: zero outside person_written_
  cv::Rect person_written_;  // where the last select() may have written into person_mask_
  cv::Mat feet_mask_;        // the silhouette with its feet restored, reused: zero outside feet_written_
  cv::Rect feet_written_;
  cv::Mat trimmed_;  // the region trimmed to the motion, reused: zero outside trimmed_written_
  cv::Rect trimmed_written_;
  cv::Mat grown_motion_;
  cv::Mat motion_kernel_;            // the motion's growth in trimmed_to_motion
  std::vector<int> column_bottoms_;  // restore_floor_contact's scratch
  std::vector<int> histogram_;
  SegmentationResult result_;
};

}  // namespace smc::segment
