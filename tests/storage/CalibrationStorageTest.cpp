#include <gtest/gtest.h>

#include <QSqlError>
#include <QSqlQuery>
#include <cmath>

#include "StorageTestSupport.h"
#include "turmell/storage/AuditLog.h"
#include "turmell/storage/CalibrationInUse.h"

namespace turmell::test {
namespace {

using namespace turmell::storage;

class CalibrationRecords : public BackendTest {};

Calibration sampleCalibration(qint64 deviceId, qint64 examinerId, const QDateTime& at) {
  Calibration c;
  c.deviceId = deviceId;
  c.examinerId = examinerId;
  c.calibratedAt = at;
  c.rmsResidual_mm = 0.21;
  for (int i = 0; i < 7; ++i) {
    c.sensors[std::size_t(i)] = SensorCalibration{i, 3.0 + i, 0.4668 + 0.0001 * i, 0.02 * i};
    for (int k = 0; k < 3; ++k)
      c.points.push_back({i, 50.0 + 150.0 * k + i, 30.0 + 70.0 * k, 0.01 * (k - 1) * (i + 1)});
  }
  c.imus[0] = ImuCalibration{Eigen::Vector3d(0.31, -0.12, 0.05), 1.0021, 0.8};
  c.imus[1] = ImuCalibration{Eigen::Vector3d(-0.25, 0.5, -0.125), 0.9987, 3.25};
  return c;
}

TEST_P(CalibrationRecords, ACalibrationRoundTripsWithItsReadingsAndImuChecks) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  ClinicalRecords records(*db);
  const qint64 device = records.ensureDevice("TM-0042").id;
  const qint64 examiner = records.ensureExaminer("Dr. Puig").id;
  const Calibration cal =
      sampleCalibration(device, examiner, QDateTime(QDate(2026, 11, 2), QTime(8, 15), Qt::UTC));
  const WriteResult added = records.addCalibration(cal);
  ASSERT_TRUE(added) << added.error.toStdString();

  const auto back = records.calibration(added.id);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->examinerId, examiner);
  EXPECT_EQ(back->deviceId, device);
  ASSERT_EQ(back->points.size(), cal.points.size());
  for (std::size_t i = 0; i < cal.points.size(); ++i) {
    EXPECT_EQ(back->points[i].sensor, cal.points[i].sensor);
    EXPECT_EQ(back->points[i].counts, cal.points[i].counts);
    EXPECT_EQ(back->points[i].length_mm, cal.points[i].length_mm);
    EXPECT_EQ(back->points[i].residual_mm, cal.points[i].residual_mm);
  }
  for (std::size_t k = 0; k < 2; ++k) {
    ASSERT_TRUE(back->imus[k]);
    EXPECT_EQ(back->imus[k]->gyroBias_dps, cal.imus[k]->gyroBias_dps);
    EXPECT_EQ(back->imus[k]->gravity_g, cal.imus[k]->gravity_g);
    EXPECT_EQ(back->imus[k]->tilt_deg, cal.imus[k]->tilt_deg);
  }
  // The device serial is reached through the device.
  const auto devices = records.devices();
  ASSERT_EQ(devices.size(), 1u);
  EXPECT_EQ(devices[0].id, back->deviceId);
  EXPECT_EQ(devices[0].serial, "TM-0042");
}

TEST_P(CalibrationRecords, APartThatCannotBeReadFailsTheWholeCalibration) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  ClinicalRecords records(*db);
  const qint64 device = records.ensureDevice("TM-0042").id;
  const qint64 examiner = records.ensureExaminer("Dr. Puig").id;
  const WriteResult added = records.addCalibration(
      sampleCalibration(device, examiner, QDateTime(QDate(2026, 11, 2), QTime(8, 15), Qt::UTC)));
  ASSERT_TRUE(added) << added.error.toStdString();
  QSqlQuery q(db->connection());
  for (const char* table : {"calibration_sensors", "calibration_points", "calibration_imus"}) {
    ASSERT_TRUE(q.exec(QStringLiteral("ALTER TABLE %1 RENAME TO away").arg(table)))
        << q.lastError().text().toStdString();
    // Never a calibration with its sensors, readings or IMU checks silently missing.
    EXPECT_FALSE(records.calibration(added.id)) << table;
    EXPECT_FALSE(records.calibrationInUse(device)) << table;
    EXPECT_FALSE(records.lastReadError().isEmpty()) << table;
    ASSERT_TRUE(q.exec(QStringLiteral("ALTER TABLE away RENAME TO %1").arg(table)))
        << q.lastError().text().toStdString();
    EXPECT_TRUE(records.calibration(added.id)) << table;
  }
}

