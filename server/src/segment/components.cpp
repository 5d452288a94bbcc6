#include "segment/components.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "segment/mask_stats.h"

namespace smc::segment {
namespace {

constexpr double kMinOverlapFraction = 0.02;  // of the motion pixels inside the region
constexpr int kMinOverlapPx = 3;
constexpr double kPartAreaFraction = 0.03;    // detached parts must have 3 % of the main component's area
constexpr double kPartMarginFraction = 0.05;  // and lie in its box grown by 5 % of its height
constexpr double kRememberedFraction = 0.5;   // or have half their box inside the remembered box, so grown

cv::Rect grown_by(const cv::Rect& r, double fraction_of_height) {
  const int margin = static_cast<int>(std::lround(fraction_of_height * r.height));
  return {r.x - margin, r.y - margin, r.width + 2 * margin, r.height + 2 * margin};
}

double distance_to_rect(const cv::Point2d& p, const cv::Rect& r) {
  const double dx = std::max({r.x - p.x, 0.0, p.x - (r.x + r.width - 1)});
  const double dy = std::max({r.y - p.y, 0.0, p.y - (r.y + r.height - 1)});
  return std::hypot(dx, dy);
}

}  // namespace

void ComponentSelector::gather(const cv::Mat& labels, const cv::Rect& box, const cv::Mat& motion, int count) {
  Component empty;
  empty.x0 = box.x + box.width;  // so that the first pixel sets the bounds
  empty.y0 = box.y + box.height;
  components_.assign(static_cast<std::size_t>(count), empty);
  const int width = box.width;
  for (int y = 0; y < box.height; ++y) {
    const int* l_row = labels.ptr<int>(y);
    const unsigned char* m_row = motion.empty() ? nullptr : motion.ptr<unsigned char>(box.y + y) + box.x;
    // Run by run: a row of a silhouette holds a few runs of one label.
    for (int x = 0; x < width;) {
      const int label = l_row[x];
      const int start = x;
      while (x < width && l_row[x] == label) ++x;
      if (label == 0) continue;
      Component& c = components_[static_cast<std::size_t>(label)];
      c.area += x - start;
      if (m_row != nullptr) {
        int overlap = 0;
        for (int i = start; i < x; ++i) overlap += m_row[i] != 0 ? 1 : 0;
        c.overlap += overlap;
      }
      c.x0 = std::min(c.x0, box.x + start);
      c.x1 = std::max(c.x1, box.x + x - 1);
      c.y0 = std::min(c.y0, box.y + y);
      c.y1 = box.y + y;
    }
  }
}

bool ComponentSelector::eligible(const Component& c, const cv::Rect& window, int min_area_px) const {
  if (c.area < min_area_px) return false;
  const bool all_sides = c.x0 <= window.x && c.y0 <= window.y && c.x1 >= window.x + window.width - 1 &&
                         c.y1 >= window.y + window.height - 1;
  return !all_sides;
}

int ComponentSelector::pick_primary(bool use_motion, const cv::Point2d& seed_px, const cv::Rect& window,
                                    int min_area_px) const {
  const int count = static_cast<int>(components_.size());
  int best = 0;
  if (use_motion) {
    int motion_total = 0;
    for (const Component& c : components_) motion_total += c.overlap;
    const int needed = std::max(kMinOverlapPx, static_cast<int>(kMinOverlapFraction * motion_total));
    for (int label = 1; label < count; ++label) {
      const Component& c = components_[static_cast<std::size_t>(label)];
      if (eligible(c, window, min_area_px) && c.overlap >= needed &&
          (best == 0 || c.area > components_[static_cast<std::size_t>(best)].area)) {
        best = label;
      }
    }
    return best;
  }
  double best_distance = 0;
  for (int label = 1; label < count; ++label) {
    const Component& c = components_[static_cast<std::size_t>(label)];
    if (!eligible(c, window, min_area_px)) continue;
    const double distance = distance_to_rect(seed_px, c.box());
    if (best == 0 || distance < best_distance ||
        (distance == best_distance && c.area > components_[static_cast<std::size_t>(best)].area)) {
      best = label;
      best_distance = distance;
    }
  }
  return best;
}

int ComponentSelector::select(const cv::Mat& region, const cv::Rect& roi, const cv::Rect& window, const cv::Mat& motion,
                              const cv::Point2d& seed_px, const cv::Rect& remembered_box, double remembered_area_px,
                              int min_area_px, cv::Mat& person_mask, cv::Rect& kept_box) {
  kept_box = cv::Rect();
  if (roi.empty()) return 0;
  const cv::Rect box = mask_stats(region, roi).bbox;
  if (box.empty()) return 0;
  // Labels go into an image-size buffer through a ROI header of the right size, so nothing is reallocated.
  if (labels_.size() != region.size()) labels_.create(region.size(), CV_32SC1);
  cv::Mat labels = labels_(box);
  const int count = cv::connectedComponents(region(box), labels, 8, CV_32S, cv::CCL_WU);
  if (count <= 1) return 0;
  gather(labels, box, motion, count);

  const int primary = pick_primary(!motion.empty(), seed_px, window, min_area_px);
  if (primary == 0) return 0;
  const Component& main = components_[static_cast<std::size_t>(primary)];
  keep_.assign(static_cast<std::size_t>(count), 0);
  keep_[static_cast<std::size_t>(primary)] = 1;
  const cv::Rect main_box = main.box();
  const cv::Rect grown = grown_by(main_box, kPartMarginFraction);
  const cv::Rect remembered = remembered_box.empty() ? cv::Rect() : grown_by(remembered_box, kPartMarginFraction);
  int area = main.area;
  kept_box = main_box;
  // Parts are measured against the whole person: the main component may be just the arm that moved.
  const double person_area = std::max<double>(main.area, remembered_box.empty() ? 0.0 : remembered_area_px);
  for (int label = 1; label < count; ++label) {
    const Component& part = components_[static_cast<std::size_t>(label)];
    if (label == primary || part.area < kPartAreaFraction * person_area) continue;
    const cv::Rect part_box = part.box();
    const bool in_main_box = (part_box & grown) == part_box;
    const bool in_remembered_box = (part_box & remembered).area() >= kRememberedFraction * part_box.area();
    if ((in_main_box || in_remembered_box) && eligible(part, window, 1)) {
      keep_[static_cast<std::size_t>(label)] = 1;
      area += part.area;
      kept_box |= part.box();
    }
  }

  const unsigned char* keep = keep_.data();
  for (int y = kept_box.y; y < kept_box.y + kept_box.height; ++y) {
    const int* l_row = labels.ptr<int>(y - box.y) + (kept_box.x - box.x);
    unsigned char* out = person_mask.ptr<unsigned char>(y) + kept_box.x;
    const int width = kept_box.width;
    for (int x = 0; x < width; ++x) {
      if (keep[l_row[x]] != 0) out[x] = 255;
    }
  }
  return area;
}

}  // namespace smc::segment
