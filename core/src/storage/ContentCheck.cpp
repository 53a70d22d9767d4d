#include "turmell/storage/ContentCheck.h"

#include <QCryptographicHash>
#include <QSqlField>
#include <QSqlQuery>
#include <QSqlRecord>
#include <algorithm>
#include <map>

#include "Schema.h"
#include "SqlUtil.h"

namespace turmell::storage {
namespace {

// One value, tagged with its type so that 1, 1.0 and "1" differ.
void addValue(QCryptographicHash& h, const QVariant& v) {
  if (v.isNull()) {
    h.addData(QByteArrayView("n;"));
    return;
  }
  switch (v.typeId()) {
    case QMetaType::Int:
    case QMetaType::LongLong:
    case QMetaType::UInt:
    case QMetaType::ULongLong:
    case QMetaType::Bool:
      h.addData(QByteArray("i") + QByteArray::number(v.toLongLong()) + ';');
      return;
    case QMetaType::Double:
    case QMetaType::Float:
      h.addData(QByteArray("d") + QByteArray::number(v.toDouble(), 'g', 17) + ';');
      return;
    case QMetaType::QByteArray: {
      const QByteArray b = v.toByteArray();
      h.addData(QByteArray("b") + QByteArray::number(b.size()) + ':');
      h.addData(b);
      h.addData(QByteArrayView(";"));
      return;
    }
    default: {
      const QByteArray s = v.toString().toUtf8();
      h.addData(QByteArray("s") + QByteArray::number(s.size()) + ':');
      h.addData(s);
      h.addData(QByteArrayView(";"));
      return;
    }
  }
}

bool addRows(QCryptographicHash& h, QSqlDatabase& c, const QString& table, qint64 trialId,
             QString* error) {
  QSqlQuery q(c);
  q.setForwardOnly(true);
  q.prepare(QStringLiteral("SELECT * FROM %1 WHERE trial_id = ? ORDER BY id").arg(table));
  q.addBindValue(trialId);
  if (!sql::execPrepared(q, error)) return false;
  const QSqlRecord record = q.record();
  // Columns by name, so that the digest does not depend on the order a migration left them in.
  std::vector<int> order(static_cast<std::size_t>(record.count()));
  for (int i = 0; i < record.count(); ++i) order[static_cast<std::size_t>(i)] = i;
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return record.fieldName(a) < record.fieldName(b); });
  h.addData(table.toUtf8() + '\n');
  while (q.next()) {
    for (int i : order) {
      h.addData(record.fieldName(i).toUtf8() + '=');
      addValue(h, q.value(i));
    }
    h.addData(QByteArrayView("\n"));
  }
  return true;
}

struct Latest {
  QString operation;
  QString newValues;
};

}  // namespace

QString trialSamplesDigest(QSqlDatabase& connection, qint64 trialId, QString* error) {
  QCryptographicHash h(QCryptographicHash::Sha256);
  for (const QString& table : schema::measurementTables())
    if (!addRows(h, connection, table, trialId, error)) return {};
  return QString::fromLatin1(h.result().toHex());
}

namespace {

// One snapshot for the whole check, so that a write committed meanwhile (the application keeps
// working) cannot look like a row without its entry: SQLite holds a deferred transaction's read
// snapshot from its first read; PostgreSQL needs REPEATABLE READ for that. Rolled back at the
// end (nothing is written). Inside a caller's transaction the check runs in that one.
class ReadSnapshot {
 public:
  ReadSnapshot(QSqlDatabase& c, Backend backend) : m_c(c) {
    m_open = sql::exec(c,
                       backend == Backend::Postgres
                           ? QStringLiteral("BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY")
                           : QStringLiteral("BEGIN"),
                       nullptr);
  }
  ~ReadSnapshot() {
    if (m_open) sql::exec(m_c, QStringLiteral("ROLLBACK"), nullptr);
  }
  ReadSnapshot(const ReadSnapshot&) = delete;
  ReadSnapshot& operator=(const ReadSnapshot&) = delete;

 private:
  QSqlDatabase& m_c;
  bool m_open = false;
};

}  // namespace

