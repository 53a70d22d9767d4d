#pragma once

#include <QSqlDatabase>
#include <QString>
#include <QStringList>

#include "turmell/storage/DatabaseConfig.h"

// The schema and its forward migrations, in both SQL dialects. Private to the storage area.
namespace turmell::storage::schema {

// Tables whose every insert/update/delete is audited.
const QStringList& clinicalTables();
// Measurement tables: append-only data; only their updates and deletes are audited.
const QStringList& measurementTables();

// Tables every database at `version` has.
QStringList requiredTables(int version);

// The schema version stored in the database: PRAGMA user_version (SQLite) or the turmell_schema
// row (PostgreSQL). -1 if it cannot be read.
int storedVersion(QSqlDatabase& db, Backend backend, QString* error);

// Migrates from `from` to `to` (from < to ≤ kSchemaVersion), one transaction per step; on
// failure the database stays at the last completed step.
bool migrate(QSqlDatabase& db, Backend backend, int from, int to, QString* error);

// The tables present in the database (current schema on PostgreSQL).
QStringList existingTables(QSqlDatabase& db, Backend backend);

}  // namespace turmell::storage::schema
