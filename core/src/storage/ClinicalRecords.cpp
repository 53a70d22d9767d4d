#include "turmell/storage/ClinicalRecords.h"

#include <QCoreApplication>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QSysInfo>

#include "Schema.h"
#include "SqlUtil.h"
#include "turmell/io/Text.h"
#include "turmell/storage/SearchText.h"

#ifdef Q_OS_UNIX
#include <unistd.h>
#endif

namespace turmell::storage {
namespace {

QVariant isoDateTime(const QDateTime& t) {
  return t.isValid() ? QVariant(t.toUTC().toString(Qt::ISODateWithMs)) : QVariant();
}

QDateTime fromIso(const QVariant& v) {
  if (v.isNull()) return {};
  QDateTime t = QDateTime::fromString(v.toString(), Qt::ISODateWithMs);
  if (!t.isValid()) t = QDateTime::fromString(v.toString(), Qt::ISODate);
  return t.toUTC();
}

QVariant isoDate(const QDate& d) {
  return d.isValid() ? QVariant(d.toString(Qt::ISODate)) : QVariant();
}

void bindVector(QSqlQuery& q, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) q.addBindValue(v[i]);
}

Eigen::Vector3d vectorAt(const QSqlQuery& q, int first) {
  return {q.value(first).toDouble(), q.value(first + 1).toDouble(), q.value(first + 2).toDouble()};
}

// INSERT ... RETURNING id (SQLite ≥ 3.35 and PostgreSQL).
bool insertReturningId(QSqlQuery& q, qint64* id, QString* error) {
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
QString explain(const QString& message, const QString& what) {
  const QString m = message.toLower();
  if (m.contains(QLatin1String("unique")) || m.contains(QLatin1String("duplicate key")))
    return QStringLiteral("%1 already exists").arg(what);
  if (m.contains(QLatin1String("foreign key")))
    return QStringLiteral("%1 refers to a record that does not exist").arg(what);
  return message;
}

const char* kPatientColumns =
    "id, identifier, name, birth_date, sex, height_mm, weight_kg, notes, diagnosis, "
    "involved_side, archived_at";

Patient patientFrom(const QSqlQuery& q) {
  Patient p;
  p.id = q.value(0).toLongLong();
  p.identifier = q.value(1).toString();
  p.name = q.value(2).toString();
  if (!q.value(3).isNull()) p.birthDate = QDate::fromString(q.value(3).toString(), Qt::ISODate);
  p.sex = sexFromString(q.value(4).toString()).value_or(Sex::Unknown);
  p.height_mm = sql::optDouble(q.value(5));
  p.weight_kg = sql::optDouble(q.value(6));
  p.notes = q.value(7).toString();
  p.diagnosis = q.value(8).toString();
  if (!q.value(9).isNull()) p.involvedSide = sideFromString(q.value(9).toString());
  if (!q.value(10).isNull()) p.archivedAt = fromIso(q.value(10));
  return p;
}

void bindPatient(QSqlQuery& q, const Patient& p) {
  q.addBindValue(p.identifier);
  q.addBindValue(p.name.trimmed());
  q.addBindValue(isoDate(p.birthDate));
  q.addBindValue(toString(p.sex));
  q.addBindValue(sql::opt(p.height_mm));
  q.addBindValue(sql::opt(p.weight_kg));
  q.addBindValue(sql::textOrNull(p.notes));
  q.addBindValue(sql::textOrNull(p.diagnosis));
  q.addBindValue(p.involvedSide ? QVariant(toString(*p.involvedSide)) : QVariant());
}

const char* kSessionColumns =
    "id, patient_id, side, started_at, examiner_id, device_id, calibration_id, notes";

Session sessionFrom(const QSqlQuery& q) {
  Session s;
  s.id = q.value(0).toLongLong();
  s.patientId = q.value(1).toLongLong();
  s.side = sideFromString(q.value(2).toString()).value_or(Side::Left);
  s.startedAt = fromIso(q.value(3));
  s.examinerId = sql::optInt(q.value(4));
  s.deviceId = sql::optInt(q.value(5));
  s.calibrationId = sql::optInt(q.value(6));
  s.notes = q.value(7).toString();
  return s;
}

const char* kTrialColumns =
    "id, session_id, kind, started_at_ms, ended_at_ms, status, sample_count, notes, excluded, "
    "exclusion_reason";

Trial trialFrom(const QSqlQuery& q) {
  Trial t;
  t.id = q.value(0).toLongLong();
  t.sessionId = q.value(1).toLongLong();
  t.kind = trialKindFromString(q.value(2).toString()).value_or(TrialKind::Neutral);
  t.startedAt_ms = q.value(3).toLongLong();
  t.endedAt_ms = sql::optInt(q.value(4));
  t.status = trialStatusFromString(q.value(5).toString()).value_or(TrialStatus::Recording);
  t.sampleCount = q.value(6).toLongLong();
  t.notes = q.value(7).toString();
  t.excluded = q.value(8).toInt() != 0;
  t.exclusionReason = q.value(9).toString();
  return t;
}

qint64 processId() {
#ifdef Q_OS_UNIX
  return static_cast<qint64>(::getpid());
#else
  return QCoreApplication::applicationPid();
#endif
}

}  // namespace

// ---- patients -----------------------------------------------------------------------------

bool ClinicalRecords::readQuery(QSqlQuery& q) {
  if (q.exec()) return true;
  m_lastReadError = sql::errorText(q);
  return false;
}

bool ClinicalRecords::readQuery(QSqlQuery& q, const QString& statement) {
  if (q.exec(statement)) return true;
  m_lastReadError = sql::errorText(q);
  return false;
}

WriteResult ClinicalRecords::addPatient(const Patient& p) {
  WriteResult r;
  r.error = validate(p);
  if (!r.ok()) return r;
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(QStringLiteral(
            "INSERT INTO patients (identifier, name, birth_date, sex, height_mm, weight_kg, "
            "notes, diagnosis, involved_side) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?) RETURNING id"));
        bindPatient(q, p);
        if (insertReturningId(q, &r.id, error)) return true;
        *error =
            explain(*error, QStringLiteral("a patient with identifier \"%1\"").arg(p.identifier));
        return false;
      },
      &r.error);
  return r;
}