// The calibration wizard's Finish (session::storeCalibration): a new device, a new examiner and
// the calibration are one transaction. A calibration the database refuses (here a reading of a
// sensor that does not exist, against calibration_points' CHECK) leaves neither the device nor
// the examiner behind; a later calibration of the same device by the same examiner reuses both.
TEST_P(CalibrationRecords, ACalibrationWithItsNewDeviceAndExaminerIsStoredWhollyOrNotAtAll) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  ClinicalRecords records(*db);
  const QDateTime t0(QDate(2026, 12, 1), QTime(9, 30), Qt::UTC);

  Calibration refused = sampleCalibration(0, 0, t0);
  refused.points.push_back({9, 100.0, 40.0, 0.0});
  const WriteResult failed =
      records.addCalibrationOf("TM-0077", R"({"name":"x"})", "Dr. Vidal", refused);
  EXPECT_FALSE(failed);
  EXPECT_FALSE(failed.error.isEmpty());
  EXPECT_TRUE(records.devices().empty());
  EXPECT_TRUE(records.examiners().empty());

  const WriteResult stored = records.addCalibrationOf(" TM-0077 ", R"({"name":"x"})", "Dr. Vidal",
                                                      sampleCalibration(0, 0, t0));
  ASSERT_TRUE(stored) << stored.error.toStdString();
  const auto devices = records.devices();
  ASSERT_EQ(devices.size(), 1u);
  EXPECT_EQ(devices[0].serial, "TM-0077");
  EXPECT_EQ(devices[0].profile, R"({"name":"x"})");
  const auto examiners = records.examiners();
  ASSERT_EQ(examiners.size(), 1u);
  EXPECT_EQ(examiners[0].name, "Dr. Vidal");
  const auto inUse = records.calibrationInUse(devices[0].id);
  ASSERT_TRUE(inUse);
  EXPECT_EQ(inUse->id, stored.id);
  EXPECT_EQ(inUse->examinerId, examiners[0].id);
  EXPECT_EQ(inUse->points.size(), sampleCalibration(0, 0, t0).points.size());

  const WriteResult again =
      records.addCalibrationOf("TM-0077", {}, "Dr. Vidal", sampleCalibration(0, 0, t0.addDays(1)));
  ASSERT_TRUE(again) << again.error.toStdString();
  EXPECT_EQ(records.devices().size(), 1u);
  EXPECT_EQ(records.devices()[0].profile, R"({"name":"x"})");  // the known device is kept
  EXPECT_EQ(records.examiners().size(), 1u);
  EXPECT_EQ(records.calibrationInUse(devices[0].id)->id, again.id);

  EXPECT_EQ(records.addCalibrationOf("", {}, "Dr. Vidal", sampleCalibration(0, 0, t0)).error,
            "the device serial must not be empty");
  EXPECT_EQ(records.addCalibrationOf("TM-0078", {}, " ", sampleCalibration(0, 0, t0)).error,
            "the examiner's name must not be empty");
  EXPECT_EQ(records.addCalibrationOf("TM-0078", {}, "Dr. Vidal", sampleCalibration(0, 0, {})).error,
            "the calibration has no date");
  EXPECT_EQ(records.devices().size(), 1u);
}

TEST_P(CalibrationRecords, TheNewestCalibrationOfADeviceIsTheOneInUse) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  ClinicalRecords records(*db);
  const qint64 device = records.ensureDevice("TM-0042").id;
  const qint64 other = records.ensureDevice("TM-0043").id;
  const qint64 examiner = records.ensureExaminer("Dr. Puig").id;
  EXPECT_FALSE(records.calibrationInUse(device));
  const QDateTime t0(QDate(2026, 10, 1), QTime(9, 0), Qt::UTC);
  const qint64 newest =
      records.addCalibration(sampleCalibration(device, examiner, t0.addDays(5))).id;
  ASSERT_GT(newest, 0);
  // Stored later but dated earlier: not the one in use.
  ASSERT_TRUE(records.addCalibration(sampleCalibration(device, examiner, t0)));
  ASSERT_TRUE(records.addCalibration(sampleCalibration(other, examiner, t0.addDays(9))));
  const auto inUse = records.calibrationInUse(device);
  ASSERT_TRUE(inUse);
  EXPECT_EQ(inUse->id, newest);
  EXPECT_EQ(inUse->calibratedAt, t0.addDays(5));
}

