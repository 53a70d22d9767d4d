#include "turmell/storage/ServerRoles.h"

#include <QRegularExpression>
#include <QSqlQuery>

#include "storage/SqlUtil.h"

namespace turmell::storage {
namespace {

// Tables the application reads and never writes after the migration that made them.
const QStringList& readOnlyTables() {
  static const QStringList t{QStringLiteral("turmell_schema"), QStringLiteral("units"),
                             QStringLiteral("secrets")};
  return t;
}

bool run(QSqlDatabase& db, const QString& statement, ServerGrantReport* report) {
  QString error;
  if (sql::exec(db, statement, &error)) return true;
  report->message = QStringLiteral("%1 failed: %2").arg(statement.left(80), error);
  return false;
}

}  // namespace

ServerGrantReport grantApplicationRole(Database& database, const QString& role) {
  ServerGrantReport report;
  if (database.backend() != Backend::Postgres) {
    report.message = QStringLiteral("roles are a PostgreSQL server's: %1 is an SQLite file")
                         .arg(database.config().describe());
    return report;
  }
  static const QRegularExpression identifier(QStringLiteral("^[a-z_][a-z0-9_]*$"));
  if (!identifier.match(role).hasMatch()) {
    report.message =
        QStringLiteral("role \"%1\" must be a lower-case identifier (letters, digits, _)")
            .arg(role);
    return report;
  }
  QSqlDatabase& db = database.connection();
  QSqlQuery q(db);
  q.prepare(
      QStringLiteral("SELECT rolsuper, rolname = current_user FROM pg_roles WHERE rolname = ?"));
  q.addBindValue(role);
  QString error;
  if (!sql::execPrepared(q, &error)) {
    report.message = QStringLiteral("cannot read the server's roles: %1").arg(error);
    return report;
  }
  if (!q.next()) {
    report.message = QStringLiteral(
                         "role \"%1\" does not exist on the server: an administrator creates it "
                         "first (CREATE ROLE %1 LOGIN PASSWORD '…')")
                         .arg(role);
    return report;
  }
  if (q.value(1).toBool()) {
    report.message = QStringLiteral(
                         "role \"%1\" is the one connected, the tables' owner: the application "
                         "needs a role of its own that owns nothing")
                         .arg(role);
    return report;
  }
  if (q.value(0).toBool()) {
    report.message =
        QStringLiteral("role \"%1\" is a superuser, which no grant can limit").arg(role);
    return report;
  }
  const auto schemaName = sql::scalar(db, QStringLiteral("SELECT current_schema()"), &error);
  if (!schemaName || schemaName->toString().isEmpty()) {
    report.message = QStringLiteral("no current schema: %1").arg(error);
    return report;
  }
  const QString schema = schemaName->toString();
  QSqlQuery tables(db);
  tables.prepare(QStringLiteral(
      "SELECT c.relname, pg_get_userbyid(c.relowner) = current_user FROM pg_class c JOIN "
      "pg_namespace n ON n.oid = c.relnamespace WHERE n.nspname = ? AND c.relkind = 'r' "
      "ORDER BY c.relname"));
  tables.addBindValue(schema);
  if (!sql::execPrepared(tables, &error)) {
    report.message = QStringLiteral("cannot list the tables of schema %1: %2").arg(schema, error);
    return report;
  }
  QStringList all;
  while (tables.next()) {
    if (!tables.value(1).toBool()) {
      report.message = QStringLiteral(
                           "table %1 is not owned by the role connected: connect as "
                           "the tables' owner to grant")
                           .arg(tables.value(0).toString());
      return report;
    }
    all << tables.value(0).toString();
  }
  if (!all.contains(QStringLiteral("audit_log"))) {
    report.message = QStringLiteral("schema %1 holds no Turmell tables").arg(schema);
    return report;
  }

  // One transaction: a failed grant leaves the role's privileges as they were.
  if (!run(db, QStringLiteral("BEGIN"), &report)) return report;
  const auto fail = [&]() {
    sql::exec(db, QStringLiteral("ROLLBACK"), nullptr);
    return report;
  };
  QStringList statements{
      QStringLiteral("REVOKE ALL ON ALL TABLES IN SCHEMA %1 FROM %2"),
      QStringLiteral("REVOKE ALL ON ALL SEQUENCES IN SCHEMA %1 FROM %2"),
      QStringLiteral("REVOKE CREATE ON SCHEMA %1 FROM %2"),
      QStringLiteral("GRANT USAGE ON SCHEMA %1 TO %2"),
      QStringLiteral("GRANT USAGE, SELECT ON ALL SEQUENCES IN SCHEMA %1 TO %2"),
  };
  for (const QString& s : statements)
    if (!run(db, s.arg(schema, role), &report)) return fail();
  for (const QString& table : all) {
    QString grant;
    if (table == QLatin1String("audit_log")) {
      grant = QStringLiteral(
          "GRANT SELECT, INSERT, UPDATE (chain_seq, prev_hash, hash) ON %1.%2 TO %3");
      report.auditLog = table;
    } else if (readOnlyTables().contains(table)) {
      grant = QStringLiteral("GRANT SELECT ON %1.%2 TO %3");
      report.readOnly << table;
    } else {
      grant = QStringLiteral("GRANT SELECT, INSERT, UPDATE, DELETE ON %1.%2 TO %3");
      report.readWrite << table;
    }
    if (!run(db, grant.arg(schema, table, role), &report)) return fail();
  }
  const auto sequences = sql::scalar(
      db,
      QStringLiteral("SELECT count(*) FROM pg_class c JOIN pg_namespace n ON n.oid = "
                     "c.relnamespace WHERE n.nspname = current_schema() AND c.relkind = 'S'"),
      &error);
  report.sequences = sequences ? sequences->toInt() : 0;
  if (!run(db, QStringLiteral("COMMIT"), &report)) return fail();
  report.ok = true;
  qCInfo(lcStorage) << "granted role" << role << "the application's privileges on schema" << schema
                    << ":" << report.readWrite.size() << "tables read-write,"
                    << report.readOnly.size() << "read-only, the audit log append and seal";
  return report;
}

}  // namespace turmell::storage
