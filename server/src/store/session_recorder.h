// Records the live results of the active session: the pipeline hands each processed frame to add() (cheap:
// a shared pointer into a bounded queue); a writer thread turns frames into rows and writes them in one
// transaction per batch, at least every flush interval (default 200 ms), so a crash loses at most that much and
// never corrupts what was committed. stop() drains the queue, then computes the summary and finishes the
// session. A full queue (a stalled disk) drops the oldest frames and counts them rather than blocking the
// pipeline. Thread-safety: safe to call from any thread; add() never blocks on the database.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "core/result.h"
#include "store/session_store.h"

namespace smc::store {

struct RecorderOptions {
  std::chrono::milliseconds flush_interval{200};
  std::size_t queue_capacity = 600;  // 20 s at 30 frames/s
};

struct RecorderCounters {
  std::uint64_t frames_written = 0;
  std::uint64_t frames_dropped = 0;
  std::uint64_t batches = 0;
};

class SessionRecorder {
 public:
  SessionRecorder(SessionStore& store, RecorderOptions options = {});
  // Drains the queue and joins the writer. An active session stays active in the database (stop() first to
  // finish it); the next open marks it interrupted.
  ~SessionRecorder();
  SessionRecorder(const SessionRecorder&) = delete;
  SessionRecorder& operator=(const SessionRecorder&) = delete;

  // Creates the session and records every frame added from now on. Throws SessionConflict.
  SessionInfo start(const NewSession& session);
  // Stops recording session id (if it is the one recording), waits until its frames are committed, computes
  // its summary and marks it finished. nullopt when there is no such session.
  std::optional<SessionInfo> stop(std::int64_t id);
  // Stops whatever session is recording (shutdown).
  std::optional<SessionInfo> stop_active();
  std::optional<std::int64_t> recording_id() const;

  // Called by the pipeline for every processed frame.
  void add(std::shared_ptr<const core::FrameResult> frame);
  // Blocks until everything added so far is committed.
  void flush();

  RecorderCounters counters() const;

 private:
  struct Pending {
    std::int64_t session_id;
    std::int64_t first_index;
    double first_time_s;
    std::shared_ptr<const core::FrameResult> frame;
  };
  struct Active {
    std::int64_t id;
    std::optional<std::pair<std::int64_t, double>> origin;  // first frame's index and time
  };

  void run_writer();
  std::deque<Pending> wait_for_batch();

  SessionStore& store_;
  const RecorderOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable wake_writer_, batch_written_;
  std::deque<Pending> queue_;
  std::optional<Active> active_;
  bool closing_ = false;
  bool flush_requested_ = false;
  std::uint64_t added_ = 0, written_ = 0;  // sequence numbers of frames queued and committed (or dropped)
  RecorderCounters counters_;
  std::mutex session_change_mutex_;  // serialises start/stop
  std::jthread writer_;
};

}  // namespace smc::store
