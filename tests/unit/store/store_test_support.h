// Helpers of the store tests: a temporary data folder and hand-made frame results.
#pragma once

#include <filesystem>
#include <random>
#include <string>

#include "core/result.h"

namespace smc::store::testing {

class TempDir {
 public:
  TempDir() {
    std::random_device random;
    path_ = std::filesystem::temp_directory_path() / ("smc_store_test_" + std::to_string(random()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A frame with one walking person at level 5 (or none when people == 0), its centre of mass moving 1 m/s in x
// and its cyclic area oscillating with a 1 s period. The walking (filtered) speed is 1.2 m/s once its 1.5 s
// window has filled, a value apart from the 5-frame speed's so a test can tell which column it read.
inline core::FrameResult walking_frame(std::int64_t index, double fps = 30.0, int people = 1) {
  core::FrameResult frame;
  frame.index = index;
  frame.time_s = static_cast<double>(index) / fps;
  for (int p = 0; p < people; ++p) {
    core::PersonResult person;
    person.id = p;
    person.direction = core::Direction::kLeftToRight;
    person.skeleton.model_level = 5;
    for (const core::Keypoint k : core::keypoints_of_level(5)) {
      core::KeypointEstimate& estimate = person.skeleton[k];
      estimate.found = true;
      estimate.pixel = {100.0 + index, 50.0 + core::index_of(k)};
      estimate.position_m = {frame.time_s, 0.1 * core::index_of(k), 4.0};
      estimate.depth = core::DepthSource::kDirect;
      estimate.confidence = 1.0;
    }
    person.metrics.has_com = true;
    person.metrics.com_m = {frame.time_s, 0.0, 4.0};
    person.metrics.com_px = {100.0 + index, 120.0};
    person.metrics.speed_mps = index >= 5 ? 1.0 : core::kNaN;
    person.metrics.accel_mps2 = index >= 10 ? 0.0 : core::kNaN;
    person.metrics.speed_filtered_mps = index >= 45 ? 1.2 : core::kNaN;
    person.metrics.accel_filtered_mps2 = index >= 50 ? 0.0 : core::kNaN;
    person.metrics.cyclic_area_px = 1000.0 + 300.0 * std::sin(2.0 * 3.14159265358979 * frame.time_s * 2.0);
    frame.people.push_back(person);
  }
  return frame;
}

}  // namespace smc::store::testing
