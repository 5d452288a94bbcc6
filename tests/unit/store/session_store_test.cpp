// The SQLite store: WAL mode, migrations, sessions, interrupted sessions on reopen, batched writes and the
// streaming CSV export (byte-identical to core::append_frame_csv_rows).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/frame_csv.h"
#include "store/database.h"
#include "store/schema.h"
#include "store/session_store.h"
#include "unit/store/store_test_support.h"

namespace smc::store {
namespace {

using testing::TempDir;
using testing::walking_frame;

std::vector<FrameRecord> records_of(std::int64_t session, std::int64_t first, std::int64_t count, int people = 1) {
  std::vector<FrameRecord> records;
  for (std::int64_t i = first; i < first + count; ++i) {
    records.push_back(make_frame_record(session, walking_frame(i, 30.0, (i % 10 == 9) ? 0 : people)));
  }
  return records;
}

TEST(Database, UsesWalMode) {
  const TempDir dir;
  Database db(dir.path() / "x.sqlite3");
  EXPECT_EQ(db.journal_mode(), "wal");
}

TEST(Database, TransactionRollsBackUnlessCommitted) {
  const TempDir dir;
  Database db(dir.path() / "x.sqlite3");
  db.exec("CREATE TABLE t(v INTEGER)");
  {
    Transaction transaction(db);
    Statement(db, "INSERT INTO t VALUES (1)").run();
  }
  Statement count(db, "SELECT count(*) FROM t");
  ASSERT_TRUE(count.step());
  EXPECT_EQ(count.integer(0), 0);
}

TEST(Database, BadSqlThrowsNamingTheStatement) {
  const TempDir dir;
  Database db(dir.path() / "x.sqlite3");
  try {
    Statement(db, "SELEKT 1");
    FAIL() << "no exception";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("SELEKT 1"), std::string::npos) << e.what();
  }
}

TEST(Schema, MigratesAnOldDatabaseKeepingItsData) {
  const TempDir dir;
  const std::filesystem::path file = dir.path() / "stereomocap.sqlite3";
  {
    Database db(file);
    migrate(db, 1);
    EXPECT_EQ(schema_version(db), 1);
    Statement(db, "INSERT INTO sessions(name, state, started_at_ms) VALUES ('old', 'finished', 5)").run();
  }
  SessionStore store(dir.path());
  const std::vector<SessionInfo> sessions = store.list();
  ASSERT_EQ(sessions.size(), 1u);
  EXPECT_EQ(sessions[0].name, "old");
  EXPECT_EQ(sessions[0].source, "");  // column added by migration 2
  Database db(file);
  EXPECT_EQ(schema_version(db), kSchemaVersion);
}

TEST(Schema, MigratesAVersion2DatabaseKeepingItsSessionsWithoutWalkingSpeed) {
  const TempDir dir;
  const std::filesystem::path file = dir.path() / "stereomocap.sqlite3";
  {
    Database db(file);
    migrate(db, 2);
    ASSERT_EQ(schema_version(db), 2);
    // A finished session as version 2 stored it: its summary and its person rows without the filtered columns.
    Statement(db,
              "INSERT INTO sessions(name, state, started_at_ms, ended_at_ms, summary, source) "
              "VALUES ('old walk', 'finished', 5, 2005, '{\"frames\":60,\"mean_speed_mps\":1.0}', 'synthetic:')")
        .run();
    Statement frame(db, "INSERT INTO frames(session_id, frame_index, time_s, people) VALUES (1, ?, ?, 1)");
    Statement person(
        db,
        "INSERT INTO frame_people(session_id, frame_index, person, model_level, com_x, com_y, com_z, "
        "speed_mps, accel_mps2, cyclic_area_px, csv_row) VALUES (1, ?, 0, 5, ?, 0, 4, 1.0, 0.0, 900, 'r')");
    for (int i = 0; i < 60; ++i) {
      frame.bind(1, i).bind(2, i / 30.0).run();
      frame.reset();
      person.bind(1, i).bind(2, i / 30.0).run();
      person.reset();
    }
  }
  SessionStore store(dir.path());
  const std::vector<SessionInfo> sessions = store.list();
  ASSERT_EQ(sessions.size(), 1u);
  EXPECT_EQ(sessions[0].name, "old walk");
  EXPECT_EQ(sessions[0].state, SessionState::kFinished);
  EXPECT_EQ(sessions[0].frames, 60);
  EXPECT_EQ(sessions[0].rows, 60);
  // The stored summary keeps its values and gains the walking speed, unknown for these rows.
  EXPECT_EQ(sessions[0].summary["frames"], 60);
  EXPECT_EQ(sessions[0].summary["mean_speed_mps"], 1.0);
  EXPECT_EQ(sessions[0].summary["mean_walking_speed_mps"], 0.0);
  EXPECT_EQ(sessions[0].summary["max_walking_speed_mps"], 0.0);
  const nlohmann::json recomputed = store.summarize(sessions[0].id);
  EXPECT_NEAR(recomputed["mean_speed_mps"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(recomputed["mean_walking_speed_mps"], 0.0);
  EXPECT_EQ(recomputed["max_walking_speed_mps"], 0.0);
  Database db(file);
  EXPECT_EQ(schema_version(db), kSchemaVersion);
  Statement rows(db, "SELECT speed_filtered_mps, accel_filtered_mps2 FROM frame_people ORDER BY frame_index");
  int count = 0;
  for (; rows.step(); ++count) {
    EXPECT_TRUE(std::isnan(rows.real(0)));
    EXPECT_TRUE(std::isnan(rows.real(1)));
  }
  EXPECT_EQ(count, 60);
}

TEST(Schema, RefusesANewerDatabase) {
  const TempDir dir;
  {
    Database db(dir.path() / "stereomocap.sqlite3");
    migrate(db);
    db.exec("UPDATE schema_version SET version = 99");
  }
  EXPECT_THROW(SessionStore{dir.path()}, StoreError);
}

TEST(SessionStore, OnlyOneSessionIsActive) {
  const TempDir dir;
  SessionStore store(dir.path());
  const SessionInfo first = store.create({"run", "ann", "", "test"}, 1000);
  EXPECT_EQ(first.state, SessionState::kActive);
  EXPECT_THROW(store.create({"second", "", "", ""}, 2000), SessionConflict);
  ASSERT_TRUE(store.close(first.id, SessionState::kFinished, 3000));
  EXPECT_NO_THROW(store.create({"second", "", "", ""}, 4000));
}

TEST(SessionStore, ActiveSessionIsInterruptedOnReopenWithItsFrames) {
  const TempDir dir;
  std::int64_t id = 0;
  {
    SessionStore store(dir.path());
    id = store.create({"crash", "", "", ""}, 10'000).id;
    store.write_frames(records_of(id, 0, 60));
  }
  SessionStore reopened(dir.path());
  ASSERT_EQ(reopened.interrupted_on_open(), std::vector<std::int64_t>{id});
  const std::optional<SessionInfo> session = reopened.get(id);
  ASSERT_TRUE(session);
  EXPECT_EQ(session->state, SessionState::kInterrupted);
  EXPECT_EQ(session->frames, 60);
  EXPECT_EQ(session->rows, 54);  // every tenth frame has nobody
  ASSERT_TRUE(session->ended_at_ms);
  EXPECT_NEAR(static_cast<double>(*session->ended_at_ms), 10'000 + 59.0 / 30.0 * 1000.0, 1.0);
  EXPECT_EQ(session->summary["frames"], 60);
  EXPECT_FALSE(reopened.active());
}

TEST(SessionStore, CsvExportIsTheCoreCsvInChunks) {
  const TempDir dir;
  SessionStore store(dir.path());
  const std::int64_t id = store.create({"csv", "", "", ""}, 0).id;
  std::string expected = core::frame_csv_header() + "\n";
  std::vector<FrameRecord> records;
  for (std::int64_t i = 0; i < 700; ++i) {
    const core::FrameResult frame = walking_frame(i, 30.0, i % 7 == 0 ? 0 : (i % 3 == 0 ? 2 : 1));
    core::append_frame_csv_rows(frame, expected);
    records.push_back(make_frame_record(id, frame));
  }
  store.write_frames(records);
  std::string exported;
  int chunks = 0;
  store.export_csv(id, 16 * 1024, [&](std::string_view chunk) {
    EXPECT_LT(chunk.size(), 16u * 1024u + 4096u);  // about one chunk, never the whole session
    exported += chunk;
    ++chunks;
    return true;
  });
  EXPECT_EQ(exported, expected);
  EXPECT_GT(chunks, 5);
}

TEST(SessionStore, CsvExportOfAnEmptySessionIsTheHeader) {
  const TempDir dir;
  SessionStore store(dir.path());
  const std::int64_t id = store.create({"empty", "", "", ""}, 0).id;
  std::string exported;
  store.export_csv(id, 1024, [&](std::string_view chunk) {
    exported += chunk;
    return true;
  });
  EXPECT_EQ(exported, core::frame_csv_header() + "\n");
}

TEST(SessionStore, RemoveDeletesSessionAndFrames) {
  const TempDir dir;
  SessionStore store(dir.path());
  const std::int64_t id = store.create({"gone", "", "", ""}, 0).id;
  store.write_frames(records_of(id, 0, 10));
  EXPECT_TRUE(store.remove(id));
  EXPECT_FALSE(store.get(id));
  EXPECT_FALSE(store.remove(id));
  std::string exported;
  store.export_csv(id, 1024, [&](std::string_view chunk) {
    exported += chunk;
    return true;
  });
  EXPECT_EQ(exported, core::frame_csv_header() + "\n");
}

TEST(SessionStore, SummaryOfAWalk) {
  const TempDir dir;
  SessionStore store(dir.path());
  const std::int64_t id = store.create({"walk", "", "", ""}, 0).id;
  store.write_frames(records_of(id, 0, 300, 1));  // 10 s at 30 frames/s, walking 1 m/s
  ASSERT_TRUE(store.close(id, SessionState::kFinished, 10'000));
  const nlohmann::json summary = store.get(id)->summary;
  EXPECT_EQ(summary["frames"], 300);
  EXPECT_NEAR(summary["duration_s"].get<double>(), 10.0, 0.05);
  EXPECT_NEAR(summary["mean_speed_mps"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(summary["max_speed_mps"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(summary["mean_walking_speed_mps"].get<double>(), 1.2, 1e-9);
  EXPECT_NEAR(summary["max_walking_speed_mps"].get<double>(), 1.2, 1e-9);
  // Every tenth frame has nobody, which breaks the track: distance is a little below 10 m.
  EXPECT_GT(summary["distance_m"].get<double>(), 4.0);
  EXPECT_LE(summary["distance_m"].get<double>(), 10.0);
  EXPECT_NEAR(summary["full_model_fraction"].get<double>(), 0.9, 1e-9);
  EXPECT_NEAR(summary["time_per_level_s"]["5"].get<double>() + summary["time_per_level_s"]["0"].get<double>(), 10.0,
              0.05);
}

TEST(SessionStore, StoresTheFilteredSpeedAndAccelerationPerPerson) {
  const TempDir dir;
  SessionStore store(dir.path());
  const std::int64_t id = store.create({"walk", "", "", ""}, 0).id;
  std::vector<FrameRecord> records = records_of(id, 40, 20, 2);
  records[0].people[1].speed_filtered_mps = 1.25;  // frame 40: before the walking speed's window filled
  records[0].people[1].accel_filtered_mps2 = -0.5;
  store.write_frames(records);
  Database db(store.database_file());
  Statement rows(db,
                 "SELECT frame_index, person, speed_filtered_mps, accel_filtered_mps2 FROM frame_people "
                 "WHERE session_id = ? ORDER BY frame_index, person");
  rows.bind(1, id);
  int count = 0;
  for (; rows.step(); ++count) {
    const std::int64_t frame = rows.integer(0);
    const bool edited = frame == 40 && rows.integer(1) == 1;
    const double speed = rows.real(2), accel = rows.real(3);
    // NaN was stored as NULL and reads back as NaN.
    const double expected_speed = edited ? 1.25 : (frame >= 45 ? 1.2 : core::kNaN);
    const double expected_accel = edited ? -0.5 : (frame >= 50 ? 0.0 : core::kNaN);
    EXPECT_EQ(rows.is_null(2), std::isnan(expected_speed)) << frame;
    EXPECT_EQ(rows.is_null(3), std::isnan(expected_accel)) << frame;
    EXPECT_THAT(speed, ::testing::NanSensitiveDoubleEq(expected_speed)) << frame;
    EXPECT_THAT(accel, ::testing::NanSensitiveDoubleEq(expected_accel)) << frame;
  }
  EXPECT_EQ(count, 2 * 18);  // frames 49 and 59 have nobody
}

}  // namespace
}  // namespace smc::store
