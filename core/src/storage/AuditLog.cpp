#include "turmell/storage/AuditLog.h"

#include <QCryptographicHash>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QSqlQuery>

#include "SqlUtil.h"

namespace turmell::storage {
namespace {

// Length-prefixed fields: unambiguous whatever the texts contain.
void field(QByteArray& out, const QString& text, bool isNull = false) {
  if (isNull) {
    out += "-;";
    return;
  }
  const QByteArray bytes = text.toUtf8();
  out += QByteArray::number(bytes.size()) + ':' + bytes + ';';
}

AuditEntry entryFrom(const QSqlQuery& q) {
  AuditEntry e;
  e.id = q.value(0).toLongLong();
  if (!q.value(1).isNull()) e.chainSeq = q.value(1).toLongLong();
  e.at = q.value(2).toString();
  e.who = q.value(3).toString();
  e.table = q.value(4).toString();
  e.rowId = q.value(5).toLongLong();
  e.operation = q.value(6).toString();
  e.oldValues = q.value(7).toString();
  e.newValues = q.value(8).toString();
  e.prevHash = q.value(9).toString();
  e.hash = q.value(10).toString();
  return e;
}

const char* kColumns =
    "id, chain_seq, at, who, table_name, row_id, operation, old_values, new_values, prev_hash, "
    "hash";

}  // namespace

bool appendAuditEvent(QSqlDatabase& connection, const AuditEvent& event, QString* error) {
  QSqlQuery q(connection);
  q.prepare(QStringLiteral(
      "INSERT INTO audit_log (at, who, table_name, row_id, operation, old_values, new_values) "
      "VALUES (?, ?, ?, ?, ?, NULL, ?)"));
  q.addBindValue(sql::nowUtcText());
  q.addBindValue(event.who);
  q.addBindValue(event.table);
  q.addBindValue(event.rowId);
  q.addBindValue(event.operation);
  q.addBindValue(QString::fromUtf8(QJsonDocument(event.newValues).toJson(QJsonDocument::Compact)));
  return sql::execPrepared(q, error);
}

ActorParts parseActor(const QString& who) {
  // Database::actor: the context may contain anything, the rest is ours; match from the end.
  static const QRegularExpression form(QStringLiteral(
      "^(.*) — (?:account (\\S+) \\((\\w+)\\)|no account), OS user (.*) on (\\S*) \\(Turmell "
      "([^)]*)\\)$"));
  ActorParts parts;
  const QRegularExpressionMatch m = form.match(who);
  if (!m.hasMatch()) {
    parts.context = who;
    return parts;
  }
  parts.context = m.captured(1);
  parts.account = m.captured(2);
  parts.role = m.captured(3);
  parts.osUser = m.captured(4);
  parts.host = m.captured(5);
  parts.version = m.captured(6);
  return parts;
}

QString chainHash(const AuditEntry& e, const QString& prevHash) {
  QByteArray canonical("turmell-audit-v1;");
  field(canonical, QString::number(e.chainSeq.value_or(0)));
  field(canonical, QString::number(e.id));
  field(canonical, e.at);
  field(canonical, e.who);
  field(canonical, e.table);
  field(canonical, QString::number(e.rowId));
  field(canonical, e.operation);
  // JSON objects or NULL: never empty texts, so empty and NULL are the same here.
  field(canonical, e.oldValues, e.oldValues.isEmpty());
  field(canonical, e.newValues, e.newValues.isEmpty());
  field(canonical, prevHash, prevHash.isEmpty());
  return QString::fromLatin1(
      QCryptographicHash::hash(canonical, QCryptographicHash::Sha256).toHex());
}

ChainReport verifyAuditChain(Database& db) {
  ChainReport r;
  QSqlQuery q(db.connection());
  q.setForwardOnly(true);
  if (!q.exec(QStringLiteral("SELECT %1 FROM audit_log WHERE chain_seq IS NOT NULL ORDER BY "
                             "chain_seq")
                  .arg(QLatin1String(kColumns)))) {
    r.message = QStringLiteral("cannot read the audit log: %1").arg(sql::errorText(q));
    return r;
  }
  QString prev;
  qint64 expectedSeq = 1;
  while (q.next()) {
    AuditEntry e = entryFrom(q);
    const QString where = QStringLiteral("audit entry %1 (%2 row %3, %4)")
                              .arg(*e.chainSeq)
                              .arg(e.table)
                              .arg(e.rowId)
                              .arg(e.operation);
    if (*e.chainSeq != expectedSeq) {
      r.message = QStringLiteral("audit chain broken: entry %1 is missing").arg(expectedSeq);
      return r;
    }
    if (e.prevHash != prev) {
      r.message = QStringLiteral("audit chain broken at %1: it does not follow the entry before")
                      .arg(where);
      return r;
    }
    if (chainHash(e, prev) != e.hash) {
      r.message = QStringLiteral("audit chain broken at %1: the entry was altered").arg(where);
      return r;
    }
    prev = e.hash;
    ++expectedSeq;
    ++r.sealed;
  }
  const auto unsealed = sql::scalar(
      db.connection(), QStringLiteral("SELECT COUNT(*) FROM audit_log WHERE chain_seq IS NULL"));
  r.unsealed = unsealed ? unsealed->toLongLong() : 0;
  r.headHash = prev;
  r.ok = true;
  r.message = QStringLiteral("ok");
  return r;
}

std::vector<AuditEntry> auditEntries(Database& db, const QString& table, qint64 rowId) {
  std::vector<AuditEntry> out;
  QSqlQuery q(db.connection());
  QString where;
  if (!table.isEmpty())
    where = rowId ? " WHERE table_name = ? AND row_id = ?" : " WHERE table_name = ?";
  q.prepare(
      QStringLiteral("SELECT %1 FROM audit_log%2 ORDER BY id").arg(QLatin1String(kColumns), where));
  if (!table.isEmpty()) q.addBindValue(table);
  if (!table.isEmpty() && rowId) q.addBindValue(rowId);
  if (!q.exec()) {
    qCWarning(lcStorage) << "audit log:" << sql::errorText(q);
    return out;
  }
  while (q.next()) out.push_back(entryFrom(q));
  return out;
}

}  // namespace turmell::storage
