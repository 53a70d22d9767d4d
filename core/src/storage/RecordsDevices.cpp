#include "turmell/storage/ClinicalRecords.h"

#include <QSqlQuery>

#include "RecordRows.h"
#include "SqlUtil.h"

// The examiners, the devices and their calibrations.
namespace turmell::storage {

namespace {

// The statements below run inside one write transaction (Database::write), so that a caller can
// store several records as one: all of them or none.

bool insertExaminer(QSqlDatabase& db, const QString& name, qint64* id, QString* error) {
  QSqlQuery q(db);
  q.prepare(QStringLiteral("INSERT INTO examiners (name) VALUES (?) RETURNING id"));
  q.addBindValue(name);
  if (rows::insertReturningId(q, id, error)) return true;
  *error = rows::explain(*error, QStringLiteral("examiner \"%1\"").arg(name));
  return false;
}

bool insertDevice(QSqlDatabase& db, const QString& serial, const QString& profile, qint64* id,
                  QString* error) {
  QSqlQuery q(db);
  q.prepare(QStringLiteral("INSERT INTO devices (serial, profile) VALUES (?, ?) RETURNING id"));
  q.addBindValue(serial);
  q.addBindValue(sql::textOrNull(profile));
  if (rows::insertReturningId(q, id, error)) return true;
  *error = rows::explain(*error, QStringLiteral("device \"%1\"").arg(serial));
  return false;
}

// The id of the row of `table` whose `column` is `value` in *id, 0 when there is none; false
// (with `error`) when the query fails.
bool findId(QSqlDatabase& db, const char* table, const char* column, const QString& value,
            qint64* id, QString* error) {
  QSqlQuery q(db);
  q.prepare(QStringLiteral("SELECT id FROM %1 WHERE %2 = ?")
                .arg(QLatin1String(table), QLatin1String(column)));
  q.addBindValue(value);
  if (!sql::execPrepared(q, error)) return false;
  *id = q.next() ? q.value(0).toLongLong() : 0;
  return true;
}

// Found, else inserted, in the caller's transaction.
bool findOrInsertExaminer(QSqlDatabase& db, const QString& name, qint64* id, QString* error) {
  if (!findId(db, "examiners", "name", name, id, error)) return false;
  return *id > 0 || insertExaminer(db, name, id, error);
}

bool findOrInsertDevice(QSqlDatabase& db, const QString& serial, const QString& profile, qint64* id,
                        QString* error) {
  if (!findId(db, "devices", "serial", serial, id, error)) return false;
  return *id > 0 || insertDevice(db, serial, profile, id, error);
}

// A calibration with its sensors, readings and IMU checks.
bool insertCalibration(QSqlDatabase& db, const Calibration& c, qint64* id, QString* error) {
  QSqlQuery q(db);
  q.prepare(QStringLiteral(
      "INSERT INTO calibrations (device_id, examiner_id, calibrated_at, rms_residual_mm) "
      "VALUES (?, ?, ?, ?) RETURNING id"));
  q.addBindValue(c.deviceId);
  q.addBindValue(sql::opt(c.examinerId));
  q.addBindValue(rows::isoDateTime(c.calibratedAt));
  q.addBindValue(sql::opt(c.rmsResidual_mm));
  if (!rows::insertReturningId(q, id, error)) {
    *error = rows::explain(*error, QStringLiteral("the calibration"));
    return false;
  }
  QSqlQuery s(db);
  s.prepare(
      QStringLiteral("INSERT INTO calibration_sensors (calibration_id, sensor, offset_mm, "
                     "scale_mm_per_count, residual_mm) VALUES (?, ?, ?, ?, ?)"));
  for (const auto& sensor : c.sensors) {
    if (!sensor) continue;
    s.addBindValue(*id);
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
    p.addBindValue(*id);
    p.addBindValue(point.sensor);
    p.addBindValue(point.counts);
    p.addBindValue(point.length_mm);
    p.addBindValue(sql::opt(point.residual_mm));
    if (!sql::execPrepared(p, error)) {
      *error = rows::explain(*error, QStringLiteral("a calibration point"));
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
    m.addBindValue(*id);
    m.addBindValue(static_cast<int>(k));
    rows::bindVector(m, c.imus[k]->gyroBias_dps);
    m.addBindValue(c.imus[k]->gravity_g);
    m.addBindValue(c.imus[k]->tilt_deg);
    if (!sql::execPrepared(m, error)) return false;
  }
  return true;
}

QString refusedCalibration(const Calibration& c) {
  if (c.deviceId <= 0) return QStringLiteral("the calibration has no device");
  if (!c.calibratedAt.isValid()) return QStringLiteral("the calibration has no date");
  return {};
}

}  // namespace

WriteResult ClinicalRecords::addExaminer(const Examiner& e) {
  WriteResult r;
  const QString name = e.name.trimmed();
  if (name.isEmpty()) return {0, QStringLiteral("the examiner's name must not be empty")};
  m_db.write(
      [&](QSqlDatabase& db, QString* error) { return insertExaminer(db, name, &r.id, error); },
      &r.error);
  return r;
}

WriteResult ClinicalRecords::ensureExaminer(const QString& name) {
  WriteResult r;
  const QString trimmed = name.trimmed();
  if (trimmed.isEmpty()) return {0, QStringLiteral("the examiner's name must not be empty")};
  // Found by a read when there (no write transaction: a read-only file can still be used),
  // else looked up again and added in one transaction.
  if (qint64 id = 0;
      findId(m_db.connection(), "examiners", "name", trimmed, &id, nullptr) && id > 0)
    return {id, {}};
  m_db.write([&](QSqlDatabase& db,
                 QString* error) { return findOrInsertExaminer(db, trimmed, &r.id, error); },
             &r.error);
  return r;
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
  const QString serial = d.serial.trimmed();
  if (serial.isEmpty()) return {0, QStringLiteral("the device serial must not be empty")};
  m_db.write([&](QSqlDatabase& db,
                 QString* error) { return insertDevice(db, serial, d.profile, &r.id, error); },
             &r.error);
  return r;
}

WriteResult ClinicalRecords::ensureDevice(const QString& serial, const QString& profile) {
  WriteResult r;
  const QString trimmed = serial.trimmed();
  if (trimmed.isEmpty()) return {0, QStringLiteral("the device serial must not be empty")};
  if (qint64 id = 0;
      findId(m_db.connection(), "devices", "serial", trimmed, &id, nullptr) && id > 0)
    return {id, {}};
  m_db.write([&](QSqlDatabase& db,
                 QString* error) { return findOrInsertDevice(db, trimmed, profile, &r.id, error); },
             &r.error);
  return r;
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

WriteResult ClinicalRecords::addCalibration(const Calibration& c) {
  WriteResult r;
  if (QString refused = refusedCalibration(c); !refused.isEmpty()) return {0, refused};
  m_db.write(
      [&](QSqlDatabase& db, QString* error) { return insertCalibration(db, c, &r.id, error); },
      &r.error);
  return r;
}

WriteResult ClinicalRecords::addCalibrationOf(const QString& serial, const QString& profile,
                                              const QString& examiner, Calibration c) {
  WriteResult r;
  const QString device = serial.trimmed();
  const QString who = examiner.trimmed();
  if (device.isEmpty()) return {0, QStringLiteral("the device serial must not be empty")};
  if (who.isEmpty()) return {0, QStringLiteral("the examiner's name must not be empty")};
  if (!c.calibratedAt.isValid()) return {0, QStringLiteral("the calibration has no date")};
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        qint64 deviceId = 0, examinerId = 0;
        if (!findOrInsertDevice(db, device, profile, &deviceId, error)) return false;
        if (!findOrInsertExaminer(db, who, &examinerId, error)) return false;
        c.deviceId = deviceId;
        c.examinerId = examinerId;
        return insertCalibration(db, c, &r.id, error);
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
  c.calibratedAt = rows::fromIso(q.value(3));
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
        ImuCalibration{rows::vectorAt(m, 1), m.value(4).toDouble(), m.value(5).toDouble()};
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

}  // namespace turmell::storage
