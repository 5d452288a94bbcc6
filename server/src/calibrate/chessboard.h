// Chessboard calibration of a stereo camera (issue 5; report section 3.3 relies on a calibrated, rectified
// pair): OpenCV chessboard detection with sub-pixel corner refinement, a calibration of each camera alone, then
// the stereo calibration (R, T) with the intrinsics refined jointly, and two quality figures: the stereo RMS
// reprojection error and the epipolar error, the mean vertical disagreement of matched corners after
// rectification (0 for a perfect rig). Each image pair that cannot be used is reported with the reason.
// Also the live-capture helper that decides when a board seen by both cameras is still and new enough to keep.
// Thread-safety: stateless functions; BoardCollector is not thread-safe.
#pragma once

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

#include "stereo/calibration.h"

namespace smc::calibrate {

struct Board {
  cv::Size inner_corners;  // columns x rows of inner corners, e.g. 9x6
  double square_m = 0.025;
};

// "COLSxROWS" with 2..64 each; throws core::InputError naming --board.
cv::Size parse_board_size(const std::string& text);

// The inner corners of the board in a grey image, refined to sub-pixel, in OpenCV's row-major order; nullopt
// when the whole board is not found.
std::optional<std::vector<cv::Point2f>> find_corners(const cv::Mat& gray, cv::Size inner_corners);

struct ImagePair {
  std::string left_name, right_name;  // for messages
  cv::Mat left, right;                // grey
};

struct Rejection {
  std::string image;
  std::string reason;
};

struct CalibrationReport {
  stereo::StereoCalibration calibration;  // with rms_px and epipolar_error_px set
  int images_used = 0;
  double left_rms_px = 0.0, right_rms_px = 0.0;  // of the single-camera calibrations
  std::vector<Rejection> rejected;
};

// Throws core::InputError when fewer than min_pairs pairs show the board in both images (the message lists
// the rejections) or the images differ in size.
CalibrationReport calibrate_stereo(const std::vector<ImagePair>& pairs, const Board& board, int min_pairs = 5);

// Mean |y_left - y_right| of matched corners after undistortion and rectification with calibration.
double epipolar_error_px(const stereo::StereoCalibration& calibration,
                         const std::vector<std::vector<cv::Point2f>>& left_corners,
                         const std::vector<std::vector<cv::Point2f>>& right_corners);

// Live capture: keeps a pair when the board is seen in both eyes, has moved less than still_px (mean corner
// motion) for still_frames frames, and differs from every kept pose by at least new_pose_px.
struct CollectorOptions {
  int still_frames = 3;
  double still_px = 1.0;
  double new_pose_px = 25.0;
};

class BoardCollector {
 public:
  explicit BoardCollector(CollectorOptions options = {}) : options_(options) {}
  // Corners of the current frame (nullopt: board not seen in both); true when this frame should be kept.
  bool offer(const std::optional<std::vector<cv::Point2f>>& left, const std::optional<std::vector<cv::Point2f>>& right);
  int kept() const { return static_cast<int>(kept_.size()); }

 private:
  CollectorOptions options_;
  std::vector<cv::Point2f> previous_;
  int still_count_ = 0;
  std::vector<std::vector<cv::Point2f>> kept_;
};

}  // namespace smc::calibrate
