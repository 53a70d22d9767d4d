#pragma once

#include <QSqlDatabase>
#include <QString>
#include <QStringList>

#include "turmell/storage/DatabaseConfig.h"

// The schema and its forward migrations, in both SQL dialects. Private to the storage area.
namespace turmell::storage::schema {

// Tables whose every insert/update/delete is audited.
const QStringList& clinicalTables();
// Every table whose rows the audit log records in full (clinical tables and the calibrations'
// points and IMU checks): the rows `db check` compares with their latest audit entry.
const QStringList& contentTables();
// The content tables a database at schema `version` has (`db check` of an older file).
QStringList contentTables(int version);
// The SQL expression, over a SELECT ... FROM `table`, that gives a row's JSON exactly as the
// table's audit trigger writes it into audit_log.new_values.
QString rowJsonSql(QSqlDatabase& db, Backend backend, const QString& table);
// Measurement tables: append-only data; only their updates and deletes are audited.
const QStringList& measurementTables();

// The samples table's measurement columns as schema version 1 created them, never changed (a new
// column is a migration): the seven wire counts (count_0 … count_6) and both IMUs' accelerations
// and rates (imu1_ax_mps2 … imu2_gz_dps), in the order RawSample holds them. The one list the
// table's definition, its units, the capture's insert and the samples' read are written from.
const QStringList& sampleCountColumns();
const QStringList& sampleImuColumns();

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
