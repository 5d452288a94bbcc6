#include <gtest/gtest.h>

#include "net/latency_stats.h"

namespace smc::net {
namespace {

TEST(LatencyStats, PercentilesOverTheWindow) {
  LatencyStats stats(1000);
  EXPECT_EQ(stats.percentiles().samples, 0u);
  for (int i = 0; i < 2000; ++i) stats.add(i % 1000 == 999 ? 50.0 : 2.0);  // 0.1 % outliers
  const Percentiles p = stats.percentiles();
  EXPECT_EQ(p.samples, 1000u);
  EXPECT_EQ(p.p50_ms, 2.0);
  EXPECT_EQ(p.p99_ms, 2.0);
  EXPECT_EQ(p.max_ms, 50.0);
}

}  // namespace
}  // namespace smc::net
