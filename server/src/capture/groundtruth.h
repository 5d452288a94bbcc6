// groundtruth.csv of a synthetic recording (DESIGN section 3, fixed format): one row per frame and person,
// `frame,time_s,person,` then for each of the 13 joints in core::Keypoint order `J_u,J_v,J_x,J_y,J_z,J_visible`.
// u, v are pixels in the rectified left image; x, y, z metres in the rectified left camera frame (x right,
// y down, z forward); visible is 1 when the joint lies inside the image and is not hidden by another body part.
// Written with fixed-point formatting (%.3f pixels, %.4f metres, %.6f seconds) so that files are reproducible.
// The reader validates the header and every cell and throws core::InputError("<path>:<line>: <column> ...").
// Thread-safety: GroundTruthWriter is not thread-safe; the free functions are stateless.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/keypoints.h"

namespace smc::capture {

inline constexpr int kGroundTruthColumnsPerJoint = 6;
inline constexpr int kGroundTruthColumnCount = 3 + kGroundTruthColumnsPerJoint * core::kJointCount;

struct GroundTruthJoint {
  cv::Point2d pixel;       // rectified left image, pixels
  cv::Point3d position_m;  // rectified left camera frame, metres
  bool visible = false;
};

struct GroundTruthRow {
  std::int64_t frame = 0;
  double time_s = 0.0;
  int person = 0;
  std::array<GroundTruthJoint, core::kJointCount> joints{};

  GroundTruthJoint& operator[](core::Keypoint k) { return joints.at(static_cast<std::size_t>(core::index_of(k))); }
  const GroundTruthJoint& operator[](core::Keypoint k) const {
    return joints.at(static_cast<std::size_t>(core::index_of(k)));
  }
};

// The header line without the newline: "frame,time_s,person,head_u,head_v,...,hand_right_visible".
std::string groundtruth_header();
// The column names of the header, in order.
std::vector<std::string> groundtruth_columns();
// One formatted row without the newline.
std::string format_groundtruth_row(const GroundTruthRow& row);

class GroundTruthWriter {
 public:
  // Creates or truncates the file and writes the header; throws core::InputError when it cannot be written.
  explicit GroundTruthWriter(const std::filesystem::path& path);
  GroundTruthWriter(const GroundTruthWriter&) = delete;
  GroundTruthWriter& operator=(const GroundTruthWriter&) = delete;

  void write(const GroundTruthRow& row);
  // Flushes and closes; throws core::InputError when the data could not be written. Idempotent.
  void finish();
  std::int64_t rows_written() const { return rows_; }

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::int64_t rows_ = 0;
};

// Reads and validates a whole file: exact header, 81 cells per row, integers where integers belong, finite
// numbers elsewhere, visible 0 or 1, frame and person non-negative, frames non-decreasing.
std::vector<GroundTruthRow> load_groundtruth(const std::filesystem::path& path);

}  // namespace smc::capture
