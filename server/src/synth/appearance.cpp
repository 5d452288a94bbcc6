#include "synth/appearance.h"

#include <array>
#include <cmath>

namespace smc::synth {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;

// Tags that separate the seed's independent draws.
enum class Draw : std::uint64_t {
  kShirtHue = 1,
  kShirtSaturation,
  kShirtValue,
  kShirtStripes,
  kStripePeriod,
  kTrousers,
  kSkin,
  kHair,
  kShoes,
  kSleeves,
  kWallHue,
  kWallValue,
  kFloorTone,
  kPicture,
  kKey,
};

double draw(std::uint64_t seed, Draw what, std::uint64_t index = 0) {
  return uniform01(hash_of(seed, static_cast<std::uint64_t>(what), index));
}

struct Rgb {
  double r, g, b;
};

template <std::size_t N>
cv::Vec3d pick(const std::array<Rgb, N>& palette, double u) {
  const Rgb& c = palette[std::min(N - 1, static_cast<std::size_t>(u * static_cast<double>(N)))];
  return {c.r, c.g, c.b};
}

cv::Vec3d hsv_to_rgb(double h, double s, double v) {
  const double h6 = (h - std::floor(h)) * 6.0;
  const int sector = static_cast<int>(h6) % 6;
  const double f = h6 - std::floor(h6);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (sector) {
    case 0:
      return {v, t, p};
    case 1:
      return {q, v, p};
    case 2:
      return {p, v, t};
    case 3:
      return {p, q, v};
    case 4:
      return {t, p, v};
    default:
      return {v, p, q};
  }
}

constexpr std::array<Rgb, 6> kSkinTones = {Rgb{0.93, 0.76, 0.65}, Rgb{0.89, 0.69, 0.56}, Rgb{0.78, 0.58, 0.44},
                                           Rgb{0.62, 0.44, 0.32}, Rgb{0.45, 0.31, 0.22}, Rgb{0.85, 0.66, 0.53}};
constexpr std::array<Rgb, 6> kHairColours = {Rgb{0.09, 0.07, 0.05}, Rgb{0.24, 0.15, 0.09}, Rgb{0.43, 0.30, 0.17},
                                             Rgb{0.68, 0.56, 0.36}, Rgb{0.16, 0.16, 0.16}, Rgb{0.52, 0.24, 0.12}};
constexpr std::array<Rgb, 7> kTrouserColours = {Rgb{0.22, 0.30, 0.48}, Rgb{0.60, 0.53, 0.39}, Rgb{0.42, 0.42, 0.44},
                                                Rgb{0.18, 0.20, 0.32}, Rgb{0.36, 0.38, 0.24}, Rgb{0.22, 0.22, 0.23},
                                                Rgb{0.40, 0.28, 0.20}};
constexpr std::array<Rgb, 4> kShoeColours = {Rgb{0.14, 0.14, 0.15}, Rgb{0.82, 0.82, 0.80}, Rgb{0.34, 0.22, 0.14},
                                             Rgb{0.24, 0.25, 0.34}};

Material make_material(const cv::Vec3d& base, double accent_scale, double contrast, FbmSpec fine, FbmSpec coarse) {
  Material m;
  m.base_rgb = base;
  m.accent_rgb = base * accent_scale;
  m.contrast = contrast;
  m.fine = fine;
  m.coarse = coarse;
  return m;
}

double smooth_edge(double signed_distance_m, double footprint_m) {
  return std::clamp(0.5 + signed_distance_m / std::max(footprint_m, 1e-6), 0.0, 1.0);
}

}  // namespace

cv::Vec3d material_albedo(const Material& m, const cv::Vec3d& local_m, std::uint32_t key, double footprint_m) {
  const double fine = fbm_3d(local_m, key, m.fine, footprint_m);
  const double coarse = fbm_3d(local_m, key ^ 0x5bd1e995u, m.coarse, footprint_m);
  const double mix = std::clamp(0.5 + 1.5 * coarse, 0.0, 1.0);
  cv::Vec3d albedo = m.base_rgb * (1.0 - mix) + m.accent_rgb * mix;
  double brightness = 1.0 + 2.0 * m.contrast * fine;
  if (m.stripe_period_m > 0.0) {
    const double weight = band_weight(m.stripe_period_m, footprint_m);
    if (weight > 0.0) {
      const double s = std::sin(kTwoPi * local_m[m.stripe_axis] / m.stripe_period_m);
      brightness *= 1.0 + m.stripe_contrast * weight * s;
    }
  }
  albedo *= brightness;
  for (int c = 0; c < 3; ++c) albedo[c] = std::clamp(albedo[c], 0.02, 0.95);
  return albedo;
}

BodyAppearance body_appearance_from_seed(std::uint64_t seed) {
  BodyAppearance a;
  const cv::Vec3d shirt = hsv_to_rgb(draw(seed, Draw::kShirtHue), 0.30 + 0.45 * draw(seed, Draw::kShirtSaturation),
                                     0.45 + 0.40 * draw(seed, Draw::kShirtValue));
  a.shirt = make_material(shirt, 0.72, 0.85, {0.12, 6, 0.7}, {0.35, 2, 0.5});
  if (draw(seed, Draw::kShirtStripes) < 0.4) {
    a.shirt.stripe_period_m = 0.025 + 0.05 * draw(seed, Draw::kStripePeriod);
    a.shirt.stripe_contrast = 0.35;
    a.shirt.stripe_axis = 1;  // across the part's up (trunk) or along-limb axis
  }
  a.trousers =
      make_material(pick(kTrouserColours, draw(seed, Draw::kTrousers)), 0.75, 0.8, {0.10, 6, 0.7}, {0.3, 2, 0.5});
  a.skin = make_material(pick(kSkinTones, draw(seed, Draw::kSkin)), 0.92, 0.22, {0.04, 4, 0.6}, {0.12, 2, 0.5});
  a.hair = make_material(pick(kHairColours, draw(seed, Draw::kHair)), 0.8, 0.6, {0.03, 5, 0.65}, {0.1, 2, 0.5});
  a.shoes = make_material(pick(kShoeColours, draw(seed, Draw::kShoes)), 0.8, 0.5, {0.05, 5, 0.65}, {0.15, 2, 0.5});
  a.short_sleeves = draw(seed, Draw::kSleeves) < 0.35;
  a.key = static_cast<std::uint32_t>(hash_of(seed, static_cast<std::uint64_t>(Draw::kKey)));
  return a;
}

