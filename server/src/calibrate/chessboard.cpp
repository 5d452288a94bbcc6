#include "calibrate/chessboard.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <regex>
#include <sstream>

#include "core/check.h"

namespace smc::calibrate {
namespace {

std::vector<cv::Point3f> board_points(const Board& board) {
  std::vector<cv::Point3f> points;
  for (int row = 0; row < board.inner_corners.height; ++row) {
    for (int col = 0; col < board.inner_corners.width; ++col) {
      points.emplace_back(static_cast<float>(col * board.square_m), static_cast<float>(row * board.square_m), 0.0f);
    }
  }
  return points;
}

double mean_motion(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b) {
  if (a.size() != b.size() || a.empty()) return 1e9;
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += cv::norm(a[i] - b[i]);
  return sum / static_cast<double>(a.size());
}

std::string size_text(cv::Size size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

}  // namespace

cv::Size parse_board_size(const std::string& text) {
  static const std::regex kBoard("([0-9]{1,2})x([0-9]{1,2})");
  std::smatch match;
  if (std::regex_match(text, match, kBoard)) {
    const int cols = std::stoi(match[1]), rows = std::stoi(match[2]);
    if (cols >= 2 && rows >= 2 && cols <= 64 && rows <= 64 && cols != rows) return {cols, rows};
    if (cols == rows) {
      throw core::InputError(
          "--board must have different column and row counts (a square board's orientation is "
          "ambiguous), got \"" +
          text + "\"");
    }
  }
  throw core::InputError("--board must be COLSxROWS inner corners, 2..64 each (for example 9x6), got \"" + text + "\"");
}

std::optional<std::vector<cv::Point2f>> find_corners(const cv::Mat& gray, cv::Size inner_corners) {
  SMC_CHECK(gray.type() == CV_8UC1, "grey image expected");
  std::vector<cv::Point2f> corners;
  const int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE;
  if (!cv::findChessboardCorners(gray, inner_corners, corners, flags)) return std::nullopt;
  cv::cornerSubPix(gray, corners, cv::Size(11, 11), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01));
  return corners;
}

double epipolar_error_px(const stereo::StereoCalibration& c, const std::vector<std::vector<cv::Point2f>>& left_corners,
                         const std::vector<std::vector<cv::Point2f>>& right_corners) {
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(c.K1, c.D1, c.K2, c.D2, c.image_size, c.R, c.T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0);
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < left_corners.size(); ++i) {
    std::vector<cv::Point2f> left, right;
    cv::undistortPoints(left_corners[i], left, c.K1, c.D1, R1, P1);
    cv::undistortPoints(right_corners[i], right, c.K2, c.D2, R2, P2);
    for (std::size_t j = 0; j < left.size(); ++j) sum += std::abs(left[j].y - right[j].y);
    count += left.size();
  }
  return count > 0 ? sum / static_cast<double>(count) : 0.0;
}

CalibrationReport calibrate_stereo(const std::vector<ImagePair>& pairs, const Board& board, int min_pairs) {
  CalibrationReport report;
  std::vector<std::vector<cv::Point2f>> left_corners, right_corners;
  cv::Size image_size;
  for (const ImagePair& pair : pairs) {
    if (pair.left.empty() || pair.right.empty()) {
      report.rejected.push_back({pair.left.empty() ? pair.left_name : pair.right_name, "cannot be read as an image"});
      continue;
    }
    if (pair.left.size() != pair.right.size()) {
      report.rejected.push_back({pair.right_name, "is " + size_text(pair.right.size()) + " but " + pair.left_name +
                                                      " is " + size_text(pair.left.size())});
      continue;
    }
    if (!image_size.empty() && pair.left.size() != image_size) {
      report.rejected.push_back({pair.left_name, "is " + size_text(pair.left.size()) + ", the first usable pair is " +
                                                     size_text(image_size)});
      continue;
    }
    const std::optional<std::vector<cv::Point2f>> left = find_corners(pair.left, board.inner_corners);
    const std::optional<std::vector<cv::Point2f>> right = find_corners(pair.right, board.inner_corners);
    if (!left || !right) {
      report.rejected.push_back({!left ? pair.left_name : pair.right_name,
                                 "no " + size_text(board.inner_corners) + " chessboard found" +
                                     (!left && !right ? " (nor in " + pair.right_name + ")" : std::string())});
      continue;
    }
    image_size = pair.left.size();  // the first pair with a board sets the size
    left_corners.push_back(*left);
    right_corners.push_back(*right);
  }
  report.images_used = static_cast<int>(left_corners.size());
  if (report.images_used < min_pairs) {
    std::ostringstream message;
    message << "only " << report.images_used << " of " << pairs.size() << " image pairs show the "
            << size_text(board.inner_corners) << " board in both images; at least " << min_pairs << " are needed";
    for (const Rejection& r : report.rejected) message << "\n  " << r.image << ": " << r.reason;
    throw core::InputError(message.str());
  }

  const std::vector<std::vector<cv::Point3f>> object(left_corners.size(), board_points(board));
  stereo::StereoCalibration& c = report.calibration;
  c.image_size = image_size;
  std::vector<cv::Mat> rvecs, tvecs;
  report.left_rms_px = cv::calibrateCamera(object, left_corners, image_size, c.K1, c.D1, rvecs, tvecs);
  report.right_rms_px = cv::calibrateCamera(object, right_corners, image_size, c.K2, c.D2, rvecs, tvecs);
  cv::Mat E, F;
  // Per-camera intrinsics as the starting guess, refined together with R and T.
  c.rms_px = cv::stereoCalibrate(object, left_corners, right_corners, c.K1, c.D1, c.K2, c.D2, image_size, c.R, c.T, E,
                                 F, cv::CALIB_USE_INTRINSIC_GUESS,
                                 cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-6));
  for (cv::Mat* m : {&c.K1, &c.D1, &c.K2, &c.D2, &c.R, &c.T}) m->convertTo(*m, CV_64F);
  c.epipolar_error_px = epipolar_error_px(c, left_corners, right_corners);
  return report;
}

bool BoardCollector::offer(const std::optional<std::vector<cv::Point2f>>& left,
                           const std::optional<std::vector<cv::Point2f>>& right) {
  if (!left || !right) {
    previous_.clear();
    still_count_ = 0;
    return false;
  }
  still_count_ = mean_motion(*left, previous_) < options_.still_px ? still_count_ + 1 : 0;
  previous_ = *left;
  if (still_count_ + 1 < options_.still_frames) return false;
  for (const std::vector<cv::Point2f>& kept : kept_) {
    if (mean_motion(*left, kept) < options_.new_pose_px) return false;
  }
  kept_.push_back(*left);
  still_count_ = 0;
  return true;
}

}  // namespace smc::calibrate
