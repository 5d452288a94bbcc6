#include "pose/joint_finders.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "pose/moments.h"

namespace smc::pose {
namespace {

constexpr double kStepPx = 0.5;
// Two eq. 3.8/3.9 tips closer than this (body heights: a foot's length, about 0.15, plus the fattening of the
// mask) may both lie on one foot.
constexpr double kOneFootSpanRatio = 0.2;
// A pixel this much (body heights) farther from the planted tip than the other tip is beyond the planted foot:
// it is the other foot.
constexpr double kBeyondFootRatio = 0.12;
// The feet's band: the rows this far (body heights) above the lowest foot row. A lifted foot swings about 0.1
// above the floor (plus a few rows where it is farther from the camera); the knees lie above, at about 0.28.
constexpr double kFeetBandRatio = 0.12;
// frontal_leg_tips: the gap between the legs is looked for this far above the feet (below the hands), in at
// least this many rows.
constexpr double kLegGapBandRatio = 0.25;
constexpr int kMinLegGapRows = 3;

// The pixel of rows [first_row, last_row] of the mask farthest from p.
std::optional<cv::Point> farthest_from(const cv::Mat& mask, const cv::Rect& bbox, const cv::Point& p, int first_row,
                                       int last_row) {
  std::optional<cv::Point> best;
  double best_d2 = -1.0;
  for (int y = std::max(first_row, bbox.y); y <= std::min(last_row, bbox.y + bbox.height - 1); ++y) {
    int first = 0, last = 0;
    if (!row_span(mask.ptr<unsigned char>(y), bbox.x, bbox.x + bbox.width, first, last)) continue;
    // The distance is convex in x: a row's farthest pixel is one of its two outermost ones.
    for (const int x : {first, last}) {
      const double d2 = (x - p.x) * (x - p.x) + (y - p.y) * (y - p.y);
      if (d2 > best_d2) {
        best_d2 = d2;
        best = cv::Point(x, y);
      }
    }
  }
  return best;
}

// A run of mask pixels in one row: columns first..last.
struct Run {
  int first = 0, last = 0;
};

std::vector<Run> runs_of(const unsigned char* row, const cv::Rect& bbox) {
  std::vector<Run> runs;
  for (int x = bbox.x; x < bbox.x + bbox.width; ++x) {
    if (row[x] == 0) continue;
    const int first = x;
    while (x + 1 < bbox.x + bbox.width && row[x + 1] != 0) ++x;
    runs.push_back({first, x});
  }
  return runs;
}

// The runs either side of a gap at split_x (the nearest on each side), if the row has a gap there.
std::optional<std::array<Run, 2>> runs_beside(const std::vector<Run>& runs, double split_x) {
  for (std::size_t i = 1; i < runs.size(); ++i) {
    if (runs[i - 1].last < split_x && runs[i].first > split_x) return std::array<Run, 2>{runs[i - 1], runs[i]};
  }
  return std::nullopt;
}

// The span of the runs of a row that touch a run of the row above (8-connected); none when no run does.
std::optional<Run> continued(const std::vector<Run>& runs, const Run& above) {
  std::optional<Run> span;
  for (const Run& r : runs) {
    if (r.last < above.first - 1 || r.first > above.last + 1) continue;
    span = span ? Run{std::min(span->first, r.first), std::max(span->last, r.last)} : r;
  }
  return span;
}

// The runs of each row of a band of the mask, top to bottom.
std::vector<std::vector<Run>> runs_of_rows(const cv::Mat& mask, const cv::Rect& bbox, int top, int bottom) {
  std::vector<std::vector<Run>> rows;
  for (int y = top; y <= bottom; ++y) rows.push_back(runs_of(mask.ptr<unsigned char>(y), bbox));
  return rows;
}

// The median column of the gap between the legs over a band's rows: in each row the widest background run
// between mask runs; none when fewer than kMinLegGapRows rows have one.
std::optional<double> leg_gap_column(const std::vector<std::vector<Run>>& band) {
  std::vector<double> centres;
  for (const std::vector<Run>& runs : band) {
    int widest = 0;
    double centre = 0;
    for (std::size_t i = 1; i < runs.size(); ++i) {
      const int width = runs[i].first - runs[i - 1].last - 1;
      if (width > widest) {
        widest = width;
        centre = (runs[i - 1].last + runs[i].first) / 2.0;
      }
    }
    if (widest > 0) centres.push_back(centre);
  }
  if (static_cast<int>(centres.size()) < kMinLegGapRows) return std::nullopt;
  std::nth_element(centres.begin(), centres.begin() + static_cast<std::ptrdiff_t>(centres.size() / 2), centres.end());
  return centres[centres.size() / 2];
}

// Follows the two legs (their runs in the band's row `row`) down through their own pixels, to the band's last row:
// a leg ends where the next row has none next to it, and its tip is the middle of its last run; where the feet
// touch, each keeps its side of split_x. band_top: the image row of band[0].
std::optional<std::array<std::optional<cv::Point>, 2>> follow_legs_down(const std::vector<std::vector<Run>>& band,
                                                                        int band_top, std::array<Run, 2> legs,
                                                                        std::size_t row, double split_x) {
  std::array<std::optional<cv::Point>, 2> tips;
  const std::vector<Run> below_band;
  for (std::size_t i = row + 1; i <= band.size() && (!tips[0] || !tips[1]); ++i) {
    const std::vector<Run>& runs = i < band.size() ? band[i] : below_band;
    const int y = band_top + static_cast<int>(i);
    std::array<std::optional<Run>, 2> next;
    for (std::size_t leg = 0; leg < 2; ++leg) {
      if (!tips[leg]) next[leg] = continued(runs, legs[leg]);
    }
    for (std::size_t leg = 0; leg < 2; ++leg) {
      if (tips[leg]) continue;
      if (!next[leg]) {
        tips[leg] = cv::Point((legs[leg].first + legs[leg].last) / 2, y - 1);
        continue;
      }
      legs[leg] = *next[leg];
      const std::optional<Run>& other = next[1 - leg];
      if (other && other->last >= legs[leg].first && other->first <= legs[leg].last) {
        const Run clipped = leg == 0
                                ? Run{legs[leg].first, std::min(legs[leg].last, static_cast<int>(std::floor(split_x)))}
                                : Run{std::max(legs[leg].first, static_cast<int>(std::ceil(split_x))), legs[leg].last};
        if (clipped.first <= clipped.last) legs[leg] = clipped;
      }
    }
  }
  if (!tips[0] || !tips[1]) return std::nullopt;
  return tips;
}

}  // namespace

bool inside(const cv::Mat& mask, const cv::Point2d& p) {
  const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
  return x >= 0 && y >= 0 && x < mask.cols && y < mask.rows && mask.at<unsigned char>(y, x) != 0;
}

bool near_inside(const cv::Mat& mask, const cv::Point2d& p) {
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if (inside(mask, p + cv::Point2d(dx, dy))) return true;
    }
  }
  return false;
}