WriteResult ClinicalRecords::updatePatient(const Patient& p) {
  WriteResult r{p.id, validate(p)};
  if (!r.ok()) return r;
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(QStringLiteral(
            "UPDATE patients SET identifier = ?, name = ?, birth_date = ?, sex = ?, height_mm = "
            "?, weight_kg = ?, notes = ?, diagnosis = ?, involved_side = ? WHERE id = ?"));
        bindPatient(q, p);
        q.addBindValue(p.id);
        if (!sql::execPrepared(q, error)) {
          *error =
              explain(*error, QStringLiteral("a patient with identifier \"%1\"").arg(p.identifier));
          return false;
        }
        if (q.numRowsAffected() != 1) {
          *error = QStringLiteral("patient %1 does not exist").arg(p.id);
          return false;
        }
        return true;
      },
      &r.error);
  return r;
}

WriteResult ClinicalRecords::removePatient(qint64 id) {
  WriteResult r{id, {}};
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        // Counted in the same transaction as the delete: a session added meanwhile by another
        // process cannot be deleted with the patient.
        QSqlQuery count(db);
        count.prepare(QStringLiteral("SELECT COUNT(*) FROM sessions WHERE patient_id = ?"));
        count.addBindValue(id);
        if (!sql::execPrepared(count, error) || !count.next()) return false;
        if (const qint64 n = count.value(0).toLongLong(); n > 0) {
          *error = QStringLiteral(
                       "patient %1 has %2 session(s) and is not deleted: archive the patient "
                       "instead (their records are kept)")
                       .arg(id)
                       .arg(n);
          return false;
        }
        QSqlQuery q(db);
        q.prepare(QStringLiteral("DELETE FROM patients WHERE id = ?"));
        q.addBindValue(id);
        if (!sql::execPrepared(q, error)) return false;
        if (q.numRowsAffected() != 1) {
          *error = QStringLiteral("patient %1 does not exist").arg(id);
          return false;
        }
        return true;
      },
      &r.error);
  return r;
}

WriteResult ClinicalRecords::archivePatient(qint64 id, bool archived) {
  WriteResult r{id, {}};
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(QStringLiteral("UPDATE patients SET archived_at = ? WHERE id = ?"));
        q.addBindValue(archived ? isoDateTime(QDateTime::currentDateTimeUtc()) : QVariant());
        q.addBindValue(id);
        if (!sql::execPrepared(q, error)) return false;
        if (q.numRowsAffected() != 1) {
          *error = QStringLiteral("patient %1 does not exist").arg(id);
          return false;
        }
        return true;
      },
      &r.error);
  return r;
}

std::optional<Patient> ClinicalRecords::patient(qint64 id) {
  m_lastReadError.clear();
  QSqlQuery q(m_db.connection());
  q.prepare(
      QStringLiteral("SELECT %1 FROM patients WHERE id = ?").arg(QLatin1String(kPatientColumns)));
  q.addBindValue(id);
  if (!readQuery(q)) {
    return std::nullopt;
  }
  if (!q.next()) return std::nullopt;
  return patientFrom(q);
}

std::optional<Patient> ClinicalRecords::patientByIdentifier(const QString& identifier) {
  m_lastReadError.clear();
  QSqlQuery q(m_db.connection());
  q.prepare(QStringLiteral("SELECT %1 FROM patients WHERE identifier = ?")
                .arg(QLatin1String(kPatientColumns)));
  q.addBindValue(identifier);
  if (!readQuery(q)) {
    return std::nullopt;
  }
  if (!q.next()) return std::nullopt;
  return patientFrom(q);
}

std::vector<Patient> ClinicalRecords::patients(const QString& search) {
  m_lastReadError.clear();
  std::vector<Patient> out;
  QSqlQuery q(m_db.connection());
  q.setForwardOnly(true);
  q.prepare(QStringLiteral("SELECT %1 FROM patients ORDER BY name, id")
                .arg(QLatin1String(kPatientColumns)));
  if (!readQuery(q)) {
    qCWarning(lcStorage) << "patients:" << m_lastReadError;
    return out;
  }
  // Matched here, not by SQL LIKE: accent- and case-insensitively, '%' and '_' literally, the
  // same on SQLite and PostgreSQL (matchesSearch).
  while (q.next()) {
    Patient p = patientFrom(q);
    if (matchesSearch(p.name, search) || matchesSearch(p.identifier, search))
      out.push_back(std::move(p));
  }
  return out;
}

