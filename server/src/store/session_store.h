// Sessions and their per-frame rows in one SQLite database (WAL): create, list, get, finish, delete, batched
// frame writes, streaming summaries and the streaming CSV export of DESIGN section 4. Opening the store closes
// a session left active by a crashed run as `interrupted`, keeping its frames and computing its summary.
// Two connections, each behind its own mutex: one writes (session changes, frame batches), one reads (lists,
// exports), so a long export never waits for the writer and WAL lets both proceed.
// Thread-safety: safe to call from any thread.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "store/database.h"
#include "store/frame_record.h"

namespace smc::store {

enum class SessionState { kActive, kFinished, kInterrupted };
std::string_view name_of(SessionState state);

struct SessionInfo {
  std::int64_t id = 0;
  std::string name, athlete, notes, source;
  SessionState state = SessionState::kActive;
  std::int64_t started_at_ms = 0;           // Unix time, milliseconds
  std::optional<std::int64_t> ended_at_ms;  // Unix time, milliseconds
  std::int64_t frames = 0;                  // stored frames (with or without people)
  std::int64_t rows = 0;                    // stored CSV rows (frames x people)
  nlohmann::json summary;                   // null until finished or interrupted
};

struct NewSession {
  std::string name, athlete, notes, source;
};

// Another session is active (the REST layer answers 409).
class SessionConflict : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Where an export stopped: the key of the last row sent.
struct CsvPosition {
  std::int64_t frame_index = -1;
  int person = -1;
  bool done = false;
};

class SessionStore {
 public:
  // Opens or creates DIR/stereomocap.sqlite3, migrates it, and marks any active session interrupted.
  explicit SessionStore(const std::filesystem::path& data_folder);

  std::filesystem::path database_file() const;
  // Ids of the sessions marked interrupted by this open.
  const std::vector<std::int64_t>& interrupted_on_open() const { return interrupted_on_open_; }

  std::vector<SessionInfo> list();
  std::optional<SessionInfo> get(std::int64_t id);
  std::optional<SessionInfo> active();

  // Throws SessionConflict when a session is active.
  SessionInfo create(const NewSession& session, std::int64_t started_at_ms);
  // Computes the summary from the stored frames and sets state and end time; false when no such session.
  bool close(std::int64_t id, SessionState state, std::int64_t ended_at_ms);
  // Deletes a session and its frames; false when no such session.
  bool remove(std::int64_t id);

  // Writes frames in one transaction.
  void write_frames(std::span<const FrameRecord> frames);

  // Streams the stored frames of a session through the summary builder.
  nlohmann::json summarize(std::int64_t id);

  // Appends CSV rows (with newlines) after position to out until out holds at least max_bytes or the rows
  // end (position.done). The header is not included (core::frame_csv_header()).
  void read_csv_chunk(std::int64_t id, CsvPosition& position, std::size_t max_bytes, std::string& out);
  // The whole export, header included, in chunks of about chunk_bytes; sink returns false to stop.
  void export_csv(std::int64_t id, std::size_t chunk_bytes, const std::function<bool(std::string_view)>& sink);

 private:
  void close_unfinished_sessions();
  static std::int64_t now_ms();

  std::filesystem::path data_folder_;
  std::mutex write_mutex_;
  Database write_db_;
  std::mutex read_mutex_;
  Database read_db_;
  std::vector<std::int64_t> interrupted_on_open_;
};

}  // namespace smc::store