ContentReport checkContent(Database& db) {
  ContentReport out;
  QSqlDatabase& c = db.connection();
  const Backend backend = db.config().backend;
  const ReadSnapshot snapshot(c, backend);

  // The latest entry of every audited row, and the changes made outside the application.
  std::map<std::pair<QString, qint64>, Latest> latest;
  {
    QSqlQuery q(c);
    q.setForwardOnly(true);
    if (!q.exec(QStringLiteral("SELECT id, at, who, table_name, row_id, operation, new_values "
                               "FROM audit_log ORDER BY id"))) {
      out.error = QStringLiteral("cannot read the audit log: %1").arg(sql::errorText(q));
      return out;
    }
    const QStringList content = schema::contentTables(db.schemaVersion());
    while (q.next()) {
      const QString table = q.value(3).toString();
      const qint64 row = q.value(4).toLongLong();
      const QString op = q.value(5).toString();
      const QString who = q.value(2).toString();
      if (who.startsWith(QLatin1String("direct SQL")))
        out.directSql.push_back(
            {q.value(0).toLongLong(), q.value(1).toString(), who, table, row, op});
      // Only row changes count; the rest are events that change no row: exports, printed
      // reports, reads of patient data, failed sign-ins.
      const bool rowChange = op == QLatin1String("INSERT") || op == QLatin1String("UPDATE") ||
                             op == QLatin1String("DELETE") || op == QLatin1String("BASELINE");
      if (!rowChange || !content.contains(table)) continue;
      latest[{table, row}] = Latest{op, q.value(6).toString()};
    }
  }

  for (const QString& table : schema::contentTables(db.schemaVersion())) {
    std::map<qint64, QString> rows;
    {
      QSqlQuery q(c);
      q.setForwardOnly(true);
      if (!q.exec(QStringLiteral("SELECT id, %1 FROM %2 ORDER BY id")
                      .arg(schema::rowJsonSql(c, backend, table), table))) {
        out.error = QStringLiteral("cannot read %1: %2").arg(table, sql::errorText(q));
        return out;
      }
      while (q.next()) rows[q.value(0).toLongLong()] = q.value(1).toString();
    }
    for (const auto& [id, json] : rows) {
      ++out.rowsChecked;
      const auto it = latest.find({table, id});
      if (it == latest.end() || it->second.operation == QLatin1String("DELETE")) {
        out.mismatches.push_back(
            {table, id, QStringLiteral("inserted"),
             QStringLiteral("%1 %2 is in the records but no audit entry created it")
                 .arg(table)
                 .arg(id)});
      } else if (it->second.newValues != json) {
        out.mismatches.push_back({table, id, QStringLiteral("changed"),
                                  QStringLiteral("%1 %2 differs from its last audit entry (%3)")
                                      .arg(table)
                                      .arg(id)
                                      .arg(it->second.operation)});
      }
    }
    for (const auto& [key, entry] : latest) {
      if (key.first != table || entry.operation == QLatin1String("DELETE")) continue;
      if (rows.count(key.second) == 0)
        out.mismatches.push_back({table, key.second, QStringLiteral("deleted"),
                                  QStringLiteral("%1 %2 is gone but no audit entry deleted it")
                                      .arg(table)
                                      .arg(key.second)});
    }
  }

  // The sealed trials' samples.
  std::vector<std::pair<qint64, QString>> sealed;
  {
    QSqlQuery q(c);
    q.setForwardOnly(true);
    if (!q.exec(QStringLiteral("SELECT id, samples_sha256 FROM trials ORDER BY id"))) {
      out.error = QStringLiteral("cannot read the trials: %1").arg(sql::errorText(q));
      return out;
    }
    while (q.next()) {
      if (q.value(1).isNull())
        ++out.trialsUnsealed;
      else
        sealed.emplace_back(q.value(0).toLongLong(), q.value(1).toString());
    }
  }
  for (const auto& [id, digest] : sealed) {
    QString error;
    const QString now = trialSamplesDigest(c, id, &error);
    if (now.isEmpty()) {
      out.error = QStringLiteral("cannot read the samples of trial %1: %2").arg(id).arg(error);
      return out;
    }
    ++out.trialsSealed;
    if (now != digest)
      out.mismatches.push_back(
          {QStringLiteral("trials"), id, QStringLiteral("samples_changed"),
           QStringLiteral("the samples or poses of trial %1 differ from those it was sealed with")
               .arg(id)});
  }
  out.ok = out.mismatches.empty() && out.directSql.empty();
  return out;
}

}  // namespace turmell::storage
