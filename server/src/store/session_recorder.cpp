#include "store/session_recorder.h"

#include <spdlog/spdlog.h>

#include <vector>

namespace smc::store {
namespace {

std::int64_t unix_now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

SessionRecorder::SessionRecorder(SessionStore& store, RecorderOptions options)
    : store_(store), options_(options), writer_([this] { run_writer(); }) {}

SessionRecorder::~SessionRecorder() {
  {
    const std::lock_guard lock(mutex_);
    closing_ = true;
  }
  wake_writer_.notify_all();
  writer_.join();
}

SessionInfo SessionRecorder::start(const NewSession& session) {
  const std::lock_guard change(session_change_mutex_);
  SessionInfo info = store_.create(session, unix_now_ms());
  const std::lock_guard lock(mutex_);
  active_ = Active{info.id, std::nullopt};
  return info;
}

std::optional<SessionInfo> SessionRecorder::stop(std::int64_t id) {
  const std::lock_guard change(session_change_mutex_);
  const std::optional<SessionInfo> existing = store_.get(id);
  if (!existing) return std::nullopt;
  if (existing->state != SessionState::kActive) return existing;
  {
    const std::lock_guard lock(mutex_);
    if (active_ && active_->id == id) active_.reset();
  }
  flush();
  store_.close(id, SessionState::kFinished, unix_now_ms());
  return store_.get(id);
}

std::optional<SessionInfo> SessionRecorder::stop_active() {
  const std::optional<std::int64_t> id = recording_id();
  if (!id) return std::nullopt;
  return stop(*id);
}

std::optional<std::int64_t> SessionRecorder::recording_id() const {
  const std::lock_guard lock(mutex_);
  if (!active_) return std::nullopt;
  return active_->id;
}

void SessionRecorder::add(std::shared_ptr<const core::FrameResult> frame) {
  {
    const std::lock_guard lock(mutex_);
    if (!active_ || closing_) return;
    if (!active_->origin) active_->origin = std::make_pair(frame->index, frame->time_s);
    if (queue_.size() >= options_.queue_capacity) {
      queue_.pop_front();
      ++counters_.frames_dropped;
      ++written_;  // a dropped frame will never be written; flush() must not wait for it
    }
    queue_.push_back({active_->id, active_->origin->first, active_->origin->second, std::move(frame)});
    ++added_;
  }
  wake_writer_.notify_one();
}

void SessionRecorder::flush() {
  std::unique_lock lock(mutex_);
  const std::uint64_t target = added_;
  flush_requested_ = true;
  wake_writer_.notify_one();
  batch_written_.wait(lock, [&] { return written_ >= target; });
}

RecorderCounters SessionRecorder::counters() const {
  const std::lock_guard lock(mutex_);
  return counters_;
}

std::deque<SessionRecorder::Pending> SessionRecorder::wait_for_batch() {
  std::unique_lock lock(mutex_);
  wake_writer_.wait(lock, [&] { return closing_ || flush_requested_ || !queue_.empty(); });
  // Gather frames for one flush interval after the first, so each transaction carries a batch.
  const auto deadline = std::chrono::steady_clock::now() + options_.flush_interval;
  wake_writer_.wait_until(lock, deadline, [&] { return closing_ || flush_requested_; });
  flush_requested_ = false;
  std::deque<Pending> batch;
  batch.swap(queue_);
  return batch;
}

void SessionRecorder::run_writer() {
  while (true) {
    std::deque<Pending> batch = wait_for_batch();
    std::vector<FrameRecord> records;
    records.reserve(batch.size());
    for (const Pending& pending : batch) {
      core::FrameResult rebased = *pending.frame;
      rebased.index -= pending.first_index;
      rebased.time_s -= pending.first_time_s;
      records.push_back(make_frame_record(pending.session_id, rebased));
    }
    bool ok = true;
    try {
      store_.write_frames(records);
    } catch (const std::exception& e) {
      // A disk fault must not take the server down; the frames are lost and counted.
      spdlog::error("session recorder: {} frames not written: {}", records.size(), e.what());
      ok = false;
    }
    bool closing = false;
    {
      const std::lock_guard lock(mutex_);
      written_ += batch.size();
      (ok ? counters_.frames_written : counters_.frames_dropped) += batch.size();
      if (!batch.empty()) ++counters_.batches;
      closing = closing_ && queue_.empty();
    }
    batch_written_.notify_all();
    if (closing) return;
  }
}

}  // namespace smc::store
