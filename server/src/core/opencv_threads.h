// OpenCV's thread count for a scope (its pool is process-wide): set on construction, the previous count restored
// on destruction, however the scope ends. Thread-safety: as cv::setNumThreads, meant for one thread at a time.
#pragma once

#include <opencv2/core/utility.hpp>

namespace smc::core {

class OpenCvThreads {
 public:
  explicit OpenCvThreads(int threads) : previous_(cv::getNumThreads()) { cv::setNumThreads(threads); }
  ~OpenCvThreads() { cv::setNumThreads(previous_); }
  OpenCvThreads(const OpenCvThreads&) = delete;
  OpenCvThreads& operator=(const OpenCvThreads&) = delete;

 private:
  int previous_;
};

}  // namespace smc::core
