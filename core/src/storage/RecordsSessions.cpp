#include "turmell/storage/ClinicalRecords.h"

#include <QSqlQuery>

#include "RecordRows.h"
#include "SqlUtil.h"

// The sessions of a patient and the anatomical registrations made in them.
namespace turmell::storage {

namespace {

const char* kSessionColumns =
    "id, patient_id, side, started_at, examiner_id, device_id, calibration_id, notes";

Session sessionFrom(const QSqlQuery& q) {
  Session s;
  s.id = q.value(0).toLongLong();
  s.patientId = q.value(1).toLongLong();
  s.side = sideFromString(q.value(2).toString()).value_or(Side::Left);
  s.startedAt = rows::fromIso(q.value(3));
  s.examinerId = sql::optInt(q.value(4));
  s.deviceId = sql::optInt(q.value(5));
  s.calibrationId = sql::optInt(q.value(6));
  s.notes = q.value(7).toString();
  return s;
}

}  // namespace

WriteResult ClinicalRecords::addSession(const Session& s) {
  WriteResult r;
  r.error = validate(s);
  if (!r.ok()) return r;
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(QStringLiteral(
            "INSERT INTO sessions (patient_id, side, started_at, examiner_id, device_id, "
            "calibration_id, notes) VALUES (?, ?, ?, ?, ?, ?, ?) RETURNING id"));
        q.addBindValue(s.patientId);
        q.addBindValue(toString(s.side));
        q.addBindValue(rows::isoDateTime(s.startedAt));
        q.addBindValue(sql::opt(s.examinerId));
        q.addBindValue(sql::opt(s.deviceId));
        q.addBindValue(sql::opt(s.calibrationId));
        q.addBindValue(sql::textOrNull(s.notes));
        if (rows::insertReturningId(q, &r.id, error)) return true;
        *error = rows::explain(*error, QStringLiteral("the session"));
        return false;
      },
      &r.error);
  return r;
}

WriteResult ClinicalRecords::updateSession(const Session& s) {
  WriteResult r{s.id, validate(s)};
  if (!r.ok()) return r;
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(QStringLiteral(
            "UPDATE sessions SET patient_id = ?, side = ?, started_at = ?, examiner_id = ?, "
            "device_id = ?, calibration_id = ?, notes = ? WHERE id = ?"));
        q.addBindValue(s.patientId);
        q.addBindValue(toString(s.side));
        q.addBindValue(rows::isoDateTime(s.startedAt));
        q.addBindValue(sql::opt(s.examinerId));
        q.addBindValue(sql::opt(s.deviceId));
        q.addBindValue(sql::opt(s.calibrationId));
        q.addBindValue(sql::textOrNull(s.notes));
        q.addBindValue(s.id);
        return sql::execOneRow(q, QStringLiteral("session %1").arg(s.id), error);
      },
      &r.error);
  return r;
}

WriteResult ClinicalRecords::removeSession(qint64 id) {
  WriteResult r{id, {}};
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(QStringLiteral("DELETE FROM sessions WHERE id = ?"));
        q.addBindValue(id);
        return sql::execOneRow(q, QStringLiteral("session %1").arg(id), error);
      },
      &r.error);
  return r;
}

std::optional<Session> ClinicalRecords::session(qint64 id) {
  m_lastReadError.clear();
  QSqlQuery q(m_db.connection());
  q.prepare(
      QStringLiteral("SELECT %1 FROM sessions WHERE id = ?").arg(QLatin1String(kSessionColumns)));
  q.addBindValue(id);
  if (!readQuery(q) || !q.next()) return std::nullopt;
  return sessionFrom(q);
}

std::vector<Session> ClinicalRecords::sessionsOfPatient(qint64 patientId) {
  m_lastReadError.clear();
  std::vector<Session> out;
  QSqlQuery q(m_db.connection());
  q.setForwardOnly(true);
  q.prepare(QStringLiteral("SELECT %1 FROM sessions WHERE patient_id = ? ORDER BY started_at "
                           "DESC, id DESC")
                .arg(QLatin1String(kSessionColumns)));
  q.addBindValue(patientId);
  if (!readQuery(q)) {
    return out;
  }
  while (q.next()) out.push_back(sessionFrom(q));
  return out;
}

WriteResult ClinicalRecords::addRegistration(const Registration& reg) {
  WriteResult r;
  if (reg.sessionId <= 0) return {0, QStringLiteral("the registration has no session")};
  if (!reg.mmp_mm.allFinite() || !reg.mlp_mm.allFinite())
    return {0, QStringLiteral("the registration points must be finite")};
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(QStringLiteral(
            "INSERT INTO registrations (session_id, frame, mmp_x_mm, mmp_y_mm, mmp_z_mm, "
            "mlp_x_mm, mlp_y_mm, mlp_z_mm, registered_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?) "
            "RETURNING id"));
        q.addBindValue(reg.sessionId);
        q.addBindValue(reg.frame);
        rows::bindVector(q, reg.mmp_mm);
        rows::bindVector(q, reg.mlp_mm);
        q.addBindValue(rows::isoDateTime(
            reg.registeredAt.isValid() ? reg.registeredAt : QDateTime::currentDateTimeUtc()));
        if (rows::insertReturningId(q, &r.id, error)) return true;
        *error = rows::explain(*error, QStringLiteral("the registration"));
        return false;
      },
      &r.error);
  return r;
}

std::vector<Registration> ClinicalRecords::registrationsOfSession(qint64 sessionId) {
  m_lastReadError.clear();
  std::vector<Registration> out;
  QSqlQuery q(m_db.connection());
  q.prepare(QStringLiteral(
      "SELECT id, session_id, frame, mmp_x_mm, mmp_y_mm, mmp_z_mm, mlp_x_mm, mlp_y_mm, mlp_z_mm, "
      "registered_at FROM registrations WHERE session_id = ? ORDER BY id"));
  q.addBindValue(sessionId);
  if (!readQuery(q)) return out;
  while (q.next()) {
    Registration r;
    r.id = q.value(0).toLongLong();
    r.sessionId = q.value(1).toLongLong();
    r.frame = q.value(2).toString();
    r.mmp_mm = rows::vectorAt(q, 3);
    r.mlp_mm = rows::vectorAt(q, 6);
    r.registeredAt = rows::fromIso(q.value(9));
    out.push_back(r);
  }
  return out;
}

}  // namespace turmell::storage