// ---- examiners and devices ----------------------------------------------------------------

WriteResult ClinicalRecords::addExaminer(const Examiner& e) {
  WriteResult r;
  if (e.name.trimmed().isEmpty())
    return {0, QStringLiteral("the examiner's name must not be empty")};
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(QStringLiteral("INSERT INTO examiners (name) VALUES (?) RETURNING id"));
        q.addBindValue(e.name.trimmed());
        if (insertReturningId(q, &r.id, error)) return true;
        *error = explain(*error, QStringLiteral("examiner \"%1\"").arg(e.name));
        return false;
      },
      &r.error);
  return r;
}

WriteResult ClinicalRecords::ensureExaminer(const QString& name) {
  for (const Examiner& e : examiners())
    if (e.name == name.trimmed()) return {e.id, {}};
  return addExaminer({0, name});
}

std::vector<Examiner> ClinicalRecords::examiners() {
  m_lastReadError.clear();
  std::vector<Examiner> out;
  QSqlQuery q(m_db.connection());
  if (!readQuery(q, QStringLiteral("SELECT id, name FROM examiners ORDER BY name"))) {
    return out;
  }
  while (q.next()) out.push_back({q.value(0).toLongLong(), q.value(1).toString()});
  return out;
}

WriteResult ClinicalRecords::addDevice(const Device& d) {
  WriteResult r;
  if (d.serial.trimmed().isEmpty())
    return {0, QStringLiteral("the device serial must not be empty")};
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(
            QStringLiteral("INSERT INTO devices (serial, profile) VALUES (?, ?) RETURNING id"));
        q.addBindValue(d.serial.trimmed());
        q.addBindValue(sql::textOrNull(d.profile));
        if (insertReturningId(q, &r.id, error)) return true;
        *error = explain(*error, QStringLiteral("device \"%1\"").arg(d.serial));
        return false;
      },
      &r.error);
  return r;
}

WriteResult ClinicalRecords::ensureDevice(const QString& serial, const QString& profile) {
  for (const Device& d : devices())
    if (d.serial == serial.trimmed()) return {d.id, {}};
  return addDevice({0, serial, profile});
}

std::vector<Device> ClinicalRecords::devices() {
  m_lastReadError.clear();
  std::vector<Device> out;
  QSqlQuery q(m_db.connection());
  if (!readQuery(q, QStringLiteral("SELECT id, serial, profile FROM devices ORDER BY serial"))) {
    return out;
  }
  while (q.next())
    out.push_back({q.value(0).toLongLong(), q.value(1).toString(), q.value(2).toString()});
  return out;
}

// ---- calibrations -------------------------------------------------------------------------

WriteResult ClinicalRecords::addCalibration(const Calibration& c) {
  WriteResult r;
  if (c.deviceId <= 0) return {0, QStringLiteral("the calibration has no device")};
  if (!c.calibratedAt.isValid()) return {0, QStringLiteral("the calibration has no date")};
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(QStringLiteral(
            "INSERT INTO calibrations (device_id, examiner_id, calibrated_at, rms_residual_mm) "
            "VALUES (?, ?, ?, ?) RETURNING id"));
        q.addBindValue(c.deviceId);
        q.addBindValue(sql::opt(c.examinerId));
        q.addBindValue(isoDateTime(c.calibratedAt));
        q.addBindValue(sql::opt(c.rmsResidual_mm));
        if (!insertReturningId(q, &r.id, error)) {
          *error = explain(*error, QStringLiteral("the calibration"));
          return false;
        }
        QSqlQuery s(db);
        s.prepare(
            QStringLiteral("INSERT INTO calibration_sensors (calibration_id, sensor, offset_mm, "
                           "scale_mm_per_count, residual_mm) VALUES (?, ?, ?, ?, ?)"));
        for (const auto& sensor : c.sensors) {
          if (!sensor) continue;
          s.addBindValue(r.id);
          s.addBindValue(sensor->sensor);
          s.addBindValue(sensor->offset_mm);
          s.addBindValue(sensor->scale_mm_per_count);
          s.addBindValue(sql::opt(sensor->residual_mm));
          if (!sql::execPrepared(s, error)) return false;
        }
        QSqlQuery p(db);
        p.prepare(
            QStringLiteral("INSERT INTO calibration_points (calibration_id, sensor, counts, "
                           "length_mm, residual_mm) VALUES (?, ?, ?, ?, ?)"));
        for (const CalibrationPointRecord& point : c.points) {
          p.addBindValue(r.id);
          p.addBindValue(point.sensor);
          p.addBindValue(point.counts);
          p.addBindValue(point.length_mm);
          p.addBindValue(sql::opt(point.residual_mm));
          if (!sql::execPrepared(p, error)) {
            *error = explain(*error, QStringLiteral("a calibration point"));
            return false;
          }
        }
        QSqlQuery m(db);
        m.prepare(
            QStringLiteral("INSERT INTO calibration_imus (calibration_id, imu, gyro_bias_x_dps, "
                           "gyro_bias_y_dps, gyro_bias_z_dps, gravity_g, tilt_deg) VALUES (?, ?, "
                           "?, ?, ?, ?, ?)"));
        for (std::size_t k = 0; k < c.imus.size(); ++k) {
          if (!c.imus[k]) continue;
          m.addBindValue(r.id);
          m.addBindValue(static_cast<int>(k));
          bindVector(m, c.imus[k]->gyroBias_dps);
          m.addBindValue(c.imus[k]->gravity_g);
          m.addBindValue(c.imus[k]->tilt_deg);
          if (!sql::execPrepared(m, error)) return false;
        }
        return true;
      },
      &r.error);
  return r;
}