cv::Vec3d body_albedo(const BodyAppearance& a, const BodyPrimitive& primitive, const cv::Vec3d& local_m,
                      double footprint_m) {
  // Each part has its own noise key, so that left and right limbs differ.
  const std::uint32_t key = a.key + static_cast<std::uint32_t>(primitive.part) * 0x27d4eb2fu;
  switch (primitive.part) {
    case BodyPart::kHead: {
      // Hair over the top and back of the head; the boundary is softened by the footprint.
      const cv::Vec3d& semi = primitive.ellipsoid.semi;
      const double up = local_m[1], forward = local_m[2];
      const double top = smooth_edge(up - 0.3 * semi[1], footprint_m);
      const double back =
          smooth_edge(-forward - 0.1 * semi[2], footprint_m) * smooth_edge(up + 0.45 * semi[1], footprint_m);
      const double hair = std::max(top, back);
      const cv::Vec3d skin = material_albedo(a.skin, local_m, key, footprint_m);
      if (hair <= 0.0) return skin;
      return skin * (1.0 - hair) + material_albedo(a.hair, local_m, key ^ 0x68e31da4u, footprint_m) * hair;
    }
    case BodyPart::kNeck:
    case BodyPart::kHandLeft:
    case BodyPart::kHandRight:
      return material_albedo(a.skin, local_m, key, footprint_m);
    case BodyPart::kForearmLeft:
    case BodyPart::kForearmRight:
      return material_albedo(a.short_sleeves ? a.skin : a.shirt, local_m, key, footprint_m);
    case BodyPart::kShoulders:
    case BodyPart::kChest:
    case BodyPart::kAbdomen:
    case BodyPart::kUpperArmLeft:
    case BodyPart::kUpperArmRight:
      return material_albedo(a.shirt, local_m, key, footprint_m);
    case BodyPart::kFootLeft:
    case BodyPart::kFootRight:
      return material_albedo(a.shoes, local_m, key, footprint_m);
    default:
      return material_albedo(a.trousers, local_m, key, footprint_m);
  }
}

RoomAppearance room_appearance_from_seed(std::uint64_t seed) {
  RoomAppearance r;
  const double tone = draw(seed, Draw::kFloorTone);
  r.floor =
      make_material(cv::Vec3d(0.48 + 0.1 * tone, 0.40, 0.30 - 0.08 * tone), 0.7, 0.6, {0.6, 10, 0.72}, {2.0, 3, 0.5});
  const cv::Vec3d wall = hsv_to_rgb(draw(seed, Draw::kWallHue), 0.18, 0.62 + 0.2 * draw(seed, Draw::kWallValue));
  r.back_wall = make_material(wall, 0.85, 0.55, {0.9, 11, 0.75}, {3.0, 3, 0.5});
  r.side_wall = make_material(cv::Vec3d(0.66, 0.63, 0.58), 0.85, 0.5, {0.8, 11, 0.75}, {3.0, 3, 0.5});
  r.ceiling = make_material(cv::Vec3d(0.78, 0.78, 0.76), 0.9, 0.3, {1.0, 10, 0.7}, {3.0, 2, 0.5});
  r.prop = make_material(cv::Vec3d(0.62, 0.45, 0.28), 0.6, 0.8, {0.12, 7, 0.7}, {0.4, 2, 0.5});
  const auto picture = [seed](std::uint64_t index, double centre, double spread) {
    const double w = 0.6 + 0.8 * draw(seed, Draw::kPicture, index * 8 + 0);
    const double h = 0.45 + 0.55 * draw(seed, Draw::kPicture, index * 8 + 1);
    const double x = centre + spread * (draw(seed, Draw::kPicture, index * 8 + 2) - 0.5);
    const double bottom = 0.9 + 0.5 * draw(seed, Draw::kPicture, index * 8 + 3);
    const cv::Vec3d colour = hsv_to_rgb(draw(seed, Draw::kPicture, index * 8 + 4),
                                        0.35 + 0.5 * draw(seed, Draw::kPicture, index * 8 + 5), 0.7);
    WallPicture p;
    p.area = cv::Rect2d(x - 0.5 * w, bottom, w, h);
    p.material = make_material(colour, 0.35, 0.8, {0.15, 9, 0.72}, {0.5, 2, 0.5});
    return p;
  };
  r.back_pictures = {picture(0, -2.4, 0.6), picture(1, 0.0, 0.6), picture(2, 2.4, 0.6)};
  r.left_pictures = {picture(3, 6.5, 1.5)};
  r.right_pictures = {picture(4, 6.5, 1.5)};
  r.key = static_cast<std::uint32_t>(hash_of(seed, static_cast<std::uint64_t>(Draw::kKey), 1));
  return r;
}

}  // namespace smc::synth