std::optional<cv::Point2d> march_to_edge(const cv::Mat& mask, const cv::Point2d& from, const cv::Point2d& direction,
                                         double max_gap_px, double max_start_px) {
  std::optional<cv::Point2d> last;
  double gap_px = 0;
  const cv::Point2d step = direction * kStepPx;
  const cv::Rect image(0, 0, mask.cols, mask.rows);
  for (cv::Point2d p = from; gap_px <= (last ? max_gap_px : std::max(max_gap_px, max_start_px)); p += step) {
    const cv::Point pixel(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    if (!image.contains(pixel)) break;
    if (mask.at<unsigned char>(pixel) != 0) {
      last = p;  // the point on the ray, so that scans stay on their line
      gap_px = 0;
    } else {
      gap_px += kStepPx;
    }
  }
  return last;
}

std::optional<cv::Point2d> intensity_edge_along(const cv::Mat& gray, const cv::Point2d& from, const cv::Point2d& inward,
                                                int half_band_px, int max_inset_px, double min_step) {
  const cv::Rect image(0, 0, gray.cols, gray.rows);
  const cv::Point2d across(-inward.y, inward.x);
  const auto grey = [&](const cv::Point2d& p) -> std::optional<double> {
    const cv::Point pixel(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    if (!image.contains(pixel)) return std::nullopt;
    return gray.at<unsigned char>(pixel);
  };
  const auto step_at = [&](int inset) {
    const cv::Point2d centre = from + inward * inset;
    double sum = 0;
    int count = 0;
    for (int k = -half_band_px; k <= half_band_px; ++k) {
      const cv::Point2d p = centre + across * k;
      const std::optional<double> before = grey(p - inward), after = grey(p + inward);
      if (!before || !after) continue;
      sum += std::abs(*after - *before) / 2.0;
      ++count;
    }
    return count > 0 ? sum / count : 0.0;
  };
  // The outermost step that stands out (a local maximum): inside the outline the hair meets the forehead.
  double previous = step_at(-2), current = step_at(-1);
  for (int inset = -1; inset <= max_inset_px; ++inset) {
    const double next = step_at(inset + 1);
    if (current >= min_step && current >= previous && current >= next) return from + inward * inset;
    previous = current;
    current = next;
  }
  return std::nullopt;
}

std::array<std::optional<cv::Point>, 2> farthest_lower_pixels(const cv::Mat& mask, const cv::Rect& bbox,
                                                              const cv::Point2d& com, int first_row) {
  std::array<std::optional<cv::Point>, 2> best;
  std::array<double, 2> best_d2 = {-1.0, -1.0};
  for (int y = std::max(first_row, bbox.y); y < bbox.y + bbox.height; ++y) {
    int first = 0, last = 0;
    if (!row_span(mask.ptr<unsigned char>(y), bbox.x, bbox.x + bbox.width, first, last)) continue;
    // The distance is convex in x: on each side of x_com a row's farthest pixel is its outermost one.
    const double dy2 = (y - com.y) * (y - com.y);
    if (first <= com.x) {
      const double d2 = (first - com.x) * (first - com.x) + dy2;
      if (d2 > best_d2[0]) {
        best_d2[0] = d2;
        best[0] = cv::Point(first, y);
      }
    }
    if (last >= com.x) {
      const double d2 = (last - com.x) * (last - com.x) + dy2;
      if (d2 > best_d2[1]) {
        best_d2[1] = d2;
        best[1] = cv::Point(last, y);
      }
    }
  }
  return best;
}

bool tips_on_one_foot(const std::array<std::optional<cv::Point>, 2>& tips, double height_px) {
  return tips[0] && tips[1] && cv::norm(*tips[0] - *tips[1]) < kOneFootSpanRatio * height_px;
}

std::array<std::optional<cv::Point>, 2> separate_feet(const cv::Mat& mask, const cv::Rect& bbox,
                                                      const std::array<std::optional<cv::Point>, 2>& tips,
                                                      double height_px) {
  if (!tips_on_one_foot(tips, height_px)) return tips;  // one tip on each foot (or a tip missing)
  const double separation_px = cv::norm(*tips[0] - *tips[1]);
  // The planted foot is the lower one; the lifted foot is the band's pixel farthest from it, if any lies beyond it.
  const cv::Point planted = tips[0]->y >= tips[1]->y ? *tips[0] : *tips[1];
  const int lowest_row = planted.y;
  const int band_top = lowest_row - static_cast<int>(std::lround(kFeetBandRatio * height_px));
  const std::optional<cv::Point> other = farthest_from(mask, bbox, planted, band_top, lowest_row);
  if (!other || cv::norm(*other - planted) < separation_px + kBeyondFootRatio * height_px) return tips;
  if (other->x < planted.x) return {other, planted};
  return {planted, other};
}

std::optional<std::array<std::optional<cv::Point>, 2>> frontal_leg_tips(const cv::Mat& mask, const cv::Rect& bbox,
                                                                        int first_row, double height_px) {
  const int bottom = bbox.y + bbox.height - 1;
  const int top = std::max({first_row, bbox.y, bottom - static_cast<int>(std::lround(kLegGapBandRatio * height_px))});
  const std::vector<std::vector<Run>> band = runs_of_rows(mask, bbox, top, bottom);
  const std::optional<double> split_x = leg_gap_column(band);
  if (!split_x) return std::nullopt;
  // From the lowest row the gap separates the legs.
  for (std::size_t row = band.size(); row-- > 0;) {
    if (const std::optional<std::array<Run, 2>> legs = runs_beside(band[row], *split_x)) {
      return follow_legs_down(band, top, *legs, row, *split_x);
    }
  }
  return std::nullopt;
}

cv::Point2d local_centroid(const cv::Mat& mask, const cv::Point& p, double radius_px, int first_row) {
  const int r = static_cast<int>(std::ceil(radius_px));
  const int top = std::max(p.y - r, first_row);
  const cv::Rect window = cv::Rect(p.x - r, top, 2 * r + 1, p.y + r + 1 - top) & cv::Rect(0, 0, mask.cols, mask.rows);
  const double r2 = radius_px * radius_px;
  double sx = 0, sy = 0, n = 0;
  for (int y = window.y; y < window.y + window.height; ++y) {
    const unsigned char* row = mask.ptr<unsigned char>(y);
    for (int x = window.x; x < window.x + window.width; ++x) {
      if (row[x] == 0 || (x - p.x) * (x - p.x) + (y - p.y) * (y - p.y) > r2) continue;
      sx += x;
      sy += y;
      n += 1;
    }
  }
  return n > 0 ? cv::Point2d(sx / n, sy / n) : cv::Point2d(p);
}

bool on_image_border(const cv::Mat& mask, const cv::Point& p) {
  return p.x <= 0 || p.y <= 0 || p.x >= mask.cols - 1 || p.y >= mask.rows - 1;
}

}  // namespace smc::pose
