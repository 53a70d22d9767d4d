#pragma once

#include <QDateTime>
#include <QLoggingCategory>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>
#include <QVariant>
#include <optional>

Q_DECLARE_LOGGING_CATEGORY(lcStorage)

// Small helpers over Qt SQL used throughout the storage area.
namespace turmell::storage::sql {

inline QString errorText(const QSqlError& e) {
  QString t = e.databaseText().trimmed();
  if (t.isEmpty()) t = e.text().trimmed();
  if (t.isEmpty()) t = e.driverText().trimmed();
  t.replace(QLatin1Char('\n'), QLatin1Char(' '));
  return t;
}

inline QString errorText(const QSqlQuery& q) { return errorText(q.lastError()); }

// Executes one statement without parameters.
inline bool exec(QSqlDatabase& db, const QString& statement, QString* error) {
  QSqlQuery q(db);
  if (q.exec(statement)) return true;
  if (error) *error = errorText(q);
  qCWarning(lcStorage) << "statement failed:" << errorText(q) << statement.left(200);
  return false;
}

inline bool execPrepared(QSqlQuery& q, QString* error) {
  if (q.exec()) return true;
  if (error) *error = errorText(q);
  qCDebug(lcStorage) << "statement failed:" << errorText(q) << q.lastQuery().left(200);
  return false;
}

// After an UPDATE or DELETE of one row by its id: true when exactly one row was affected, else
// `error` says "<what> does not exist" (what: "patient 12").
inline bool oneRowAffected(const QSqlQuery& q, const QString& what, QString* error) {
  if (q.numRowsAffected() == 1) return true;
  if (error) *error = QStringLiteral("%1 does not exist").arg(what);
  return false;
}

// Executes a prepared UPDATE or DELETE of one row: the statement's error, or oneRowAffected's.
inline bool execOneRow(QSqlQuery& q, const QString& what, QString* error) {
  return execPrepared(q, error) && oneRowAffected(q, what, error);
}

// A single value from a query without parameters, or no value.
inline std::optional<QVariant> scalar(QSqlDatabase& db, const QString& statement,
                                      QString* error = nullptr) {
  QSqlQuery q(db);
  if (!q.exec(statement)) {
    if (error) *error = errorText(q);
    return std::nullopt;
  }
  if (!q.next()) return QVariant();
  return q.value(0);
}

template <class T>
QVariant opt(const std::optional<T>& v) {
  return v ? QVariant::fromValue(*v) : QVariant();
}

inline std::optional<double> optDouble(const QVariant& v) {
  if (v.isNull()) return std::nullopt;
  return v.toDouble();
}

inline std::optional<qint64> optInt(const QVariant& v) {
  if (v.isNull()) return std::nullopt;
  return v.toLongLong();
}

// An instant, in UTC, in the audit triggers' format ("2026-12-21T10:31:30.123Z", ms).
inline QString utcText(const QDateTime& t) {
  return t.toUTC().toString(QStringLiteral("yyyy-MM-ddTHH:mm:ss.zzzZ"));
}

// Now, in that format.
inline QString nowUtcText() { return utcText(QDateTime::currentDateTimeUtc()); }

// Text or NULL for an empty string.
inline QVariant textOrNull(const QString& s) { return s.isEmpty() ? QVariant() : QVariant(s); }

}  // namespace turmell::storage::sql
