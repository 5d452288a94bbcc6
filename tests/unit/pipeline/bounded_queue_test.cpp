#include "pipeline/bounded_queue.h"

#include <gtest/gtest.h>

#include <thread>

namespace smc::pipeline {
namespace {

TEST(BoundedQueue, DropOldestKeepsTheNewestAndCounts) {
  BoundedQueue<int> queue(2, OverflowPolicy::kDropOldest);
  for (int i = 0; i < 5; ++i) queue.push(i);
  EXPECT_EQ(queue.dropped(), 3u);
  EXPECT_EQ(queue.pop(), 3);
  EXPECT_EQ(queue.pop(), 4);
}

TEST(BoundedQueue, BlockingQueueLosesNothingAcrossThreads) {
  BoundedQueue<int> queue(3, OverflowPolicy::kBlock);
  std::jthread producer([&] {
    for (int i = 0; i < 1000; ++i) queue.push(i);
    queue.close();
  });
  int expected = 0;
  while (std::optional<int> item = queue.pop()) EXPECT_EQ(*item, expected++);
  EXPECT_EQ(expected, 1000);
  EXPECT_EQ(queue.dropped(), 0u);
}

TEST(BoundedQueue, CloseWakesAWaitingConsumer) {
  BoundedQueue<int> queue(1, OverflowPolicy::kBlock);
  std::jthread closer([&] { queue.close(); });
  EXPECT_FALSE(queue.pop().has_value());
  EXPECT_FALSE(queue.push(1));
}

}  // namespace
}  // namespace smc::pipeline