std::optional<Calibration> ClinicalRecords::calibration(qint64 id) {
  m_lastReadError.clear();
  QSqlQuery q(m_db.connection());
  q.prepare(QStringLiteral(
      "SELECT id, device_id, examiner_id, calibrated_at, rms_residual_mm FROM calibrations WHERE "
      "id = ?"));
  q.addBindValue(id);
  if (!readQuery(q) || !q.next()) return std::nullopt;
  Calibration c;
  c.id = q.value(0).toLongLong();
  c.deviceId = q.value(1).toLongLong();
  c.examinerId = sql::optInt(q.value(2));
  c.calibratedAt = fromIso(q.value(3));
  c.rmsResidual_mm = sql::optDouble(q.value(4));
  QSqlQuery s(m_db.connection());
  s.prepare(QStringLiteral(
      "SELECT sensor, offset_mm, scale_mm_per_count, residual_mm FROM calibration_sensors WHERE "
      "calibration_id = ? ORDER BY sensor"));
  s.addBindValue(id);
  // A failed part fails the whole read: never a calibration with sensors or points missing.
  if (!readQuery(s)) return std::nullopt;
  while (s.next()) {
    const int sensor = s.value(0).toInt();
    if (sensor < 0 || sensor > 6) continue;
    c.sensors[static_cast<std::size_t>(sensor)] = SensorCalibration{
        sensor, s.value(1).toDouble(), s.value(2).toDouble(), sql::optDouble(s.value(3))};
  }
  QSqlQuery p(m_db.connection());
  p.prepare(
      QStringLiteral("SELECT sensor, counts, length_mm, residual_mm FROM calibration_points WHERE "
                     "calibration_id = ? ORDER BY id"));
  p.addBindValue(id);
  if (!readQuery(p)) return std::nullopt;
  while (p.next())
    c.points.push_back({p.value(0).toInt(), p.value(1).toDouble(), p.value(2).toDouble(),
                        sql::optDouble(p.value(3))});
  QSqlQuery m(m_db.connection());
  m.prepare(
      QStringLiteral("SELECT imu, gyro_bias_x_dps, gyro_bias_y_dps, gyro_bias_z_dps, gravity_g, "
                     "tilt_deg FROM calibration_imus WHERE calibration_id = ?"));
  m.addBindValue(id);
  if (!readQuery(m)) return std::nullopt;
  while (m.next()) {
    const int imu = m.value(0).toInt();
    if (imu < 0 || imu > 1) continue;
    c.imus[static_cast<std::size_t>(imu)] =
        ImuCalibration{vectorAt(m, 1), m.value(4).toDouble(), m.value(5).toDouble()};
  }
  return c;
}

std::vector<Calibration> ClinicalRecords::calibrationsOfDevice(qint64 deviceId) {
  m_lastReadError.clear();
  std::vector<qint64> ids;
  QSqlQuery q(m_db.connection());
  q.prepare(QStringLiteral(
      "SELECT id FROM calibrations WHERE device_id = ? ORDER BY calibrated_at DESC, id DESC"));
  q.addBindValue(deviceId);
  if (readQuery(q))
    while (q.next()) ids.push_back(q.value(0).toLongLong());
  std::vector<Calibration> out;
  QString error = m_lastReadError;
  for (qint64 id : ids) {
    if (auto c = calibration(id)) {
      out.push_back(*c);
    } else if (error.isEmpty()) {
      error = m_lastReadError;
    }
  }
  m_lastReadError = error;  // one unreadable calibration is not hidden by the next one
  return out;
}

std::optional<Calibration> ClinicalRecords::calibrationInUse(qint64 deviceId) {
  m_lastReadError.clear();
  QSqlQuery q(m_db.connection());
  q.prepare(
      QStringLiteral("SELECT id FROM calibrations WHERE device_id = ? ORDER BY calibrated_at "
                     "DESC, id DESC LIMIT 1"));
  q.addBindValue(deviceId);
  if (!readQuery(q) || !q.next()) return std::nullopt;
  return calibration(q.value(0).toLongLong());
}

