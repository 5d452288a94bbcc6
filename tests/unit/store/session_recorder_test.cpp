// The recorder's writer thread: batched transactions at least every flush interval, frames rebased to the
// session's start, stop() drains and finishes, a crash (no stop) leaves committed frames intact.
#include <gtest/gtest.h>

#include <cstdint>
#include <thread>

#include "store/session_recorder.h"
#include "unit/store/store_test_support.h"

namespace smc::store {
namespace {

using testing::TempDir;
using testing::walking_frame;

std::shared_ptr<const core::FrameResult> shared_frame(std::int64_t index) {
  return std::make_shared<const core::FrameResult>(walking_frame(index));
}

TEST(SessionRecorder, RecordsOnlyWhileASessionRuns) {
  const TempDir dir;
  SessionStore store(dir.path());
  SessionRecorder recorder(store);
  recorder.add(shared_frame(0));  // nobody recording: ignored
  const SessionInfo session = recorder.start({"rec", "", "", ""});
  for (std::int64_t i = 100; i < 130; ++i) recorder.add(shared_frame(i));
  const std::optional<SessionInfo> stopped = recorder.stop(session.id);
  recorder.add(shared_frame(200));  // after stop: ignored
  recorder.flush();
  ASSERT_TRUE(stopped);
  EXPECT_EQ(stopped->state, SessionState::kFinished);
  EXPECT_EQ(stopped->frames, 30);
  EXPECT_EQ(store.get(session.id)->frames, 30);
  EXPECT_EQ(stopped->summary["frames"], 30);
  // Frame indices and times start at the session's first frame.
  std::string csv;
  store.export_csv(session.id, 1 << 20, [&](std::string_view chunk) {
    csv += chunk;
    return true;
  });
  const std::size_t first_row = csv.find('\n') + 1;
  EXPECT_EQ(csv.substr(first_row, 8), "0,0.0000") << csv.substr(first_row, 40);
}

TEST(SessionRecorder, CommitsWithinTheFlushIntervalWithoutStop) {
  const TempDir dir;
  SessionStore store(dir.path());
  SessionRecorder recorder(store, {std::chrono::milliseconds(100), 600});
  const SessionInfo session = recorder.start({"live", "", "", ""});
  for (std::int64_t i = 0; i < 10; ++i) recorder.add(shared_frame(i));
  // Another connection sees the frames once the writer committed them, without any stop or flush call. The writer
  // counts the batch just after its commit, which that connection can see first (it did under the sanitizers), so
  // both are waited for.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  std::int64_t frames = 0;
  std::uint64_t batches = 0;
  while (std::chrono::steady_clock::now() < deadline && (frames < 10 || batches < 1)) {
    frames = store.get(session.id)->frames;
    batches = recorder.counters().batches;
    if (frames < 10 || batches < 1) std::this_thread::sleep_for(std::chrono::milliseconds(20));  // polling only
  }
  EXPECT_EQ(frames, 10);
  EXPECT_GE(batches, 1u);
}

TEST(SessionRecorder, BatchesManyFramesPerTransaction) {
  const TempDir dir;
  SessionStore store(dir.path());
  SessionRecorder recorder(store, {std::chrono::milliseconds(300), 2000});
  recorder.start({"batch", "", "", ""});
  for (std::int64_t i = 0; i < 1000; ++i) recorder.add(shared_frame(i));
  recorder.flush();
  const RecorderCounters counters = recorder.counters();
  EXPECT_EQ(counters.frames_written, 1000u);
  EXPECT_LE(counters.batches, 5u);
}

TEST(SessionRecorder, FullQueueDropsOldestAndCounts) {
  const TempDir dir;
  SessionStore store(dir.path());
  SessionRecorder recorder(store, {std::chrono::milliseconds(1000), 10});
  recorder.start({"drop", "", "", ""});
  for (std::int64_t i = 0; i < 50; ++i) recorder.add(shared_frame(i));
  recorder.flush();
  const RecorderCounters counters = recorder.counters();
  EXPECT_EQ(counters.frames_written + counters.frames_dropped, 50u);
  EXPECT_GE(counters.frames_dropped, 1u);
}

TEST(SessionRecorder, DestroyedWhileRecordingLeavesAnInterruptedSessionWithItsFrames) {
  const TempDir dir;
  std::int64_t id = 0;
  {
    SessionStore store(dir.path());
    SessionRecorder recorder(store);
    id = recorder.start({"cut", "", "", ""}).id;
    for (std::int64_t i = 0; i < 40; ++i) recorder.add(shared_frame(i));
  }
  SessionStore reopened(dir.path());
  EXPECT_EQ(reopened.get(id)->state, SessionState::kInterrupted);
  EXPECT_EQ(reopened.get(id)->frames, 40);
}

}  // namespace
}  // namespace smc::store
