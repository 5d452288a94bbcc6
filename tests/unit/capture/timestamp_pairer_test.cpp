// uvc-pair pairing (issue 5): two 30 frames/s streams with jittered timestamps and an offset, arriving
// interleaved in a random order, are paired frame for frame; a frame missing on one side drops its partner
// rather than mispairing; the reported pairing error is the measured offset.
#include <gtest/gtest.h>

#include <random>

#include "capture/timestamp_pairer.h"

namespace smc::capture {
namespace {

struct Arrival {
  Side side;
  double time_s;
  int id;  // the true frame number
};

// Frames 0..n-1 of both cameras at 30 frames/s, the right one offset_s late, each time jittered by up to
// jitter_s; delivered in arrival order (each camera's own order kept, the two interleaved by arrival time
// plus a random delivery delay). skip: right frames that never arrive.
std::vector<Arrival> streams(int n, double offset_s, double jitter_s, unsigned seed, const std::vector<int>& skip) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-jitter_s, jitter_s), delay(0.0, 0.010);
  std::vector<std::pair<double, Arrival>> arrivals;
  double left_arrival = 0, right_arrival = 0;
  for (int i = 0; i < n; ++i) {
    const double t_left = i / 30.0 + jitter(random);
    left_arrival = std::max(left_arrival, t_left + delay(random));
    arrivals.push_back({left_arrival, {Side::kLeft, t_left, i}});
    if (std::find(skip.begin(), skip.end(), i) != skip.end()) continue;
    const double t_right = i / 30.0 + offset_s + jitter(random);
    right_arrival = std::max(right_arrival, t_right + delay(random));
    arrivals.push_back({right_arrival, {Side::kRight, t_right, i}});
  }
  std::stable_sort(arrivals.begin(), arrivals.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Arrival> ordered;
  for (const auto& [when, arrival] : arrivals) ordered.push_back(arrival);
  return ordered;
}

std::vector<FramePair<int>> pair_all(TimestampPairer<int>& pairer, const std::vector<Arrival>& arrivals) {
  std::vector<FramePair<int>> pairs;
  for (const Arrival& a : arrivals) {
    for (FramePair<int>& pair : pairer.add(a.side, a.time_s, a.id)) pairs.push_back(pair);
  }
  return pairs;
}

TEST(TimestampPairer, JitteredStreamsPairFrameForFrameAndReportTheOffset) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    TimestampPairer<int> pairer(0.5 / 30.0);
    const std::vector<FramePair<int>> pairs = pair_all(pairer, streams(300, 0.004, 0.003, seed, {}));
    // The last left frame may still wait for a later right frame that could be closer.
    ASSERT_GE(pairs.size(), 299u) << seed;
    for (const FramePair<int>& pair : pairs) ASSERT_EQ(pair.left.frame, pair.right.frame) << seed;
    EXPECT_NEAR(pairer.stats().mean_error_s, 0.004, 0.0015) << seed;
    EXPECT_LE(pairer.stats().max_error_s, 0.004 + 2 * 0.003 + 1e-12) << seed;
    EXPECT_EQ(pairer.stats().pairs, pairs.size());
    EXPECT_EQ(pairer.stats().dropped_right, 0u);
  }
}

TEST(TimestampPairer, AMissingFrameDropsItsPartnerInsteadOfMispairing) {
  TimestampPairer<int> pairer(0.5 / 30.0);
  const std::vector<FramePair<int>> pairs = pair_all(pairer, streams(100, 0.002, 0.002, 9, {10, 11, 50}));
  for (const FramePair<int>& pair : pairs) ASSERT_EQ(pair.left.frame, pair.right.frame);
  EXPECT_GE(pairs.size(), 96u);
  EXPECT_GE(pairer.stats().dropped_left, 3u);
  for (const FramePair<int>& pair : pairs) {
    EXPECT_NE(pair.left.frame, 10);
    EXPECT_NE(pair.left.frame, 50);
  }
}

TEST(TimestampPairer, StreamsTooFarApartMakeNoPairs) {
  TimestampPairer<int> pairer(0.005);
  const std::vector<FramePair<int>> pairs = pair_all(pairer, streams(30, 0.016, 0.0, 2, {}));
  EXPECT_TRUE(pairs.empty());
  EXPECT_GT(pairer.stats().dropped_left + pairer.stats().dropped_right, 20u);
}

TEST(TimestampPairer, OneSideStalledKeepsAtMostMaxPending) {
  TimestampPairer<int> pairer(0.01, 4);
  for (int i = 0; i < 20; ++i) EXPECT_TRUE(pairer.add(Side::kLeft, i / 30.0, i).empty());
  EXPECT_EQ(pairer.stats().dropped_left, 16u);
  const std::vector<FramePair<int>> pairs = pairer.add(Side::kRight, 19 / 30.0, 19);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].left.frame, 19);
}

}  // namespace
}  // namespace smc::capture