// ---- sessions -----------------------------------------------------------------------------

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
        q.addBindValue(isoDateTime(s.startedAt));
        q.addBindValue(sql::opt(s.examinerId));
        q.addBindValue(sql::opt(s.deviceId));
        q.addBindValue(sql::opt(s.calibrationId));
        q.addBindValue(sql::textOrNull(s.notes));
        if (insertReturningId(q, &r.id, error)) return true;
        *error = explain(*error, QStringLiteral("the session"));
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
        q.addBindValue(isoDateTime(s.startedAt));
        q.addBindValue(sql::opt(s.examinerId));
        q.addBindValue(sql::opt(s.deviceId));
        q.addBindValue(sql::opt(s.calibrationId));
        q.addBindValue(sql::textOrNull(s.notes));
        q.addBindValue(s.id);
        if (!sql::execPrepared(q, error)) return false;
        if (q.numRowsAffected() != 1) {
          *error = QStringLiteral("session %1 does not exist").arg(s.id);
          return false;
        }
        return true;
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
        if (!sql::execPrepared(q, error)) return false;
        if (q.numRowsAffected() != 1) {
          *error = QStringLiteral("session %1 does not exist").arg(id);
          return false;
        }
        return true;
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

// ---- registrations ------------------------------------------------------------------------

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
        bindVector(q, reg.mmp_mm);
        bindVector(q, reg.mlp_mm);
        q.addBindValue(isoDateTime(reg.registeredAt.isValid() ? reg.registeredAt
                                                              : QDateTime::currentDateTimeUtc()));
        if (insertReturningId(q, &r.id, error)) return true;
        *error = explain(*error, QStringLiteral("the registration"));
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
    r.mmp_mm = vectorAt(q, 3);
    r.mlp_mm = vectorAt(q, 6);
    r.registeredAt = fromIso(q.value(9));
    out.push_back(r);
  }
  return out;
}

// ---- trials -------------------------------------------------------------------------------

WriteResult ClinicalRecords::beginTrial(qint64 sessionId, TrialKind kind, qint64 startedAt_ms) {
  WriteResult r;
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(QStringLiteral(
            "INSERT INTO trials (session_id, kind, started_at_ms, status) VALUES (?, ?, ?, "
            "'recording') RETURNING id"));
        q.addBindValue(sessionId);
        q.addBindValue(toString(kind));
        q.addBindValue(startedAt_ms);
        if (!insertReturningId(q, &r.id, error)) {
          *error = explain(*error, QStringLiteral("the trial"));
          return false;
        }
        QSqlQuery lease(db);
        lease.prepare(QStringLiteral(
            "INSERT INTO capture_leases (trial_id, host, pid, heartbeat_ms) VALUES (?, ?, ?, ?)"));
        lease.addBindValue(r.id);
        lease.addBindValue(QSysInfo::machineHostName());
        lease.addBindValue(processId());
        lease.addBindValue(QDateTime::currentMSecsSinceEpoch());
        return sql::execPrepared(lease, error);
      },
      &r.error);
  return r;
}

WriteResult ClinicalRecords::updateTrial(const Trial& t) {
  WriteResult r{t.id, validate(t)};
  if (!r.ok()) return r;
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(QStringLiteral("UPDATE trials SET status = ?, notes = ? WHERE id = ?"));
        q.addBindValue(toString(t.status));
        q.addBindValue(sql::textOrNull(t.notes));
        q.addBindValue(t.id);
        if (!sql::execPrepared(q, error)) return false;
        if (q.numRowsAffected() != 1) {
          *error = QStringLiteral("trial %1 does not exist").arg(t.id);
          return false;
        }
        return true;
      },
      &r.error);
  return r;
}

WriteResult ClinicalRecords::setTrialExclusion(qint64 trialId, bool excluded,
                                               const QString& reason) {
  WriteResult r{trialId, {}};
  const QString why = reason.trimmed();
  if (excluded && why.isEmpty()) {
    r.error = QStringLiteral("a trial is excluded only with a reason");
    return r;
  }
  if (auto problem = io::checkSingleLine(why)) {
    r.error = QStringLiteral("the reason ") + *problem;
    return r;
  }
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(
            QStringLiteral("UPDATE trials SET excluded = ?, exclusion_reason = ? WHERE id = ?"));
        q.addBindValue(excluded ? 1 : 0);
        q.addBindValue(excluded ? QVariant(why) : QVariant());
        q.addBindValue(trialId);
        if (!sql::execPrepared(q, error)) return false;
        if (q.numRowsAffected() != 1) {
          *error = QStringLiteral("trial %1 does not exist").arg(trialId);
          return false;
        }
        return true;
      },
      &r.error);
  return r;
}

std::optional<Trial> ClinicalRecords::trial(qint64 id) {
  m_lastReadError.clear();
  QSqlQuery q(m_db.connection());
  q.prepare(QStringLiteral("SELECT %1 FROM trials WHERE id = ?").arg(QLatin1String(kTrialColumns)));
  q.addBindValue(id);
  if (!readQuery(q) || !q.next()) return std::nullopt;
  return trialFrom(q);
}

std::vector<Trial> ClinicalRecords::trialsOfSession(qint64 sessionId) {
  m_lastReadError.clear();
  std::vector<Trial> out;
  QSqlQuery q(m_db.connection());
  q.prepare(QStringLiteral("SELECT %1 FROM trials WHERE session_id = ? ORDER BY started_at_ms, id")
                .arg(QLatin1String(kTrialColumns)));
  q.addBindValue(sessionId);
  if (!readQuery(q)) {
    return out;
  }
  while (q.next()) out.push_back(trialFrom(q));
  return out;
}

