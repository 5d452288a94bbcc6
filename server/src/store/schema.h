// The versioned database schema and its migrations. schema_version holds one row with the version; each
// migration runs in its own transaction, so a database is always at some whole version. A database newer than
// this program is refused rather than guessed at. Thread-safety: call with a connection nobody else uses.
#pragma once

#include "store/database.h"

namespace smc::store {

inline constexpr int kSchemaVersion = 3;

// The version of db (0 for a new, empty database).
int schema_version(Database& db);
// Applies the migrations from the current version up to target; throws StoreError for a newer database.
void migrate(Database& db, int target_version = kSchemaVersion);

}  // namespace smc::store
