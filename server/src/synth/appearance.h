// Surface appearance of the synthetic scene (DESIGN section 6, synth/): procedural materials (multi-octave
// value noise, optional stripes) for the person's clothing (shirt, trousers, shoes), skin and hair, and for
// the room (floor tiles, painted walls with pictures, ceiling) and the clutter prop. Colours and patterns
// come from the seed. Every pattern is band-limited by the pixel footprint (octaves and stripes finer than a
// pixel at that distance fade out, lines are box-filtered), so nothing aliases at any image size. Textures
// are evaluated in each body part's own frame, so they move with the body and give stereo matching dense,
// consistent texture. Lambertian shading with one directional light plus ambient (optionally casting the
// person's shadow on the floor, see Renderer). Thread-safety: immutable
// values and stateless functions.
#pragma once

#include <opencv2/core.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "synth/body_model.h"
#include "synth/noise.h"

namespace smc::synth {

// Colours are linear RGB albedos in [0, 1].
struct Material {
  cv::Vec3d base_rgb{0.5, 0.5, 0.5};
  cv::Vec3d accent_rgb{0.5, 0.5, 0.5};  // a second colour mixed in by low-frequency noise
  double contrast = 0.3;                // brightness modulation by the fine noise
  FbmSpec fine{0.1, 5, 0.6};
  FbmSpec coarse{0.4, 3, 0.5};
  double stripe_period_m = 0.0;  // 0: no stripes
  double stripe_contrast = 0.0;
  int stripe_axis = 1;  // local coordinate the stripes run across
};

cv::Vec3d material_albedo(const Material& material, const cv::Vec3d& local_m, std::uint32_t key, double footprint_m);

struct BodyAppearance {
  Material shirt, trousers, skin, hair, shoes;
  bool short_sleeves = false;
  std::uint32_t key = 0;
};

BodyAppearance body_appearance_from_seed(std::uint64_t seed);

// Albedo of a body part at a point given in the part's texture frame.
cv::Vec3d body_albedo(const BodyAppearance& appearance, const BodyPrimitive& primitive, const cv::Vec3d& local_m,
                      double footprint_m);

// An axis-aligned picture on a wall, in the wall's plane coordinates (metres).
struct WallPicture {
  cv::Rect2d area;
  Material material;
};

struct RoomAppearance {
  Material floor, back_wall, side_wall, ceiling, prop;
  double tile_m = 0.5, grout_m = 0.006, grout_darkening = 0.45;
  double skirting_m = 0.10;  // darker board along the bottom of the walls
  std::vector<WallPicture> back_pictures, left_pictures, right_pictures;
  std::uint32_t key = 0;
};

RoomAppearance room_appearance_from_seed(std::uint64_t seed);

struct Lighting {
  cv::Vec3d to_light = normalized(cv::Vec3d(-0.35, -1.0, -0.55));  // from above, front left
  double ambient = 0.42;
  double diffuse = 0.68;
  // With floor_shadows the person blocks the directional light from the floor (the shadow scenario): the
  // light is a disc of this angular radius, so the shadow is sharp where the feet touch the floor and its
  // penumbra widens with the height of what casts it.
  bool floor_shadows = false;
  double light_radius_rad = 0.0;

  cv::Vec3d shade(const cv::Vec3d& albedo, const cv::Vec3d& normal) const {
    const double lambert = std::max(0.0, normal.dot(to_light));
    return albedo * (ambient + diffuse * lambert);
  }
};

}  // namespace smc::synth
