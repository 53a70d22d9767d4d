#pragma once

#include <Eigen/Core>
#include <QDate>
#include <QDateTime>
#include <QSqlQuery>
#include <QString>
#include <QVariant>

#include "SqlUtil.h"

// The conversions and statements every entity of the clinical records uses (Records*.cpp):
// instants and dates as ISO text, vectors as three columns, INSERT ... RETURNING id, and the
// constraint failures a user can cause in words.
namespace turmell::storage::rows {

inline QVariant isoDateTime(const QDateTime& t) {
  return t.isValid() ? QVariant(t.toUTC().toString(Qt::ISODateWithMs)) : QVariant();
}

inline QDateTime fromIso(const QVariant& v) {
  if (v.isNull()) return {};
  QDateTime t = QDateTime::fromString(v.toString(), Qt::ISODateWithMs);
  if (!t.isValid()) t = QDateTime::fromString(v.toString(), Qt::ISODate);
  return t.toUTC();
}

inline QVariant isoDate(const QDate& d) {
  return d.isValid() ? QVariant(d.toString(Qt::ISODate)) : QVariant();
}

inline void bindVector(QSqlQuery& q, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) q.addBindValue(v[i]);
}

inline Eigen::Vector3d vectorAt(const QSqlQuery& q, int first) {
  return {q.value(first).toDouble(), q.value(first + 1).toDouble(), q.value(first + 2).toDouble()};
}

// INSERT ... RETURNING id (SQLite ≥ 3.35 and PostgreSQL).
inline bool insertReturningId(QSqlQuery& q, qint64* id, QString* error) {
  if (!q.exec()) {
    if (error) *error = sql::errorText(q);
    qCDebug(lcStorage) << "insert failed:" << sql::errorText(q) << q.lastQuery().left(300);
    return false;
  }
  if (!q.next()) {
    if (error) *error = QStringLiteral("no id returned");
    return false;
  }
  *id = q.value(0).toLongLong();
  q.finish();
  return true;
}

// A friendlier message for the constraint failures users can cause.
inline QString explain(const QString& message, const QString& what) {
  const QString m = message.toLower();
  if (m.contains(QLatin1String("unique")) || m.contains(QLatin1String("duplicate key")))
    return QStringLiteral("%1 already exists").arg(what);
  if (m.contains(QLatin1String("foreign key")))
    return QStringLiteral("%1 refers to a record that does not exist").arg(what);
  return message;
}

}  // namespace turmell::storage::rows
