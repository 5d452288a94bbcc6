#include "store/session_store.h"

#include <chrono>

#include "core/frame_csv.h"
#include "store/schema.h"
#include "store/session_summary.h"

namespace smc::store {
namespace {

constexpr const char* kDatabaseName = "stereomocap.sqlite3";
constexpr const char* kSessionColumns =
    "s.id, s.name, s.athlete, s.notes, s.source, s.state, s.started_at_ms, s.ended_at_ms, s.summary, "
    "(SELECT count(*) FROM frames f WHERE f.session_id = s.id), "
    "(SELECT count(*) FROM frame_people p WHERE p.session_id = s.id)";

SessionState state_from_name(std::string_view name) {
  if (name == "finished") return SessionState::kFinished;
  if (name == "interrupted") return SessionState::kInterrupted;
  return SessionState::kActive;
}

SessionInfo read_session(const Statement& row) {
  SessionInfo info;
  info.id = row.integer(0);
  info.name = row.text(1);
  info.athlete = row.text(2);
  info.notes = row.text(3);
  info.source = row.text(4);
  info.state = state_from_name(row.text(5));
  info.started_at_ms = row.integer(6);
  info.ended_at_ms = row.optional_integer(7);
  if (!row.is_null(8)) info.summary = nlohmann::json::parse(row.text(8), nullptr, false);
  if (info.summary.is_discarded()) info.summary = nullptr;
  info.frames = row.integer(9);
  info.rows = row.integer(10);
  return info;
}

std::filesystem::path prepared_folder(const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw StoreError(folder.string() + ": cannot create the data folder: " + error.message());
  return folder;
}

}  // namespace

std::string_view name_of(SessionState state) {
  switch (state) {
    case SessionState::kActive:
      return "active";
    case SessionState::kFinished:
      return "finished";
    case SessionState::kInterrupted:
      return "interrupted";
  }
  return "active";
}

SessionStore::SessionStore(const std::filesystem::path& data_folder)
    : data_folder_(prepared_folder(data_folder)),
      write_db_(data_folder_ / kDatabaseName),
      read_db_(data_folder_ / kDatabaseName) {
  migrate(write_db_);
  close_unfinished_sessions();
}

std::filesystem::path SessionStore::database_file() const { return data_folder_ / kDatabaseName; }

std::int64_t SessionStore::now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

void SessionStore::close_unfinished_sessions() {
  std::vector<std::pair<std::int64_t, std::int64_t>> unfinished;  // id, start
  {
    const std::lock_guard lock(write_mutex_);
    Statement select(write_db_, "SELECT id, started_at_ms FROM sessions WHERE state = 'active'");
    while (select.step()) unfinished.emplace_back(select.integer(0), select.integer(1));
  }
  for (const auto& [id, started_at_ms] : unfinished) {
    // The crash time is unknown; the last stored frame is the best estimate of when recording stopped.
    std::int64_t ended_at_ms = started_at_ms;
    {
      const std::lock_guard lock(read_mutex_);
      Statement last(read_db_, "SELECT max(time_s) FROM frames WHERE session_id = ?");
      last.bind(1, id);
      if (last.step() && !last.is_null(0)) ended_at_ms += static_cast<std::int64_t>(last.real(0) * 1000.0);
    }
    close(id, SessionState::kInterrupted, ended_at_ms);
    interrupted_on_open_.push_back(id);
  }
}

std::vector<SessionInfo> SessionStore::list() {
  const std::lock_guard lock(read_mutex_);
  Statement select(read_db_, std::string("SELECT ") + kSessionColumns + " FROM sessions s ORDER BY s.id");
  std::vector<SessionInfo> sessions;
  while (select.step()) sessions.push_back(read_session(select));
  return sessions;
}

std::optional<SessionInfo> SessionStore::get(std::int64_t id) {
  const std::lock_guard lock(read_mutex_);
  Statement select(read_db_, std::string("SELECT ") + kSessionColumns + " FROM sessions s WHERE s.id = ?");
  select.bind(1, id);
  if (!select.step()) return std::nullopt;
  return read_session(select);
}

std::optional<SessionInfo> SessionStore::active() {
  std::int64_t id = 0;
  {
    const std::lock_guard lock(read_mutex_);
    Statement select(read_db_, "SELECT id FROM sessions WHERE state = 'active'");
    if (!select.step()) return std::nullopt;
    id = select.integer(0);
  }
  return get(id);
}

SessionInfo SessionStore::create(const NewSession& session, std::int64_t started_at_ms) {
  std::int64_t id = 0;
  {
    const std::lock_guard lock(write_mutex_);
    Transaction transaction(write_db_);
    Statement active_count(write_db_, "SELECT id FROM sessions WHERE state = 'active'");
    if (active_count.step()) {
      throw SessionConflict("session " + std::to_string(active_count.integer(0)) + " is active; stop it first");
    }
    Statement insert(write_db_,
                     "INSERT INTO sessions(name, athlete, notes, source, state, started_at_ms) "
                     "VALUES (?, ?, ?, ?, 'active', ?)");
    insert.bind(1, session.name).bind(2, session.athlete).bind(3, session.notes).bind(4, session.source);
    insert.bind(5, started_at_ms).run();
    id = write_db_.last_insert_id();
    transaction.commit();
  }
  return *get(id);
}

bool SessionStore::close(std::int64_t id, SessionState state, std::int64_t ended_at_ms) {
  if (!get(id)) return false;
  const nlohmann::json summary = summarize(id);
  const std::lock_guard lock(write_mutex_);
  Statement update(write_db_, "UPDATE sessions SET state = ?, ended_at_ms = ?, summary = ? WHERE id = ?");
  update.bind(1, name_of(state)).bind(2, ended_at_ms).bind(3, summary.dump()).bind(4, id).run();
  return write_db_.changes() > 0;
}

bool SessionStore::remove(std::int64_t id) {
  const std::lock_guard lock(write_mutex_);
  Transaction transaction(write_db_);
  Statement(write_db_, "DELETE FROM frame_people WHERE session_id = ?").bind(1, id).run();
  Statement(write_db_, "DELETE FROM frames WHERE session_id = ?").bind(1, id).run();
  Statement(write_db_, "DELETE FROM sessions WHERE id = ?").bind(1, id).run();
  const bool removed = write_db_.changes() > 0;
  transaction.commit();
  return removed;
}

void SessionStore::write_frames(std::span<const FrameRecord> frames) {
  if (frames.empty()) return;
  const std::lock_guard lock(write_mutex_);
  Transaction transaction(write_db_);
  Statement frame_insert(write_db_,
                         "INSERT OR REPLACE INTO frames(session_id, frame_index, time_s, people) VALUES (?, ?, ?, ?)");
  Statement person_insert(write_db_,
                          "INSERT OR REPLACE INTO frame_people(session_id, frame_index, person, model_level, com_x, "
                          "com_y, com_z, speed_mps, accel_mps2, cyclic_area_px, csv_row, speed_filtered_mps, "
                          "accel_filtered_mps2) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (const FrameRecord& frame : frames) {
    frame_insert.bind(1, frame.session_id).bind(2, frame.frame_index).bind(3, frame.time_s);
    frame_insert.bind(4, static_cast<std::int64_t>(frame.people.size())).run();
    frame_insert.reset();
    for (const PersonRecord& person : frame.people) {
      person_insert.bind(1, frame.session_id).bind(2, frame.frame_index).bind(3, person.person);
      person_insert.bind(4, person.model_level).bind(5, person.com_x_m).bind(6, person.com_y_m);
      person_insert.bind(7, person.com_z_m).bind(8, person.speed_mps).bind(9, person.accel_mps2);
      person_insert.bind(10, person.cyclic_area_px).bind(11, person.csv_row).bind(12, person.speed_filtered_mps);
      person_insert.bind(13, person.accel_filtered_mps2).run();
      person_insert.reset();
    }
  }
  transaction.commit();
}

nlohmann::json SessionStore::summarize(std::int64_t id) {
  SessionSummaryBuilder builder;
  const std::lock_guard lock(read_mutex_);
  // One statement reads one WAL snapshot and steps row by row, so memory stays flat whatever the length.
  Statement select(read_db_,
                   "SELECT f.frame_index, f.time_s, p.model_level, p.com_x, p.com_y, p.com_z, p.speed_mps, "
                   "p.accel_mps2, p.cyclic_area_px, p.speed_filtered_mps FROM frames f LEFT JOIN frame_people p "
                   "ON p.session_id = f.session_id AND p.frame_index = f.frame_index AND p.person = "
                   "(SELECT min(person) FROM frame_people q WHERE q.session_id = f.session_id "
                   "AND q.frame_index = f.frame_index) "
                   "WHERE f.session_id = ? ORDER BY f.frame_index");
  select.bind(1, id);
  while (select.step()) {
    SummaryFrame frame;
    frame.frame_index = select.integer(0);
    frame.time_s = select.real(1);
    frame.has_person = !select.is_null(2);
    if (frame.has_person) {
      frame.model_level = static_cast<int>(select.integer(2));
      frame.has_com = !select.is_null(3);
      frame.com_x_m = select.real(3);
      frame.com_y_m = select.real(4);
      frame.com_z_m = select.real(5);
      frame.speed_mps = select.real(6);
      frame.accel_mps2 = select.real(7);
      frame.cyclic_area_px = select.real(8);
      frame.speed_filtered_mps = select.real(9);  // NaN for rows stored before schema version 3
    }
    builder.add(frame);
  }
  return builder.to_json();
}

void SessionStore::read_csv_chunk(std::int64_t id, CsvPosition& position, std::size_t max_bytes, std::string& out) {
  // Keyset pagination: each chunk is one short query, so the read lock is never held across network writes.
  constexpr int kRowsPerQuery = 128;
  const std::lock_guard lock(read_mutex_);
  Statement select(read_db_,
                   "SELECT frame_index, person, csv_row FROM frame_people WHERE session_id = ? AND "
                   "(frame_index > ? OR (frame_index = ? AND person > ?)) ORDER BY frame_index, person LIMIT ?");
  while (!position.done && out.size() < max_bytes) {
    select.bind(1, id).bind(2, position.frame_index).bind(3, position.frame_index).bind(4, position.person);
    select.bind(5, kRowsPerQuery);
    int rows = 0;
    bool full = false;
    while (!full && select.step()) {
      position.frame_index = select.integer(0);
      position.person = static_cast<int>(select.integer(1));
      out += select.text(2);
      out += '\n';
      ++rows;
      full = out.size() >= max_bytes;
    }
    select.reset();
    if (!full && rows < kRowsPerQuery) position.done = true;
  }
}

void SessionStore::export_csv(std::int64_t id, std::size_t chunk_bytes,
                              const std::function<bool(std::string_view)>& sink) {
  std::string chunk = core::frame_csv_header() + "\n";
  CsvPosition position;
  while (true) {
    read_csv_chunk(id, position, chunk_bytes, chunk);
    if (!chunk.empty() && !sink(chunk)) return;
    chunk.clear();
    if (position.done) return;
  }
}

}  // namespace smc::store
