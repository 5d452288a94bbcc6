#include "synth/sensor.h"

#include <opencv2/imgproc.hpp>

#include "core/check.h"
#include "synth/noise.h"

namespace smc::synth {

SensorModel left_sensor() { return {}; }

SensorModel right_sensor() {
  SensorModel s;
  s.gain = 0.95;
  s.offset_grey = 3.0;
  return s;
}

void expose(const cv::Mat& radiance_rgb, const SensorModel& sensor, std::uint64_t seed, std::int64_t frame, int camera,
            cv::Mat& bgr) {
  SMC_CHECK(radiance_rgb.type() == CV_32FC3, radiance_rgb.type());
  cv::Mat blurred;
  if (sensor.blur_sigma_px > 0.0) {
    cv::GaussianBlur(radiance_rgb, blurred, cv::Size(0, 0), sensor.blur_sigma_px, sensor.blur_sigma_px,
                     cv::BORDER_REFLECT_101);
  } else {
    blurred = radiance_rgb;
  }
  bgr.create(radiance_rgb.size(), CV_8UC3);
  const std::uint64_t image_key =
      hash_of(seed, 0x53454e534f52ULL, static_cast<std::uint64_t>(frame), static_cast<std::uint64_t>(camera));
  const double scale = 255.0 * sensor.gain;
  const int width = radiance_rgb.cols;
  cv::parallel_for_(cv::Range(0, radiance_rgb.rows), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v) {
      const auto* in = blurred.ptr<cv::Vec3f>(v);
      auto* out = bgr.ptr<cv::Vec3b>(v);
      for (int u = 0; u < width; ++u) {
        const std::uint64_t pixel_key = hash_combine(image_key, static_cast<std::uint64_t>(v) * 65536u + u);
        for (int c = 0; c < 3; ++c) {
          const double noise = sensor.noise_sigma_grey * approx_gaussian(hash_combine(pixel_key, c));
          const double grey = scale * in[u][c] + sensor.offset_grey + noise;
          out[u][2 - c] = cv::saturate_cast<std::uint8_t>(grey);  // RGB in, BGR out
        }
      }
    }
  });
}

}  // namespace smc::synth
