#include "synth/noise.h"

#include <gtest/gtest.h>

#include <cmath>

namespace smc::synth {
namespace {

TEST(Noise, HashesArePureFunctionsOfTheirKeys) {
  EXPECT_EQ(hash_of(1, 2, 3), hash_of(1, 2, 3));
  EXPECT_NE(hash_of(1, 2, 3), hash_of(1, 3, 2));
  EXPECT_NE(hash_of(1, 2, 3), hash_of(2, 2, 3));
  static_assert(hash_of(7, 8) == hash_of(7, 8), "usable at compile time");
}

TEST(Noise, UniformAndGaussianHaveTheRightMoments) {
  double sum = 0, sum2 = 0, gsum = 0, gsum2 = 0;
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) {
    const double u = uniform01(hash_of(42, i));
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    const double g = approx_gaussian(hash_of(43, i));
    gsum += g;
    gsum2 += g * g;
  }
  EXPECT_NEAR(sum / kN, 0.5, 0.01);
  EXPECT_NEAR(sum2 / kN - 0.25, 1.0 / 12.0, 0.005);
  EXPECT_NEAR(gsum / kN, 0.0, 0.03);
  EXPECT_NEAR(gsum2 / kN, 1.0, 0.04);
}

TEST(Noise, ValueNoiseIsBoundedContinuousAndKeyed) {
  for (int i = 0; i < 200; ++i) {
    const double x = 0.37 * i - 20.0, y = 0.11 * i, z = -0.23 * i;
    const double n = value_noise_3d(x, y, z, 5);
    ASSERT_GE(n, 0.0);
    ASSERT_LE(n, 1.0);
    EXPECT_NEAR(value_noise_3d(x + 1e-6, y, z, 5), n, 1e-4);
    const double m = value_noise_2d(x, y, 9);
    ASSERT_GE(m, 0.0);
    ASSERT_LE(m, 1.0);
  }
  EXPECT_NE(value_noise_3d(0.5, 0.5, 0.5, 1), value_noise_3d(0.5, 0.5, 0.5, 2));
}

TEST(Noise, OctavesFinerThanThePixelFootprintFadeOut) {
  EXPECT_DOUBLE_EQ(band_weight(0.04, 0.01), 1.0);  // four footprints or more: full detail
  EXPECT_DOUBLE_EQ(band_weight(0.02, 0.01), 0.0);  // at the Nyquist limit: nothing
  EXPECT_DOUBLE_EQ(band_weight(0.03, 0.01), 0.5);
  const FbmSpec spec{0.1, 6, 0.7};
  // With a footprint wider than the coarsest octave the texture is flat.
  EXPECT_DOUBLE_EQ(fbm_3d({0.3, 0.2, 0.1}, 3, spec, 1.0), 0.0);
  // The variance drops as the footprint grows.
  double fine = 0, coarse = 0;
  for (int i = 0; i < 2000; ++i) {
    const cv::Vec3d p(0.013 * i, 0.007 * i, 0.003 * i);
    fine += std::pow(fbm_3d(p, 3, spec, 0.0005), 2);
    coarse += std::pow(fbm_3d(p, 3, spec, 0.02), 2);
  }
  EXPECT_GT(fine, 1.2 * coarse);
  EXPECT_NEAR(std::sqrt(fine / 2000), 0.17, 0.08);
}

TEST(Noise, FilteredLinesAreTheBoxFilteredPattern) {
  // 1 cm lines every 50 cm: a footprint inside a line is fully covered, far from it not at all.
  EXPECT_DOUBLE_EQ(filtered_lines(0.0, 0.5, 0.01, 0.002), 1.0);
  EXPECT_DOUBLE_EQ(filtered_lines(0.25, 0.5, 0.01, 0.002), 0.0);
  // A footprint much wider than a line sees its width fraction.
  EXPECT_NEAR(filtered_lines(0.0, 0.5, 0.01, 0.1), 0.1, 1e-12);
  // Beyond half the period the average grey.
  EXPECT_DOUBLE_EQ(filtered_lines(0.1, 0.5, 0.01, 0.3), 0.02);
}

}  // namespace
}  // namespace smc::synth