TEST_P(CalibrationRecords, ReadingsAreAuditedAndGoWithTheirCalibration) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  ClinicalRecords records(*db);
  const qint64 device = records.ensureDevice("TM-0042").id;
  const Calibration cal = sampleCalibration(device, records.ensureExaminer("Dr. Puig").id,
                                            QDateTime(QDate(2026, 11, 2), QTime(8, 15), Qt::UTC));
  const qint64 id = records.addCalibration(cal).id;
  ASSERT_GT(id, 0);
  const auto entries = auditEntries(*db, "calibration_points");
  ASSERT_EQ(entries.size(), cal.points.size());
  EXPECT_EQ(entries[0].operation, "INSERT");
  EXPECT_EQ(entries[0].who.left(13), "Test Examiner");
  EXPECT_EQ(auditEntries(*db, "calibration_imus").size(), 2u);

  QString error;
  ASSERT_TRUE(db->write(
      [&](QSqlDatabase& c, QString* e) {
        QSqlQuery q(c);
        q.prepare("DELETE FROM calibrations WHERE id = ?");
        q.addBindValue(id);
        if (q.exec()) return true;
        *e = q.lastError().text();
        return false;
      },
      &error))
      << error.toStdString();
  QSqlQuery count(db->connection());
  ASSERT_TRUE(count.exec("SELECT COUNT(*) FROM calibration_points"));
  ASSERT_TRUE(count.next());
  EXPECT_EQ(count.value(0).toInt(), 0);
  EXPECT_TRUE(verifyAuditChain(*db).ok);
}

TEST_P(CalibrationRecords, EveryNewQuantityColumnHasItsUnit) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  QSqlQuery u(db->connection());
  ASSERT_TRUE(
      u.exec("SELECT table_name || '.' || column_name FROM units WHERE table_name IN "
             "('calibration_points', 'calibration_imus')"));
  QStringList listed;
  while (u.next()) listed << u.value(0).toString();
  for (const char* col : {"calibration_points.counts", "calibration_points.length_mm",
                          "calibration_points.residual_mm", "calibration_imus.gyro_bias_x_dps",
                          "calibration_imus.gyro_bias_y_dps", "calibration_imus.gyro_bias_z_dps",
                          "calibration_imus.gravity_g", "calibration_imus.tilt_deg"})
    EXPECT_TRUE(listed.contains(col)) << col;
}

TURMELL_BOTH_BACKENDS(CalibrationRecords);

// ---- the pure checks and conversions --------------------------------------------------------

const QDateTime kNow(QDate(2026, 12, 13), QTime(10, 0), Qt::UTC);

Calibration datedCalibration(int daysAgo) {
  Calibration c;
  c.calibratedAt = kNow.addDays(-daysAgo).addSecs(-60);
  return c;
}

TEST(CalibrationInUse, ARecentCalibrationOfThisDeviceRaisesNoWarning) {
  const auto w = checkCalibrationInUse(datedCalibration(3), "TM-1", "TM-1", kNow, 30);
  EXPECT_FALSE(w.any());
  EXPECT_EQ(w.ageDays, 3);
  EXPECT_TRUE(w.message.isEmpty());
}

TEST(CalibrationInUse, ACalibrationOlderThanTheLimitIsTooOld) {
  const auto atLimit = checkCalibrationInUse(datedCalibration(30), "TM-1", "TM-1", kNow, 30);
  EXPECT_FALSE(atLimit.tooOld);
  const auto w = checkCalibrationInUse(datedCalibration(31), "TM-1", "TM-1", kNow, 30);
  EXPECT_TRUE(w.tooOld);
  EXPECT_FALSE(w.otherDevice);
  EXPECT_EQ(w.ageDays, 31);
  EXPECT_TRUE(w.message.contains("31 days old")) << w.message.toStdString();
  EXPECT_TRUE(w.message.contains("limit 30")) << w.message.toStdString();
}

TEST(CalibrationInUse, ACalibrationFromAnotherDeviceIsNamed) {
  const auto w = checkCalibrationInUse(datedCalibration(1), "TM-2", "TM-1", kNow, 30);
  EXPECT_TRUE(w.otherDevice);
  EXPECT_FALSE(w.tooOld);
  EXPECT_TRUE(w.message.contains("TM-1") && w.message.contains("TM-2")) << w.message.toStdString();
  EXPECT_EQ(w.message.count('\n'), 0);
}