std::vector<TrialSummary> ClinicalRecords::trialSummaries() {
  m_lastReadError.clear();
  std::vector<TrialSummary> out;
  QSqlQuery q(m_db.connection());
  q.setForwardOnly(true);
  if (!readQuery(
          q,
          QStringLiteral(
              "SELECT t.id, t.session_id, t.kind, t.started_at_ms, t.ended_at_ms, t.status, "
              "t.sample_count, t.notes, (SELECT COUNT(*) FROM samples s WHERE s.trial_id = t.id), "
              "(SELECT MAX(s.host_time_ms) FROM samples s WHERE s.trial_id = t.id) FROM trials t "
              "ORDER BY t.id"))) {
    return out;
  }
  while (q.next()) {
    TrialSummary s;
    s.trial = trialFrom(q);
    s.storedSamples = q.value(8).toLongLong();
    s.lastHostTime_ms = sql::optInt(q.value(9));
    out.push_back(s);
  }
  return out;
}

std::vector<RawSample> ClinicalRecords::samples(qint64 trialId) {
  m_lastReadError.clear();
  std::vector<RawSample> out;
  QSqlQuery q(m_db.connection());
  q.setForwardOnly(true);
  q.prepare(QStringLiteral("SELECT device_seq, device_time_us, host_time_ms, %1, %2, raw_frame "
                           "FROM samples WHERE trial_id = ? ORDER BY device_seq, id")
                .arg(schema::sampleCountColumns().join(QStringLiteral(", ")),
                     schema::sampleImuColumns().join(QStringLiteral(", "))));
  q.addBindValue(trialId);
  if (!readQuery(q)) {
    return out;
  }
  while (q.next()) {
    RawSample s;
    s.deviceSequence = q.value(0).toLongLong();
    s.deviceTime_us = q.value(1).toLongLong();
    s.hostTime_ms = q.value(2).toLongLong();
    for (int i = 0; i < 7; ++i) s.counts[static_cast<std::size_t>(i)] = q.value(3 + i).toInt();
    s.imu1Accel_mps2 = vectorAt(q, 10);
    s.imu1Gyro_dps = vectorAt(q, 13);
    s.imu2Accel_mps2 = vectorAt(q, 16);
    s.imu2Gyro_dps = vectorAt(q, 19);
    s.rawFrame = q.value(22).toByteArray();
    out.push_back(s);
  }
  return out;
}

std::vector<PoseRecord> ClinicalRecords::poses(qint64 trialId) {
  m_lastReadError.clear();
  std::vector<PoseRecord> out;
  QSqlQuery q(m_db.connection());
  q.setForwardOnly(true);
  q.prepare(QStringLiteral(
      "SELECT device_seq, host_time_ms, a_x_mm, a_y_mm, a_z_mm, b_x_mm, b_y_mm, b_z_mm, c_x_mm, "
      "c_y_mm, c_z_mm, frame, status, rms_mm FROM poses WHERE trial_id = ? ORDER BY id"));
  q.addBindValue(trialId);
  if (!readQuery(q)) {
    return out;
  }
  while (q.next()) {
    PoseRecord p;
    p.deviceSequence = sql::optInt(q.value(0));
    p.hostTime_ms = q.value(1).toLongLong();
    p.A_mm = vectorAt(q, 2);
    p.B_mm = vectorAt(q, 5);
    p.C_mm = vectorAt(q, 8);
    p.frame = q.value(11).toString();
    p.status = poseStatusFromString(q.value(12).toString()).value_or(PoseStatus::NoSolution);
    p.rms_mm = sql::optDouble(q.value(13));
    out.push_back(p);
  }
  return out;
}

// ---- results ------------------------------------------------------------------------------

