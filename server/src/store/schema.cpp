#include "store/schema.h"

#include <array>
#include <string>

namespace smc::store {
namespace {

// Migration i brings the schema from version i to i + 1. Never edit a released migration; append one.
constexpr std::array<const char*, kSchemaVersion> kMigrations = {
    // 1: sessions, one row per processed frame, one row per frame and person holding the CSV row (so the
    // export is byte-identical to `process --csv`) and the typed columns the summary needs.
    R"sql(
      CREATE TABLE sessions(
        id INTEGER PRIMARY KEY AUTOINCREMENT,
        name TEXT NOT NULL,
        athlete TEXT NOT NULL DEFAULT '',
        notes TEXT NOT NULL DEFAULT '',
        state TEXT NOT NULL CHECK (state IN ('active', 'finished', 'interrupted')),
        started_at_ms INTEGER NOT NULL,
        ended_at_ms INTEGER,
        summary TEXT);
      CREATE UNIQUE INDEX sessions_one_active ON sessions(state) WHERE state = 'active';
      CREATE TABLE frames(
        session_id INTEGER NOT NULL,
        frame_index INTEGER NOT NULL,
        time_s REAL NOT NULL,
        people INTEGER NOT NULL,
        PRIMARY KEY (session_id, frame_index)) WITHOUT ROWID;
      CREATE TABLE frame_people(
        session_id INTEGER NOT NULL,
        frame_index INTEGER NOT NULL,
        person INTEGER NOT NULL,
        model_level INTEGER NOT NULL,
        com_x REAL, com_y REAL, com_z REAL,
        speed_mps REAL, accel_mps2 REAL, cyclic_area_px REAL,
        csv_row TEXT NOT NULL,
        PRIMARY KEY (session_id, frame_index, person)) WITHOUT ROWID;
    )sql",
    // 2: where a session's frames came from ("recording:...", "synthetic:...").
    R"sql(
      ALTER TABLE sessions ADD COLUMN source TEXT NOT NULL DEFAULT '';
    )sql",
    // 3: the walking speed and its acceleration (core::Metrics' filtered values) beside the report's 5-frame
    // ones, for the summary's walking speed. Rows stored before stay NULL (unknown); stored summaries get the
    // walking speed a recomputation would give them (0: none known), so they keep matching the REST schema.
    R"sql(
      ALTER TABLE frame_people ADD COLUMN speed_filtered_mps REAL;
      ALTER TABLE frame_people ADD COLUMN accel_filtered_mps2 REAL;
      UPDATE sessions SET summary = json_set(summary, '$.mean_walking_speed_mps', 0.0, '$.max_walking_speed_mps', 0.0)
        WHERE summary IS NOT NULL AND json_valid(summary);
    )sql",
};

}  // namespace

int schema_version(Database& db) {
  db.exec("CREATE TABLE IF NOT EXISTS schema_version(version INTEGER NOT NULL)");
  Statement statement(db, "SELECT version FROM schema_version");
  return statement.step() ? static_cast<int>(statement.integer(0)) : 0;
}

void migrate(Database& db, int target_version) {
  const int current = schema_version(db);
  if (current > kSchemaVersion) {
    throw StoreError(db.path().string() + ": schema version " + std::to_string(current) +
                     " is newer than this program's " + std::to_string(kSchemaVersion));
  }
  for (int version = current; version < target_version && version < kSchemaVersion; ++version) {
    Transaction transaction(db);
    db.exec(kMigrations[static_cast<std::size_t>(version)]);
    db.exec("DELETE FROM schema_version");
    Statement(db, "INSERT INTO schema_version(version) VALUES (?)").bind(1, version + 1).run();
    transaction.commit();
  }
}

}  // namespace smc::store
