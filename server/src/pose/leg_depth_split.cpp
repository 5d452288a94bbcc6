#include "pose/leg_depth_split.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/check.h"
#include "stereo/matcher.h"

namespace smc::pose {
namespace {

constexpr double kBandRatio = 0.25;  // body heights above the lowest row: shins and feet, below the hands
constexpr std::uint8_t kFarLeg = 1, kNearLeg = 2;

struct Classes {
  short threshold16 = 0;  // disparities above it are the near leg's
  double far_mean16 = 0, near_mean16 = 0;
  double smaller_share = 0;
};

// Otsu's split of the band's disparities. They span a few pixels of disparity in 1/16 px: offset to the smallest,
// they fit the 8-bit histogram cv::threshold reads.
std::optional<Classes> otsu_classes(const std::vector<short>& values16) {
  const auto [lowest, highest] = std::minmax_element(values16.begin(), values16.end());
  if (*highest - *lowest < 2 || *highest - *lowest > 255) return std::nullopt;
  cv::Mat levels(1, static_cast<int>(values16.size()), CV_8UC1);
  for (std::size_t i = 0; i < values16.size(); ++i) {
    levels.at<std::uint8_t>(static_cast<int>(i)) = static_cast<std::uint8_t>(values16[i] - *lowest);
  }
  cv::Mat unused;
  const double level = cv::threshold(levels, unused, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  Classes c;
  c.threshold16 = static_cast<short>(*lowest + static_cast<int>(level));
  double far_sum = 0, near_sum = 0;
  int far_count = 0;
  for (const short v : values16) {
    if (v > c.threshold16) {
      near_sum += v;
    } else {
      far_sum += v;
      ++far_count;
    }
  }
  const int near_count = static_cast<int>(values16.size()) - far_count;
  if (far_count == 0 || near_count == 0) return std::nullopt;
  c.far_mean16 = far_sum / far_count;
  c.near_mean16 = near_sum / near_count;
  c.smaller_share = static_cast<double>(std::min(far_count, near_count)) / static_cast<double>(values16.size());
  return c;
}

struct Leg {
  cv::Point foot;  // band coordinates
  double disparity_px = 0;
};

// The largest 8-connected region of labels equal to cls: the middle of its lowest row, its disparity.
std::optional<Leg> largest_region(const cv::Mat& labels, const cv::Mat& disparity16, std::uint8_t cls) {
  cv::Mat components, stats, centroids;
  const int count = cv::connectedComponentsWithStats(labels == cls, components, stats, centroids, 8, CV_32S);
  int best = 0;
  for (int i = 1; i < count; ++i) {
    if (best == 0 || stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = i;
  }
  if (best == 0) return std::nullopt;
  std::vector<short> values16;
  for (int y = 0; y < components.rows; ++y) {
    const int* component = components.ptr<int>(y);
    const short* d = disparity16.ptr<short>(y);
    for (int x = 0; x < components.cols; ++x) {
      if (component[x] == best) values16.push_back(d[x]);
    }
  }
  const int lowest = stats.at<int>(best, cv::CC_STAT_TOP) + stats.at<int>(best, cv::CC_STAT_HEIGHT) - 1;
  const int* component = components.ptr<int>(lowest);
  int sum_x = 0, n = 0;
  for (int x = 0; x < components.cols; ++x) {
    if (component[x] != best) continue;
    sum_x += x;
    ++n;
  }
  return Leg{cv::Point(sum_x / n, lowest), stereo::interquartile_mean_px(values16)};
}

}  // namespace

std::optional<LegDepthClasses> leg_depth_classes(const cv::Mat& mask, const cv::Rect& bbox,
                                                 const stereo::DepthLookup& depth, int first_row, double height_px,
                                                 const LegDepthOptions& options) {
  const cv::Mat& disparity16 = depth.disparity16();
  if (mask.empty() || disparity16.empty()) return std::nullopt;
  SMC_CHECK(mask.type() == CV_8UC1 && disparity16.type() == CV_16SC1 && mask.size() == disparity16.size(),
            "CV_8U mask and CV_16S disparity of one size expected");
  const cv::Rect inside = bbox & cv::Rect(0, 0, mask.cols, mask.rows);
  if (inside.empty()) return std::nullopt;
  const int bottom = inside.y + inside.height - 1;
  const int top = std::max({first_row, inside.y, bottom - static_cast<int>(std::lround(kBandRatio * height_px))});
  if (top > bottom) return std::nullopt;
  const cv::Rect band(inside.x, top, inside.width, bottom - top + 1);
  const cv::Mat band_mask = mask(band), band_disparity16 = disparity16(band);
  // Every pixel of the band with a disparity is labelled far first, and those above the threshold near once it is
  // known.
  cv::Mat labels = cv::Mat::zeros(band.size(), CV_8UC1);
  std::vector<short> values16;
  for (int y = 0; y < band.height; ++y) {
    const std::uint8_t* m = band_mask.ptr<std::uint8_t>(y);
    const short* d = band_disparity16.ptr<short>(y);
    std::uint8_t* label = labels.ptr<std::uint8_t>(y);
    for (int x = 0; x < band.width; ++x) {
      if (m[x] == 0 || !depth.valid(d[x])) continue;
      label[x] = kFarLeg;
      values16.push_back(d[x]);
    }
  }
  if (static_cast<int>(values16.size()) < options.min_samples) return std::nullopt;
  const std::optional<Classes> classes = otsu_classes(values16);
  if (!classes || classes->smaller_share < options.min_share ||
      classes->near_mean16 - classes->far_mean16 < options.min_separation_px * stereo::kDisparityScale) {
    return std::nullopt;
  }
  labels.setTo(kNearLeg, (band_disparity16 > classes->threshold16) & (labels == kFarLeg));
  const std::optional<Leg> far = largest_region(labels, band_disparity16, kFarLeg);
  const std::optional<Leg> near = largest_region(labels, band_disparity16, kNearLeg);
  if (!far || !near) return std::nullopt;
  return LegDepthClasses{far->disparity_px, near->disparity_px, far->foot + band.tl(), near->foot + band.tl()};
}

std::array<double, 2> depth_ordered_disparities(const LegDepthClasses& classes,
                                                const std::array<cv::Point2d, 2>& feet) {
  const auto nearer_far_leg = [&classes](const cv::Point2d& foot) {
    return std::abs(foot.x - classes.far_foot.x) - std::abs(foot.x - classes.near_foot.x);
  };
  const bool first_is_far = nearer_far_leg(feet[0]) <= nearer_far_leg(feet[1]);
  return first_is_far ? std::array<double, 2>{classes.far_disparity_px, classes.near_disparity_px}
                      : std::array<double, 2>{classes.near_disparity_px, classes.far_disparity_px};
}

std::optional<std::size_t> point_on_the_far_foots_place(const LegDepthClasses& classes,
                                                        const std::array<cv::Point2d, 2>& feet, double height_px) {
  if (cv::norm(feet[0] - feet[1]) >= kOneFootPointsRatio * height_px) return std::nullopt;
  const cv::Point2d far_foot(classes.far_foot), near_foot(classes.near_foot);
  if (std::min(cv::norm(feet[0] - far_foot), cv::norm(feet[1] - far_foot)) < kOtherFootRatio * height_px) {
    return std::nullopt;
  }
  return cv::norm(feet[0] - near_foot) > cv::norm(feet[1] - near_foot) ? 0 : 1;
}

}  // namespace smc::pose