namespace {

// The columns of schema 5, in bind and read order.
const char* kResultColumnsV5 =
    "tc_moment_x_mm, tc_moment_y_mm, tc_moment_z_mm, tc_sagittal_point_valid, tc_identifiable, "
    "tc_reason, tc_range_deg, st_moment_x_mm, st_moment_y_mm, st_moment_z_mm, "
    "st_sagittal_point_valid, st_identifiable, st_reason, st_range_deg, dorsiflexion_ci95_deg, "
    "plantarflexion_ci95_deg, inversion_ci95_deg, eversion_ci95_deg, sigma_mm, "
    "solver_converged, solver_iterations, solver_starts, solver_best_start, "
    "solver_final_cost_mm2, solver_covariance_ok, solver_termination, neutral_samples, "
    "flexion_samples, inversion_samples, registration_id, calibration_id";
constexpr int kResultColumnsV5Count = 31;

// The columns of schema 7, in bind and read order: per axis the upper triangle of the direction
// covariance.
const char* kResultColumnsV7 =
    ", tc_dir_cov_xx_rad2, tc_dir_cov_xy_rad2, tc_dir_cov_xz_rad2, tc_dir_cov_yy_rad2, "
    "tc_dir_cov_yz_rad2, tc_dir_cov_zz_rad2, st_dir_cov_xx_rad2, st_dir_cov_xy_rad2, "
    "st_dir_cov_xz_rad2, st_dir_cov_yy_rad2, st_dir_cov_yz_rad2, st_dir_cov_zz_rad2";
constexpr int kResultColumnsV7Count = 12;
constexpr int kCovarianceEntries[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};

void bindResultV7(QSqlQuery& q, const Result& res) {
  for (const AxisResult* a : {&res.tc, &res.st})
    for (const auto& e : kCovarianceEntries)
      q.addBindValue(a->directionCovariance_rad2
                         ? QVariant((*a->directionCovariance_rad2)(e[0], e[1]))
                         : QVariant());
}

// Reads the schema 7 columns starting at column `c`; a covariance with any NULL entry is none.
void readResultV7(const QSqlQuery& q, int c, Result& r) {
  for (AxisResult* a : {&r.tc, &r.st}) {
    Eigen::Matrix3d m;
    bool complete = true;
    for (const auto& e : kCovarianceEntries) {
      const QVariant v = q.value(c++);
      if (v.isNull()) complete = false;
      m(e[0], e[1]) = m(e[1], e[0]) = v.toDouble();
    }
    if (complete) a->directionCovariance_rad2 = m;
  }
}

QVariant optBool(const std::optional<bool>& b) { return b ? QVariant(*b ? 1 : 0) : QVariant(); }

std::optional<bool> boolAt(const QVariant& v) {
  if (v.isNull()) return std::nullopt;
  return v.toLongLong() != 0;
}

void bindResultV5(QSqlQuery& q, const Result& res) {
  for (const AxisResult* a : {&res.tc, &res.st}) {
    for (int i = 0; i < 3; ++i)
      q.addBindValue(a->plucker ? QVariant((*a->plucker)[3 + i]) : QVariant());
    q.addBindValue(optBool(a->sagittalPointValid));
    q.addBindValue(optBool(a->identifiable));
    q.addBindValue(sql::textOrNull(a->reason));
    q.addBindValue(sql::opt(a->range_deg));
  }
  q.addBindValue(sql::opt(res.dorsiflexionCi95_deg));
  q.addBindValue(sql::opt(res.plantarflexionCi95_deg));
  q.addBindValue(sql::opt(res.inversionCi95_deg));
  q.addBindValue(sql::opt(res.eversionCi95_deg));
  q.addBindValue(sql::opt(res.sigma_mm));
  const std::optional<SolverSummary>& s = res.solver;
  q.addBindValue(s ? QVariant(s->converged ? 1 : 0) : QVariant());
  q.addBindValue(s ? QVariant(s->iterations) : QVariant());
  q.addBindValue(s ? QVariant(s->startsTried) : QVariant());
  q.addBindValue(s ? QVariant(s->bestStart) : QVariant());
  q.addBindValue(s ? QVariant(s->finalCost_mm2) : QVariant());
  q.addBindValue(s ? QVariant(s->covarianceOk ? 1 : 0) : QVariant());
  q.addBindValue(s ? sql::textOrNull(s->termination) : QVariant());
  q.addBindValue(sql::opt(res.neutralSamples));
  q.addBindValue(sql::opt(res.flexionSamples));
  q.addBindValue(sql::opt(res.inversionSamples));
  q.addBindValue(sql::opt(res.registrationId));
  q.addBindValue(sql::opt(res.calibrationId));
}

// Reads the schema 5 columns starting at column `c`.
void readResultV5(const QSqlQuery& q, int c, Result& r) {
  for (AxisResult* a : {&r.tc, &r.st}) {
    if (!q.value(c).isNull()) {
      Eigen::Matrix<double, 6, 1> p;
      p << a->direction, vectorAt(q, c);
      a->plucker = p;
    }
    a->sagittalPointValid = boolAt(q.value(c + 3));
    a->identifiable = boolAt(q.value(c + 4));
    a->reason = q.value(c + 5).toString();
    a->range_deg = sql::optDouble(q.value(c + 6));
    c += 7;
  }
  r.dorsiflexionCi95_deg = sql::optDouble(q.value(c));
  r.plantarflexionCi95_deg = sql::optDouble(q.value(c + 1));
  r.inversionCi95_deg = sql::optDouble(q.value(c + 2));
  r.eversionCi95_deg = sql::optDouble(q.value(c + 3));
  r.sigma_mm = sql::optDouble(q.value(c + 4));
  c += 5;
  if (!q.value(c).isNull()) {
    SolverSummary s;
    s.converged = q.value(c).toLongLong() != 0;
    s.iterations = q.value(c + 1).toInt();
    s.startsTried = q.value(c + 2).toInt();
    s.bestStart = q.value(c + 3).toInt();
    s.finalCost_mm2 = q.value(c + 4).toDouble();
    s.covarianceOk = q.value(c + 5).toLongLong() != 0;
    s.termination = q.value(c + 6).toString();
    r.solver = s;
  }
  c += 7;
  r.neutralSamples = sql::optInt(q.value(c));
  r.flexionSamples = sql::optInt(q.value(c + 1));
  r.inversionSamples = sql::optInt(q.value(c + 2));
  r.registrationId = sql::optInt(q.value(c + 3));
  r.calibrationId = sql::optInt(q.value(c + 4));
}

}  // namespace

