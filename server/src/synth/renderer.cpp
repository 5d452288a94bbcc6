#include "synth/renderer.h"

#include <algorithm>

#include "core/check.h"

namespace smc::synth {
namespace {

// Width of a pixel's footprint on a surface: distance over focal length, stretched at grazing angles.
double footprint_m(double t, double focal_px, const cv::Vec3d& normal, const cv::Vec3d& direction) {
  return t / focal_px / std::max(std::abs(normal.dot(direction)), 0.2);
}

constexpr int kShadowRays = 16;
constexpr double kGoldenAngleRad = 2.39996322972865332;

// kShadowRays unit directions spread evenly over the disc of angular radius radius_rad around to_light
// (a golden-angle spiral: deterministic and without clumps).
std::vector<cv::Vec3d> light_disc_rays(const cv::Vec3d& to_light, double radius_rad) {
  const cv::Vec3d helper = std::abs(to_light[0]) < 0.9 ? cv::Vec3d(1, 0, 0) : cv::Vec3d(0, 1, 0);
  const cv::Vec3d t1 = normalized(to_light.cross(helper));
  const cv::Vec3d t2 = to_light.cross(t1);
  const double spread = std::tan(radius_rad);
  std::vector<cv::Vec3d> rays;
  for (int i = 0; i < kShadowRays; ++i) {
    const double r = spread * std::sqrt((i + 0.5) / kShadowRays);
    const double a = kGoldenAngleRad * i;
    rays.push_back(normalized(to_light + t1 * (r * std::cos(a)) + t2 * (r * std::sin(a))));
  }
  return rays;
}

inline cv::Vec3d to_vec3d(const cv::Vec3f& v) { return {v[0], v[1], v[2]}; }
inline cv::Vec3f to_vec3f(const cv::Vec3d& v) {
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

}  // namespace

Renderer::Renderer(const StereoRig& rig, const Room& room, RoomAppearance room_appearance,
                   BodyAppearance body_appearance, Lighting lighting)
    : room_(room),
      room_appearance_(std::move(room_appearance)),
      body_appearance_(std::move(body_appearance)),
      lighting_(std::move(lighting)) {
  if (lighting_.floor_shadows) {
    shadow_rays_ = light_disc_rays(normalized(lighting_.to_light), lighting_.light_radius_rad);
    const double lit =
        lighting_.ambient + lighting_.diffuse * std::max(0.0, cv::Vec3d(0, -1, 0).dot(lighting_.to_light));
    shadow_keep_ = lit > 0.0 ? lighting_.ambient / lit : 1.0;
  }
  eyes_[0].camera = rig.left;
  eyes_[1].camera = rig.right;
  for (Eye& eye : eyes_) {
    eye.rays = make_ray_map(eye.camera, rig.image_size);
    render_background(eye);
  }
}

void Renderer::render_background(Eye& eye) const {
  eye.background.create(eye.rays.size(), CV_32FC3);
  eye.background_t.create(eye.rays.size(), CV_32F);
  eye.on_floor.create(eye.rays.size(), CV_8U);
  cv::parallel_for_(cv::Range(0, eye.rays.rows), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v) {
      const auto* rays = eye.rays.ptr<cv::Vec3f>(v);
      auto* radiance = eye.background.ptr<cv::Vec3f>(v);
      auto* depth = eye.background_t.ptr<float>(v);
      auto* on_floor = eye.on_floor.ptr<std::uint8_t>(v);
      for (int u = 0; u < eye.rays.cols; ++u) {
        const Ray ray{eye.camera.centre_world, to_vec3d(rays[u])};
        const RoomHit hit = intersect_room(room_, ray);
        const double footprint = footprint_m(hit.t, eye.camera.focal_px, hit.normal, ray.direction);
        const cv::Vec3d albedo = room_albedo(room_appearance_, hit, footprint);
        radiance[u] = to_vec3f(lighting_.shade(albedo, hit.normal));
        depth[u] = static_cast<float>(hit.t);
        on_floor[u] = hit.surface == Surface::kFloor ? 1 : 0;
      }
    }
  });
}

SurfaceHit Renderer::first_hit(const Ray& ray, const PosedBody& body, const SceneState& scene, double t_max) const {
  SurfaceHit best;
  best.t = t_max;
  if (scene.prop && intersect_sphere(ray, bounding_sphere(*scene.prop)) < best.t) {
    const double t = intersect_box(ray, *scene.prop);
    if (t < best.t) best = {t, kPropLabel, -1};
  }
  if (intersect_sphere(ray, body.bound) < best.t) {
    for (std::size_t i = 0; i < body.primitives.size(); ++i) {
      const BodyPrimitive& p = body.primitives[i];
      if (intersect_sphere(ray, p.bound) >= best.t) continue;
      const double t = p.is_capsule ? intersect_capsule(ray, p.capsule) : intersect_ellipsoid(ray, p.ellipsoid);
      if (t < best.t) best = {t, static_cast<std::uint8_t>(p.part), static_cast<int>(i)};
    }
  }
  if (best.label == 0) best.t = kNoHit;
  return best;
}

