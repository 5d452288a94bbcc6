#include "segment/floor_plane.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "stereo/matcher.h"

namespace smc::segment {
namespace {

constexpr double kLowerPartFraction = 0.45;  // sample the bottom 45 % of the rows, where the floor is
constexpr int kSampleStridePx = 4;
constexpr std::size_t kMaxSamples = 600;
constexpr std::size_t kMinSamples = 40;
constexpr int kIterations = 64;
// Disparity tolerances at kReferenceWidthPx, scaled with the image width (disparity_tolerance_scale): the
// disparities, and the SAD scatter of the floor's, grow with the focal length, i.e. with the image size.
constexpr double kReferenceWidthPx = 320.0;
constexpr double kInlierPx = 0.5;        // SAD disparities on a slanted floor scatter by a few tenths of a pixel
constexpr double kRefineInlierPx = 0.2;  // the least-squares passes tighten the band against biased neighbours
constexpr double kNoiseWindowPx = 2.0;   // residuals beyond this are other surfaces, not floor noise
constexpr double kMadToSigma = 1.4826;
constexpr double kMinInlierRatio = 0.35;
constexpr double kMinSlope = 0.005;  // d grows downward on a floor below the camera (b > 0); walls have b ~ 0
// A surface facing the camera that holds this share of the samples within the inlier band of one disparity is not
// the floor, whose disparity grows down the rows by b = baseline / camera height px a row: the band spans
// 2 * kInlierPx / b rows, a tenth of the lower part with the synthetic rig (0.12 m, 1.2 m high); a floor reaches this
// share only from 32 baselines up in a 4:3 image, 24 in a 16:9 one (the band scales with the width, the lower part
// with the height), and then only that slice of it is dropped, the rest still fitted. It is a wall close behind the
// person (report 5.1), which fills the lower part above the floor: a plane through the wall and the floor's far end
// held more inliers than the floor itself, and removed the person's legs as floor (near-wall's fit put the
// camera 2.9-4.1 m high instead of 1.2). Its samples are dropped before the fit, and with them every sample of the
// rows it fills (frontal_rows).
constexpr double kFrontalSurfaceShare = 0.3;
constexpr double kMinCameraHeightM = 0.2, kMaxCameraHeightM = 10.0;
// Weight of a new fit against the model: the camera does not move, and one fit's floor scatters by 0.06-0.15
// px at the image's centre bottom from refit to refit (its standard deviation on four synthetic recordings), so
// the first fits are averaged (1/n) down to this weight. 0.5 had let each fit move the floor removal's edge.
constexpr double kSmoothing = 0.2;
constexpr std::uint64_t kRansacSeed = 0x5eed5eedULL;

// Plane d = a u + b v + c through three samples; false when they are (nearly) collinear in (u, v).
bool plane_through(const cv::Point3f& p, const cv::Point3f& q, const cv::Point3f& r, cv::Vec3d& plane) {
  const cv::Vec3d e1(q.x - p.x, q.y - p.y, q.z - p.z), e2(r.x - p.x, r.y - p.y, r.z - p.z);
  const cv::Vec3d n = e1.cross(e2);
  if (std::abs(n[2]) < 1.0) return false;  // |n_d| is twice the (u, v) triangle area: need >= 0.5 px^2
  const double a = -n[0] / n[2], b = -n[1] / n[2];
  plane = {a, b, p.z - a * p.x - b * p.y};
  return true;
}

double residual(const cv::Vec3d& plane, const cv::Point3f& s) {
  return std::abs(plane[0] * s.x + plane[1] * s.y + plane[2] - s.z);
}

// The rows (v, ascending) whose median disparity lies within half_band_px of centre_px: the rows a surface facing
// the camera at that disparity fills. by_row: scratch for the samples sorted by row.
std::vector<float> frontal_rows(const std::vector<cv::Point3f>& samples, float centre_px, double half_band_px,
                                std::vector<cv::Point3f>& by_row) {
  by_row = samples;
  std::sort(by_row.begin(), by_row.end(),
            [](const cv::Point3f& p, const cv::Point3f& q) { return p.y < q.y || (p.y == q.y && p.z < q.z); });
  std::vector<float> rows;
  for (auto first = by_row.begin(); first != by_row.end();) {
    const float row = first->y;
    const auto last = std::find_if(first, by_row.end(), [row](const cv::Point3f& s) { return s.y != row; });
    const float median_px = (first + (last - first) / 2)->z;
    if (std::abs(median_px - centre_px) <= half_band_px) rows.push_back(row);
    first = last;
  }
  return rows;
}

// Drops the samples of a surface facing the camera (kFrontalSurfaceShare of them within half_band_px of one
// disparity), if there is one: those within the band, and every sample of the rows the surface fills, since SAD
// scatters a wall's disparities beyond the band (28 % of them on near-wall-203's first frame, most of those below
// it). Left in, they tilted the fit: near-wall's refits put the camera 1.26-1.68 m high, against 1.20-1.35 on three
// recordings of other scenarios (the rig's is 1.2); without them 1.04-1.51 on the first fit, 1.16-1.41 after it.
// sorted, by_row: scratch.
void drop_frontal_surface(std::vector<cv::Point3f>& samples, double half_band_px, std::vector<float>& sorted,
                          std::vector<cv::Point3f>& by_row) {
  sorted.clear();
  for (const cv::Point3f& s : samples) sorted.push_back(s.z);
  std::sort(sorted.begin(), sorted.end());
  // The most populated window of width 2 * half_band_px over the sorted disparities (two pointers).
  std::size_t most = 0, first = 0;
  float centre_px = 0.0F;
  for (std::size_t last = 0; last < sorted.size(); ++last) {
    while (sorted[first] < sorted[last] - 2.0 * half_band_px) ++first;
    if (last + 1 - first > most) {
      most = last + 1 - first;
      centre_px = 0.5F * (sorted[first] + sorted[last]);
    }
  }
  if (static_cast<double>(most) < kFrontalSurfaceShare * static_cast<double>(samples.size())) return;
  const std::vector<float> rows = frontal_rows(samples, centre_px, half_band_px, by_row);
  std::erase_if(samples, [&](const cv::Point3f& s) {
    return std::abs(s.z - centre_px) <= half_band_px || std::binary_search(rows.begin(), rows.end(), s.y);
  });
}

// Least squares d = a u + b v + c over the samples within inlier_px of `plane`.
bool refine(const std::vector<cv::Point3f>& samples, double inlier_px, cv::Vec3d& plane) {
  cv::Matx33d ata = cv::Matx33d::zeros();
  cv::Vec3d atb(0, 0, 0);
  for (const cv::Point3f& s : samples) {
    if (residual(plane, s) > inlier_px) continue;
    const cv::Vec3d row(s.x, s.y, 1.0);
    ata += row * row.t();
    atb += row * static_cast<double>(s.z);
  }
  cv::Vec3d solved;
  if (!cv::solve(ata, atb, solved, cv::DECOMP_CHOLESKY)) return false;
  plane = solved;
  return true;
}

}  // namespace

double FloorPlane::disparity_tolerance_scale(cv::Size image) {
  // Never below 1: smaller images keep the tolerances tuned at the reference width.
  return std::max(1.0, image.width / kReferenceWidthPx);
}

cv::Rect FloorPlane::sample_region(cv::Size image) {
  const int first_row = static_cast<int>(image.height * (1.0 - kLowerPartFraction));
  return {0, first_row, image.width, image.height - first_row};
}

void FloorPlane::reset() {
  valid_ = false;
  frames_since_fit_ = 0;
  fits_ = 0;
}

int FloorPlane::sample_bands(cv::Size image, int refresh_frames) {
  return image.width >= kBandMinWidthPx ? std::clamp(refresh_frames, 1, kBands) : 1;
}

cv::Rect FloorPlane::sample_band(cv::Size image, int band, int bands) {
  const cv::Rect lower = sample_region(image);
  const int top = lower.y + lower.height * band / bands, bottom = lower.y + lower.height * (band + 1) / bands;
  return {0, top, image.width, bottom - top};
}

int FloorPlane::band_at(int frames_since_fit, int bands, int refresh_frames) {
  const int band = frames_since_fit - (refresh_frames - bands + 1);
  return band >= 0 && band < bands ? band : -1;
}

cv::Rect FloorPlane::due_region(int refresh_frames, cv::Size image) const {
  if (!valid_) return sample_region(image);
  const int bands = sample_bands(image, refresh_frames);
  const int band = band_at(frames_since_fit_ + 1, bands, refresh_frames);
  return band < 0 ? cv::Rect() : sample_band(image, band, bands);
}

bool FloorPlane::update(const cv::Mat& disparity16, const stereo::RectifiedGeometry& geometry, const cv::Rect& exclude,
                        int refresh_frames) {
  ++frames_since_fit_;
  if (!valid_) {
    samples_.clear();
    collect_samples(disparity16, sample_region(disparity16.size()), exclude);
  } else {
    const int bands = sample_bands(disparity16.size(), refresh_frames);
    const int band = band_at(frames_since_fit_, bands, refresh_frames);
    if (band < 0) return true;
    if (band == 0) samples_.clear();
    collect_samples(disparity16, sample_band(disparity16.size(), band, bands), exclude);
    if (band + 1 < bands) return true;
  }
  frames_since_fit_ = 0;
  cv::Vec3d plane;
  double noise_px = 0;
  if (!fit(disparity16, plane, noise_px)) return valid_;  // keep the previous model, if any
  if (valid_) {
    const double w = std::max(kSmoothing, 1.0 / (fits_ + 1));
    plane = (1.0 - w) * cv::Vec3d(a_, b_, c_) + w * plane;
    noise_px = (1.0 - w) * noise_px_ + w * noise_px;
  }
  ++fits_;
  set_plane(plane, noise_px, geometry);
  return valid_;
}

void FloorPlane::set_plane(const cv::Vec3d& plane, double noise_px, const stereo::RectifiedGeometry& g) {
  const double f = g.focal_px;
  const double nz = plane[0] * g.cx + plane[1] * g.cy + plane[2];
  const double norm = std::sqrt(plane[0] * plane[0] * f * f + plane[1] * plane[1] * f * f + nz * nz);
  const double scale = norm > 0 ? f * g.baseline_m / norm : 0.0;
  if (scale < kMinCameraHeightM || scale > kMaxCameraHeightM) return;
  a_ = plane[0];
  b_ = plane[1];
  c_ = plane[2];
  camera_height_m_ = scale;
  noise_px_ = noise_px;
  valid_ = true;
}

void FloorPlane::collect_samples(const cv::Mat& disparity16, const cv::Rect& rows, const cv::Rect& exclude) {
  const int first_row = sample_region(disparity16.size()).y;
  const int start =
      first_row + (std::max(rows.y - first_row, 0) + kSampleStridePx - 1) / kSampleStridePx * kSampleStridePx;
  for (int v = start; v < rows.y + rows.height; v += kSampleStridePx) {
    const short* row = disparity16.ptr<short>(v);
    for (int u = kSampleStridePx / 2; u < disparity16.cols; u += kSampleStridePx) {
      if (row[u] <= 0 || exclude.contains(cv::Point(u, v))) continue;
      samples_.emplace_back(static_cast<float>(u), static_cast<float>(v),
                            static_cast<float>(row[u]) / static_cast<float>(stereo::kDisparityScale));
    }
  }
}

bool FloorPlane::fit(const cv::Mat& disparity16, cv::Vec3d& plane, double& noise_px) {
  if (samples_.size() < kMinSamples) return false;
  const double tolerance_scale = disparity_tolerance_scale(disparity16.size());
  const double inlier_px = kInlierPx * tolerance_scale;
  if (samples_.size() > kMaxSamples) {
    // Keep an evenly spread subset: every k-th sample.
    const std::size_t step = (samples_.size() + kMaxSamples - 1) / kMaxSamples;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < samples_.size(); i += step) samples_[kept++] = samples_[i];
    samples_.resize(kept);
  }