WriteResult ClinicalRecords::addResult(const Result& res) {
  WriteResult r;
  if (res.sessionId <= 0) return {0, QStringLiteral("the result has no session")};
  if (res.method.isEmpty()) return {0, QStringLiteral("the result names no method")};
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(
            QStringLiteral(
                "INSERT INTO results (session_id, computed_at, method, software_version, "
                "parameters, "
                "frame, tc_point_x_mm, tc_point_y_mm, tc_point_z_mm, tc_dir_x, tc_dir_y, tc_dir_z, "
                "tc_direction_ci95_deg, tc_point_ci95_mm, st_point_x_mm, st_point_y_mm, "
                "st_point_z_mm, st_dir_x, st_dir_y, st_dir_z, st_direction_ci95_deg, "
                "st_point_ci95_mm, dorsiflexion_deg, plantarflexion_deg, inversion_deg, "
                "eversion_deg, rms_mm, %1%3) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
                "?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?%2) RETURNING id")
                .arg(QLatin1String(kResultColumnsV5),
                     QStringLiteral(", ?").repeated(kResultColumnsV5Count + kResultColumnsV7Count),
                     QLatin1String(kResultColumnsV7)));
        q.addBindValue(res.sessionId);
        q.addBindValue(isoDateTime(res.computedAt.isValid() ? res.computedAt
                                                            : QDateTime::currentDateTimeUtc()));
        q.addBindValue(res.method);
        q.addBindValue(res.softwareVersion);
        q.addBindValue(sql::textOrNull(res.parameters));
        q.addBindValue(res.frame);
        for (const AxisResult* a : {&res.tc, &res.st}) {
          bindVector(q, a->point_mm);
          bindVector(q, a->direction);
          q.addBindValue(sql::opt(a->directionCi95_deg));
          q.addBindValue(sql::opt(a->pointCi95_mm));
        }
        q.addBindValue(sql::opt(res.dorsiflexion_deg));
        q.addBindValue(sql::opt(res.plantarflexion_deg));
        q.addBindValue(sql::opt(res.inversion_deg));
        q.addBindValue(sql::opt(res.eversion_deg));
        q.addBindValue(sql::opt(res.rms_mm));
        bindResultV5(q, res);
        bindResultV7(q, res);
        if (insertReturningId(q, &r.id, error)) return true;
        *error = explain(*error, QStringLiteral("the result"));
        return false;
      },
      &r.error);
  return r;
}

namespace {

const char* kResultColumns =
    "id, session_id, computed_at, method, software_version, parameters, frame, tc_point_x_mm, "
    "tc_point_y_mm, tc_point_z_mm, tc_dir_x, tc_dir_y, tc_dir_z, tc_direction_ci95_deg, "
    "tc_point_ci95_mm, st_point_x_mm, st_point_y_mm, st_point_z_mm, st_dir_x, st_dir_y, "
    "st_dir_z, st_direction_ci95_deg, st_point_ci95_mm, dorsiflexion_deg, plantarflexion_deg, "
    "inversion_deg, eversion_deg, rms_mm, ";

Result resultFrom(const QSqlQuery& q) {
  Result r;
  r.id = q.value(0).toLongLong();
  r.sessionId = q.value(1).toLongLong();
  r.computedAt = fromIso(q.value(2));
  r.method = q.value(3).toString();
  r.softwareVersion = q.value(4).toString();
  r.parameters = q.value(5).toString();
  r.frame = q.value(6).toString();
  int c = 7;
  for (AxisResult* a : {&r.tc, &r.st}) {
    a->point_mm = vectorAt(q, c);
    a->direction = vectorAt(q, c + 3);
    a->directionCi95_deg = sql::optDouble(q.value(c + 6));
    a->pointCi95_mm = sql::optDouble(q.value(c + 7));
    c += 8;
  }
  r.dorsiflexion_deg = sql::optDouble(q.value(23));
  r.plantarflexion_deg = sql::optDouble(q.value(24));
  r.inversion_deg = sql::optDouble(q.value(25));
  r.eversion_deg = sql::optDouble(q.value(26));
  r.rms_mm = sql::optDouble(q.value(27));
  readResultV5(q, 28, r);
  readResultV7(q, 28 + kResultColumnsV5Count, r);
  return r;
}

}  // namespace

std::optional<Result> ClinicalRecords::result(qint64 id) {
  m_lastReadError.clear();
  QSqlQuery q(m_db.connection());
  q.prepare(QStringLiteral("SELECT %1%2%3 FROM results WHERE id = ?")
                .arg(QLatin1String(kResultColumns), QLatin1String(kResultColumnsV5),
                     QLatin1String(kResultColumnsV7)));
  q.addBindValue(id);
  if (!readQuery(q)) {
    return std::nullopt;
  }
  if (!q.next()) return std::nullopt;
  return resultFrom(q);
}

std::vector<Result> ClinicalRecords::resultsOfSession(qint64 sessionId) {
  m_lastReadError.clear();
  std::vector<Result> out;
  QSqlQuery q(m_db.connection());
  q.prepare(
      QStringLiteral("SELECT %1%2%3 FROM results WHERE session_id = ? ORDER BY computed_at, id")
          .arg(QLatin1String(kResultColumns), QLatin1String(kResultColumnsV5),
               QLatin1String(kResultColumnsV7)));
  q.addBindValue(sessionId);
  if (!readQuery(q)) {
    return out;
  }
  while (q.next()) out.push_back(resultFrom(q));
  return out;
}

}  // namespace turmell::storage
