// The image sensor of each synthetic camera (DESIGN section 6, synth/): slight optical blur (Gaussian,
// sigma 0.6 px), per-camera gain and offset (the two cameras of a real rig never match exactly, report 3.1
// step 5), Gaussian read noise (sigma 2 grey levels) and 8-bit quantisation to BGR. The noise of each pixel
// and channel is a hash of (seed, frame, camera, pixel, channel), so it is reproducible and independent of
// evaluation order. Thread-safety: stateless.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>

namespace smc::synth {

struct SensorModel {
  double blur_sigma_px = 0.6;
  double gain = 1.0;         // multiplies the radiance
  double offset_grey = 0.0;  // added after the gain, grey levels
  double noise_sigma_grey = 2.0;
};

// The left camera is the reference; the right one is a little darker with a small black-level offset.
SensorModel left_sensor();
SensorModel right_sensor();

// radiance_rgb: CV_32FC3 linear RGB (1.0 = white); bgr: CV_8UC3 output.
void expose(const cv::Mat& radiance_rgb, const SensorModel& sensor, std::uint64_t seed, std::int64_t frame, int camera,
            cv::Mat& bgr);

}  // namespace smc::synth
