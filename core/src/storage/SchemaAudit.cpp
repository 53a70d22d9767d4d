#include "Schema.h"

#include <QSqlQuery>
#include <QSqlRecord>
#include <algorithm>
#include <vector>

#include "SchemaSteps.h"
#include "SqlUtil.h"
#include "turmell/storage/Database.h"

// The audit log's triggers in both dialects, and the SQL of a row's JSON as they write it.
namespace turmell::storage::schema {

namespace detail {

namespace {

// SQLite's json_object takes at most SQLITE_MAX_FUNCTION_ARG (127 by default) arguments: a table
// of more than kJsonColumns columns gets one object per chunk, joined as text into one object
// ("{a}" and "{b}" become "{a,b}"). 60 keeps every trigger of schemas 1–6 (results had 59
// columns) exactly as those versions wrote it.
constexpr std::size_t kJsonColumns = 60;

const QString kSqliteActor =
    QStringLiteral("COALESCE((SELECT who FROM audit_actor WHERE id = 1), 'direct SQL')");

}  // namespace

std::vector<Column> columnsOf(QSqlDatabase& db, const QString& table) {
  std::vector<Column> cols;
  QSqlQuery q(db);
  q.exec(QStringLiteral("PRAGMA table_info(%1)").arg(table));
  while (q.next())
    cols.push_back({q.value(1).toString(), q.value(2).toString().compare(
                                               QLatin1String("BLOB"), Qt::CaseInsensitive) == 0});
  return cols;
}

QString sqliteJson(const std::vector<Column>& cols, const QString& row) {
  QStringList objects;
  for (std::size_t start = 0; start < cols.size(); start += kJsonColumns) {
    QStringList parts;
    for (std::size_t i = start; i < std::min(cols.size(), start + kJsonColumns); ++i) {
      const Column& c = cols[i];
      const QString value = row.isEmpty() ? c.name : row + QLatin1Char('.') + c.name;
      parts << QStringLiteral("'%1', %2")
                   .arg(c.name, c.binary ? QStringLiteral("hex(%1)").arg(value) : value);
    }
    objects << QStringLiteral("json_object(%1)").arg(parts.join(QStringLiteral(", ")));
  }
  if (objects.size() <= 1) return objects.value(0, QStringLiteral("json_object()"));
  // All but the last lose their closing brace, all but the first their opening one.
  QString joined;
  for (qsizetype i = 0; i < objects.size(); ++i) {
    QString part = objects[i];
    if (i > 0) part = QStringLiteral("substr(%1, 2)").arg(part);
    if (i + 1 < objects.size()) part = QStringLiteral("substr(%1, 1, length(%1) - 1)").arg(part);
    if (!joined.isEmpty()) joined += QStringLiteral(" || ',' || ");
    joined += part;
  }
  return joined;
}

// The SQLite audit trigger of one operation ("INSERT", "UPDATE", "DELETE") on `table`.
QString sqliteAuditTrigger(const QString& table, const QString& op,
                           const std::vector<Column>& cols) {
  const bool hasOld = op != QLatin1String("INSERT");
  const bool hasNew = op != QLatin1String("DELETE");
  return QStringLiteral(
             "CREATE TRIGGER audit_%1_%2 AFTER %3 ON %1 BEGIN INSERT INTO audit_log (at, who, "
             "table_name, row_id, operation, old_values, new_values) VALUES ({NOW}, %4, '%1', "
             "%5.id, '%3', %6, %7); END")
      .arg(table, op.toLower(), op, kSqliteActor,
           hasNew ? QStringLiteral("NEW") : QStringLiteral("OLD"),
           hasOld ? sqliteJson(cols, QStringLiteral("OLD")) : QStringLiteral("NULL"),
           hasNew ? sqliteJson(cols, QStringLiteral("NEW")) : QStringLiteral("NULL"));
}

QStringList sqliteAuditTriggers(QSqlDatabase& db) {
  QStringList s;
  auto trigger = [&](const QString& table, const QString& op, const std::vector<Column>& cols) {
    s << sqliteAuditTrigger(table, op, cols);
  };
  for (const QString& t : clinicalTablesOfSchema3()) {
    const auto cols = columnsOf(db, t);
    for (const char* op : {"INSERT", "UPDATE", "DELETE"}) trigger(t, QLatin1String(op), cols);
    // What was there before the log existed.
    s << QStringLiteral(
             "INSERT INTO audit_log (at, who, table_name, row_id, operation, old_values, "
             "new_values) SELECT {NOW}, 'schema migration', '%1', id, 'BASELINE', NULL, %2 FROM "
             "%1 ORDER BY id")
             .arg(t, sqliteJson(cols, QString()));
  }
  for (const QString& t : measurementTables()) {
    const auto cols = columnsOf(db, t);
    for (const char* op : {"UPDATE", "DELETE"}) trigger(t, QLatin1String(op), cols);
  }
  return s;
}

QStringList postgresAuditTriggers() {
  QStringList s{QStringLiteral(
      "CREATE OR REPLACE FUNCTION turmell_audit() RETURNS trigger LANGUAGE plpgsql AS $$ "
      "DECLARE actor TEXT := COALESCE(NULLIF(current_setting('turmell.actor', true), ''), "
      "'direct SQL (' || session_user || ')'); "
      "BEGIN "
      "IF TG_OP = 'DELETE' THEN "
      "INSERT INTO audit_log (at, who, table_name, row_id, operation, old_values, new_values) "
      "VALUES ({NOW}, actor, TG_TABLE_NAME, OLD.id, TG_OP, row_to_json(OLD)::text, NULL); "
      "RETURN OLD; "
      "ELSIF TG_OP = 'UPDATE' THEN "
      "INSERT INTO audit_log (at, who, table_name, row_id, operation, old_values, new_values) "
      "VALUES ({NOW}, actor, TG_TABLE_NAME, NEW.id, TG_OP, row_to_json(OLD)::text, "
      "row_to_json(NEW)::text); "
      "RETURN NEW; "
      "ELSE "
      "INSERT INTO audit_log (at, who, table_name, row_id, operation, old_values, new_values) "
      "VALUES ({NOW}, actor, TG_TABLE_NAME, NEW.id, TG_OP, NULL, row_to_json(NEW)::text); "
      "RETURN NEW; "
      "END IF; "
      "END $$")};
  for (const QString& t : clinicalTablesOfSchema3()) {
    s << QStringLiteral(
             "CREATE TRIGGER audit_%1 AFTER INSERT OR UPDATE OR DELETE ON %1 FOR EACH ROW "
             "EXECUTE FUNCTION turmell_audit()")
             .arg(t);
    s << QStringLiteral(
             "INSERT INTO audit_log (at, who, table_name, row_id, operation, old_values, "
             "new_values) SELECT {NOW}, 'schema migration', '%1', id, 'BASELINE', NULL, "
             "row_to_json(%1)::text FROM %1 ORDER BY id")
             .arg(t);
  }
  for (const QString& t : measurementTables())
    s << QStringLiteral(
             "CREATE TRIGGER audit_%1 AFTER UPDATE OR DELETE ON %1 FOR EACH ROW EXECUTE "
             "FUNCTION turmell_audit()")
             .arg(t);
  return s;
}

}  // namespace detail

QString rowJsonSql(QSqlDatabase& db, Backend backend, const QString& table) {
  if (backend == Backend::Postgres) return QStringLiteral("row_to_json(%1)::text").arg(table);
  return detail::sqliteJson(detail::columnsOf(db, table), QString());
}

}  // namespace turmell::storage::schema
