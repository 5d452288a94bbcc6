#include "synth/noise.h"

#include <algorithm>
#include <cmath>

namespace smc::synth {
namespace {

// MurmurHash3's 32-bit finaliser over a mixed lattice point: cheap and well distributed.
inline std::uint32_t lattice_hash(std::int32_t x, std::int32_t y, std::int32_t z, std::uint32_t key) {
  std::uint32_t h = key;
  h ^= static_cast<std::uint32_t>(x) * 0x8da6b343u;
  h = (h << 13) | (h >> 19);
  h ^= static_cast<std::uint32_t>(y) * 0xd8163841u;
  h = (h << 13) | (h >> 19);
  h ^= static_cast<std::uint32_t>(z) * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x85ebca6bu;
  h ^= h >> 13;
  h *= 0xc2b2ae35u;
  h ^= h >> 16;
  return h;
}

inline double lattice_value(std::int32_t x, std::int32_t y, std::int32_t z, std::uint32_t key) {
  return static_cast<double>(lattice_hash(x, y, z, key) >> 8) * (1.0 / 16777215.0);
}

// Quintic fade: C2 continuous, so shading of the texture shows no lattice creases.
inline double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
inline double lerp(double a, double b, double t) { return a + (b - a) * t; }

inline std::uint32_t octave_key(std::uint32_t key, int octave) {
  return key * 0x9e3779b1u + static_cast<std::uint32_t>(octave) * 0x7f4a7c15u + 0x165667b1u;
}

}  // namespace

double value_noise_2d(double x, double y, std::uint32_t key) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<std::int32_t>(fx), iy = static_cast<std::int32_t>(fy);
  const double sx = fade(x - fx), sy = fade(y - fy);
  const double a = lerp(lattice_value(ix, iy, 0, key), lattice_value(ix + 1, iy, 0, key), sx);
  const double b = lerp(lattice_value(ix, iy + 1, 0, key), lattice_value(ix + 1, iy + 1, 0, key), sx);
  return lerp(a, b, sy);
}

double value_noise_3d(double x, double y, double z, std::uint32_t key) {
  const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const auto ix = static_cast<std::int32_t>(fx), iy = static_cast<std::int32_t>(fy), iz = static_cast<std::int32_t>(fz);
  const double sx = fade(x - fx), sy = fade(y - fy), sz = fade(z - fz);
  const double a0 = lerp(lattice_value(ix, iy, iz, key), lattice_value(ix + 1, iy, iz, key), sx);
  const double b0 = lerp(lattice_value(ix, iy + 1, iz, key), lattice_value(ix + 1, iy + 1, iz, key), sx);
  const double a1 = lerp(lattice_value(ix, iy, iz + 1, key), lattice_value(ix + 1, iy, iz + 1, key), sx);
  const double b1 = lerp(lattice_value(ix, iy + 1, iz + 1, key), lattice_value(ix + 1, iy + 1, iz + 1, key), sx);
  return lerp(lerp(a0, b0, sy), lerp(a1, b1, sy), sz);
}

double band_weight(double wavelength_m, double footprint_m) {
  if (!(footprint_m > 0.0)) return 1.0;
  return std::clamp(wavelength_m / footprint_m * 0.5 - 1.0, 0.0, 1.0);
}

// Sums band-limited octaves of a value-noise sampler (sample(inverse_wavelength, octave_key) in [0, 1]),
// normalised by the octaves' total energy; shared by the 2D and 3D noises.
template <typename Sampler>
double fbm(std::uint32_t key, const FbmSpec& spec, double footprint_m, const Sampler& sample) {
  double sum = 0.0, amplitude = 1.0, energy = 0.0, wavelength = spec.wavelength_m;
  for (int octave = 0; octave < spec.octaves; ++octave) {
    energy += amplitude * amplitude;
    const double weight = band_weight(wavelength, footprint_m);
    if (weight > 0.0) {
      const double inverse = 1.0 / wavelength;
      sum += amplitude * weight * (sample(inverse, octave_key(key, octave)) - 0.5);
    }
    amplitude *= spec.gain;
    wavelength *= 0.5;
  }
  return energy > 0.0 ? sum / std::sqrt(energy) : 0.0;
}

double fbm_2d(double x, double y, std::uint32_t key, const FbmSpec& spec, double footprint_m) {
  return fbm(key, spec, footprint_m,
             [&](double inverse, std::uint32_t k) { return value_noise_2d(x * inverse, y * inverse, k); });
}

double fbm_3d(const cv::Vec3d& p, std::uint32_t key, const FbmSpec& spec, double footprint_m) {
  return fbm(key, spec, footprint_m, [&](double inverse, std::uint32_t k) {
    return value_noise_3d(p[0] * inverse, p[1] * inverse, p[2] * inverse, k);
  });
}

double filtered_lines(double position, double period, double width, double footprint) {
  const double mean = width / period;
  if (footprint >= 0.5 * period) return mean;  // too fine to resolve: the average grey
  // Distance to the nearest line centre, then the overlap of [d - f/2, d + f/2] with [-w/2, w/2].
  const double d = std::abs(position / period - std::floor(position / period + 0.5)) * period;
  const double f = std::max(footprint, 1e-9);
  const double overlap = std::min(d + 0.5 * f, 0.5 * width) - std::max(d - 0.5 * f, -0.5 * width);
  const double coverage = std::clamp(overlap / f, 0.0, 1.0);
  // Blend towards the mean as the footprint nears the period, so the transition is continuous.
  const double blend = std::clamp(footprint / (0.5 * period) * 2.0 - 1.0, 0.0, 1.0);
  return coverage + (mean - coverage) * blend;
}

}  // namespace smc::synth
