// Counter-based hashing and band-limited procedural noise for the synthetic stereo walker (DESIGN section 6,
// synth/). Every random quantity of a synthetic recording is a pure function of the seed and of counters
// (frame, camera, pixel, lattice point), never of a generator's state, so the output is byte-identical
// whatever the thread count or the order of evaluation. Textures are multi-octave value noise whose octaves
// finer than the pixel footprint are faded out, so that no size aliases. Thread-safety: stateless.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>

namespace smc::synth {

// splitmix64's finaliser: a bijective 64-bit mix with full avalanche.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

// Hash of a key sequence: hash_of(seed, frame, camera, pixel) and so on.
constexpr std::uint64_t hash_combine(std::uint64_t h, std::uint64_t value) {
  return mix64(h ^ (value + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2)));
}
template <typename... Values>
constexpr std::uint64_t hash_of(std::uint64_t first, Values... values) {
  std::uint64_t h = mix64(first + 0x632be59bd9b4e019ULL);
  ((h = hash_combine(h, static_cast<std::uint64_t>(values))), ...);
  return h;
}

// Uniform in [0, 1) from a hash (53 bits).
constexpr double uniform01(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }
// Uniform in [low, high) from a hash.
constexpr double uniform_in(std::uint64_t h, double low, double high) { return low + (high - low) * uniform01(h); }
// Approximately standard normal from one hash: the sum of four 16-bit uniforms (Irwin-Hall), rescaled.
// Its tails end at +-3.46 sigma, which is fine for sensor noise and much cheaper than Box-Muller.
constexpr double approx_gaussian(std::uint64_t h) {
  const double sum = static_cast<double>(h & 0xffff) + static_cast<double>((h >> 16) & 0xffff) +
                     static_cast<double>((h >> 32) & 0xffff) + static_cast<double>(h >> 48);
  // mean 4 * 32767.5, variance 4 * (65536^2 - 1) / 12
  return (sum - 131070.0) * (1.0 / 37837.23);
}

// Value noise on the integer lattice with quintic interpolation, in [0, 1].
double value_noise_2d(double x, double y, std::uint32_t key);
double value_noise_3d(double x, double y, double z, std::uint32_t key);

struct FbmSpec {
  double wavelength_m = 0.1;  // coarsest octave
  int octaves = 5;            // each half the wavelength of the previous
  double gain = 0.6;          // amplitude ratio between successive octaves
};

// Weight of an octave of the given wavelength at a pixel footprint: 1 when the wavelength spans at least four
// footprints, 0 at two or fewer (the Nyquist limit), linear in between, so detail fades instead of popping.
double band_weight(double wavelength_m, double footprint_m);

// Fractal sums with zero mean and, with every octave resolved, a standard deviation of about 0.17 (that of
// one octave); octaves finer than the footprint are faded out, which lowers it.
double fbm_2d(double x, double y, std::uint32_t key, const FbmSpec& spec, double footprint_m);
double fbm_3d(const cv::Vec3d& p, std::uint32_t key, const FbmSpec& spec, double footprint_m);

// Fraction of a footprint-wide box around coordinate `position` covered by periodic lines of the given width
// and period (grout, seams): the box-filtered line pattern, which cannot alias.
double filtered_lines(double position, double period, double width, double footprint);

}  // namespace smc::synth
