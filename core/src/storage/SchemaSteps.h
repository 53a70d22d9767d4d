#pragma once

#include <QSqlDatabase>
#include <QString>
#include <QStringList>
#include <vector>

#include "turmell/storage/DatabaseConfig.h"

// The parts of the schema (Schema.h) its files share: the dialect tokens (Schema.cpp), the audit
// triggers (SchemaAudit.cpp) and the forward steps, one per version (SchemaSteps.cpp).
namespace turmell::storage::schema::detail {

// Dialect tokens in the statements: {PK}, {REAL}, {BLOB}, {NOW}.
QString dialect(QString sql, Backend backend);

// "<prefix>_x<suffix> {REAL}, <prefix>_y<suffix> {REAL}, <prefix>_z<suffix> {REAL}".
QString vectorColumns(const QString& prefix, const QString& suffix);

// The clinical tables as schema 3 audited them. Frozen: migration 3 creates the triggers of
// these (the tables added later get theirs in their own migration).
QStringList clinicalTablesOfSchema3();

// Columns of `table`, and which of them hold binary data.
struct Column {
  QString name;
  bool binary = false;
};
std::vector<Column> columnsOf(QSqlDatabase& db, const QString& table);

// SQLite: the JSON of a row (`row`: "OLD", "NEW" or "" for a plain SELECT) as the triggers
// write it into audit_log.
QString sqliteJson(const std::vector<Column>& cols, const QString& row);

// The SQLite audit trigger of one operation ("INSERT", "UPDATE", "DELETE") on `table`.
QString sqliteAuditTrigger(const QString& table, const QString& op,
                           const std::vector<Column>& cols);

// Schema 3's triggers with the baseline rows of what was there before the log existed.
QStringList sqliteAuditTriggers(QSqlDatabase& db);
QStringList postgresAuditTriggers();

// The forward steps: the statements that take a database from version N − 1 to N.
QStringList version1();
QStringList version2();
QStringList version3(QSqlDatabase& db, Backend backend);
QStringList version4(Backend backend);
QStringList version5(QSqlDatabase& db, Backend backend);
QStringList version6(QSqlDatabase& db, Backend backend);
QStringList version7(QSqlDatabase& db, Backend backend);
QStringList version8(Backend backend);
QStringList version9(QSqlDatabase& db, Backend backend);
QStringList version10(Backend backend);
QStringList version11();

}  // namespace turmell::storage::schema::detail