double Renderer::shadow_fraction(const cv::Vec3d& floor_point, const PosedBody& body) const {
  if (shadow_rays_.empty()) return 0.0;
  // Cull with the body's bounding sphere, widened by the light's disc at the sphere's distance.
  const cv::Vec3d& to_light = shadow_rays_.front();
  const cv::Vec3d w = body.bound.centre - floor_point;
  const double along = w.dot(to_light);
  if (along < -body.bound.radius) return 0.0;
  const double reach = body.bound.radius + std::max(0.0, along) * 2.0 * std::tan(lighting_.light_radius_rad);
  if (w.dot(w) - along * along > reach * reach) return 0.0;
  const SceneState no_props;
  int blocked = 0;
  for (const cv::Vec3d& direction : shadow_rays_) {
    if (first_hit({floor_point, direction}, body, no_props).label != 0) ++blocked;
  }
  return static_cast<double>(blocked) / static_cast<double>(shadow_rays_.size());
}

cv::Vec3d Renderer::shade_body(const Ray& ray, const SurfaceHit& hit, const PosedBody& body, double focal_px) const {
  const BodyPrimitive& p = body.primitives[static_cast<std::size_t>(hit.primitive)];
  const cv::Vec3d point = ray.origin + ray.direction * hit.t;
  const cv::Vec3d normal = p.is_capsule ? capsule_normal(p.capsule, point) : ellipsoid_normal(p.ellipsoid, point);
  const double footprint = footprint_m(hit.t, focal_px, normal, ray.direction);
  const cv::Vec3d albedo = body_albedo(body_appearance_, p, p.texture_frame.to_local(point), footprint);
  return lighting_.shade(albedo, normal);
}

cv::Vec3d Renderer::shade_prop(const Ray& ray, double t, const Box& prop, double focal_px) const {
  const cv::Vec3d point = ray.origin + ray.direction * t;
  const cv::Vec3d normal = box_normal(prop, point);
  const double footprint = footprint_m(t, focal_px, normal, ray.direction);
  const cv::Vec3d local = prop.axes.t() * (point - prop.centre);
  return lighting_.shade(material_albedo(room_appearance_.prop, local, room_appearance_.key ^ 0xb5297a4du, footprint),
                         normal);
}

void Renderer::render(int camera, const PosedBody& body, const SceneState& scene, cv::Mat& radiance,
                      cv::Mat& labels) const {
  SMC_CHECK(camera == 0 || camera == 1, camera);
  const Eye& eye = eyes_[static_cast<std::size_t>(camera)];
  radiance.create(eye.rays.size(), CV_32FC3);
  labels.create(eye.rays.size(), CV_8U);
  const auto gain = static_cast<float>(scene.light_gain);
  cv::parallel_for_(cv::Range(0, eye.rays.rows), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v) {
      const auto* rays = eye.rays.ptr<cv::Vec3f>(v);
      const auto* background = eye.background.ptr<cv::Vec3f>(v);
      const auto* background_t = eye.background_t.ptr<float>(v);
      auto* out = radiance.ptr<cv::Vec3f>(v);
      auto* label = labels.ptr<std::uint8_t>(v);
      const auto* on_floor = eye.on_floor.ptr<std::uint8_t>(v);
      for (int u = 0; u < eye.rays.cols; ++u) {
        const Ray ray{eye.camera.centre_world, to_vec3d(rays[u])};
        const SurfaceHit hit = first_hit(ray, body, scene, background_t[u]);
        label[u] = hit.label;
        if (hit.label == 0) {
          const double shadow =
              on_floor[u] != 0 ? shadow_fraction(ray.origin + ray.direction * background_t[u], body) : 0.0;
          out[u] = background[u] * (gain * static_cast<float>(1.0 - shadow * (1.0 - shadow_keep_)));
        } else if (hit.label == kPropLabel) {
          out[u] = to_vec3f(shade_prop(ray, hit.t, *scene.prop, eye.camera.focal_px)) * gain;
        } else {
          out[u] = to_vec3f(shade_body(ray, hit, body, eye.camera.focal_px)) * gain;
        }
      }
    }
  });
}

}  // namespace smc::synth