TEST(CalibrationInUse, BothProblemsAreReportedAndTheLimitCanBeDisabled) {
  const auto both = checkCalibrationInUse(datedCalibration(400), "TM-2", "TM-1", kNow, 365);
  EXPECT_TRUE(both.tooOld && both.otherDevice);
  EXPECT_FALSE(checkCalibrationInUse(datedCalibration(400), "TM-1", "TM-1", kNow, 0).any());
  // No device connected: only the age counts.
  EXPECT_FALSE(checkCalibrationInUse(datedCalibration(1), "", "TM-1", kNow, 30).any());
}

TEST(CalibrationInUse, AStoredCalibrationAppliesToAProfileAndBack) {
  const device::DeviceProfile& base = device::defaultDeviceProfile();
  Calibration stored;
  for (int i = 0; i < 7; i += 2)  // sensors 0, 2, 4, 6 only
    stored.sensors[std::size_t(i)] = SensorCalibration{i, 4.0 + i, 1.0 / (2.0 + 0.1 * i), {}};
  QString error;
  const auto applied = applyStoredCalibration(base, stored, &error);
  ASSERT_TRUE(applied) << error.toStdString();
  for (int i = 0; i < 7; ++i) {
    const auto& cal = applied->sensors[std::size_t(i)].calibration;
    if (i % 2 == 0) {
      EXPECT_EQ(cal.offset_mm, 4.0 + i);
      EXPECT_NEAR(cal.counts_per_mm, 2.0 + 0.1 * i, 1e-12);
    } else {
      EXPECT_EQ(cal.offset_mm, base.sensors[std::size_t(i)].calibration.offset_mm);
      EXPECT_EQ(cal.counts_per_mm, base.sensors[std::size_t(i)].calibration.counts_per_mm);
    }
  }
  const Calibration again = calibrationRecord(*applied);
  for (int i = 0; i < 7; ++i) {
    ASSERT_TRUE(again.sensors[std::size_t(i)]);
    EXPECT_NEAR(again.sensors[std::size_t(i)]->scale_mm_per_count,
                1.0 / applied->sensors[std::size_t(i)].calibration.counts_per_mm, 1e-15);
  }
}

TEST(CalibrationInUse, AnUnusableStoredScaleIsRefusedNamingTheSensor) {
  Calibration stored;
  stored.sensors[3] = SensorCalibration{3, 1.0, 0.0, {}};
  QString error;
  EXPECT_FALSE(applyStoredCalibration(device::defaultDeviceProfile(), stored, &error));
  EXPECT_TRUE(error.contains("l1M2")) << error.toStdString();
}

TEST(CalibrationInUse, FitsBecomeARecordWithEveryReadingAndOnlyTheGoodSensors) {
  std::array<std::vector<device::CalibrationPoint>, 7> points;
  points[0] = {{100.0, 50.0}, {200.0, 100.0}, {300.0, 150.0}};
  points[1] = {{100.0, 50.0}, {101.0, 50.2}};  // degenerate
  std::array<std::optional<device::SensorCalibrationFit>, 7> fits;
  fits[0] = device::fitSensorCalibration(points[0]);
  fits[1] = device::fitSensorCalibration(points[1]);
  ASSERT_TRUE(fits[0]->ok());
  ASSERT_FALSE(fits[1]->ok());
  device::ImuCheck imu;
  imu.gyroBias_dps = Eigen::Vector3d(0.1, 0.2, 0.3);
  imu.gravity_g = 1.01;
  imu.tilt_deg = 2.0;
  const Calibration c = calibrationRecord(fits, points, {imu, std::nullopt});
  ASSERT_TRUE(c.sensors[0]);
  EXPECT_FALSE(c.sensors[1]);
  EXPECT_NEAR(c.sensors[0]->scale_mm_per_count, 0.5, 1e-12);
  EXPECT_NEAR(c.sensors[0]->offset_mm, 0.0, 1e-9);
  EXPECT_EQ(c.points.size(), 5u);  // the refused sensor's readings are kept for the audit
  EXPECT_EQ(c.points[3].sensor, 1);
  EXPECT_FALSE(c.points[3].residual_mm);
  ASSERT_TRUE(c.imus[0]);
  EXPECT_EQ(c.imus[0]->gravity_g, 1.01);
  EXPECT_FALSE(c.imus[1]);
}

}  // namespace
}  // namespace turmell::test