  drop_frontal_surface(samples_, inlier_px, residuals_, by_row_);
  if (samples_.size() < kMinSamples) return false;
  cv::RNG rng(kRansacSeed);  // fixed seed: the same frame always gives the same plane
  const int n = static_cast<int>(samples_.size());
  std::size_t best_inliers = 0;
  cv::Vec3d best;
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    cv::Vec3d candidate;
    if (!plane_through(samples_[rng.uniform(0, n)], samples_[rng.uniform(0, n)], samples_[rng.uniform(0, n)],
                       candidate)) {
      continue;
    }
    if (candidate[1] < kMinSlope) continue;  // not floor-like: do not let a wall or the person win
    std::size_t inliers = 0;
    for (const cv::Point3f& s : samples_) inliers += residual(candidate, s) <= inlier_px ? 1 : 0;
    if (inliers > best_inliers) {
      best_inliers = inliers;
      best = candidate;
    }
  }
  if (static_cast<double>(best_inliers) < kMinInlierRatio * n) return false;
  // Two passes: the RANSAC band first, then a tighter one around the refined plane (pixels of a wall or of the
  // person's feet next to the floor lie in the loose band and would tilt the fit).
  if (!refine(samples_, inlier_px, best) || !refine(samples_, kRefineInlierPx * tolerance_scale, best) ||
      best[1] < kMinSlope) {
    return false;
  }
  plane = best;
  // Noise: the median absolute residual of the samples near the plane, as a standard deviation; twice, the
  // second time without the residuals beyond 3 sigma (a wall or the feet next to the floor).
  double window_px = kNoiseWindowPx * tolerance_scale;
  for (int pass = 0; pass < 2; ++pass) {
    residuals_.clear();
    for (const cv::Point3f& sample : samples_) {
      const double r = residual(plane, sample);
      if (r < window_px) residuals_.push_back(static_cast<float>(r));
    }
    if (residuals_.empty()) break;
    const auto middle = residuals_.begin() + static_cast<std::ptrdiff_t>(residuals_.size() / 2);
    std::nth_element(residuals_.begin(), middle, residuals_.end());
    noise_px = kMadToSigma * *middle;
    window_px = std::max(3.0 * noise_px, 1.0 / stereo::kDisparityScale);
  }
  return true;
}

}  // namespace smc::segment
