// A stereo rig's calibration (DESIGN section 3): intrinsics K1, D1, K2, D2 and the pose of the right camera
// relative to the left (x_right = R * x_left + T, T in metres), as written by `stereomocap calibrate` and by
// `synth`. Stored as OpenCV FileStorage YAML. Loading validates shapes, image size, focal lengths and baseline
// and throws core::InputError naming the file and the field. Thread-safety: a value; functions are stateless.
#pragma once

#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace smc::stereo {

struct StereoCalibration {
  cv::Size image_size;              // size of one eye's image, pixels
  cv::Mat K1, D1;                   // left camera matrix (3x3, CV_64F) and distortion (1xN, N in {4,5,8,12,14})
  cv::Mat K2, D2;                   // right camera
  cv::Mat R;                        // 3x3 rotation, left camera frame to right camera frame
  cv::Mat T;                        // 3x1 translation in metres
  double rms_px = -1.0;             // optional: reprojection error of the calibration, -1 when unknown
  double epipolar_error_px = -1.0;  // optional: mean vertical disagreement after rectification

  double baseline_m() const;
};

// Errors of a calibration's content, each naming the field ("K1 must be 3x3, got 3x2"); empty when valid.
std::vector<std::string> validation_errors(const StereoCalibration& calibration);

// Reads and validates; throws core::InputError("<path>: <field> ...") on any problem.
StereoCalibration load_calibration(const std::filesystem::path& path);

// Writes image_size, K1, D1, K2, D2, R, T (and rms_px, epipolar_error_px when known). Throws
// core::InputError when the file cannot be written.
void save_calibration(const StereoCalibration& calibration, const std::filesystem::path& path);

}  // namespace smc::stereo
