#include <gtest/gtest.h>

#include <QFile>
#include <QSqlQuery>
#include <QTemporaryDir>

#include "StorageTestSupport.h"
#include "TestPaths.h"
#include "turmell/storage/Accounts.h"
#include "turmell/storage/AuditLog.h"
#include "turmell/storage/ContentCheck.h"

namespace turmell::test {
namespace {

using namespace turmell::storage;

// Everything that makes up a schema: tables with their columns, indexes, triggers.
QStringList schemaOf(Database& db) {
  QStringList out;
  QSqlQuery q(db.connection());
  EXPECT_TRUE(
      q.exec("SELECT type, name, tbl_name FROM sqlite_master WHERE name NOT LIKE "
             "'sqlite_%' ORDER BY type, name"));
  QStringList tables;
  while (q.next()) {
    out << q.value(0).toString() + " " + q.value(1).toString() + " on " + q.value(2).toString();
    if (q.value(0).toString() == "table") tables << q.value(1).toString();
  }
  for (const QString& t : tables) {
    QSqlQuery c(db.connection());
    EXPECT_TRUE(c.exec(QString("PRAGMA table_info(%1)").arg(t)));
    while (c.next())
      out << QString("%1.%2 %3 notnull=%4 default=%5")
                 .arg(t, c.value(1).toString(), c.value(2).toString(), c.value(3).toString(),
                      c.value(4).toString());
  }
  return out;
}

class FrozenSchema : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    ASSERT_TRUE(m_dir.isValid());
    const QString frozen = dataPath(QString("storage/schema-v%1.sqlite").arg(GetParam()));
    ASSERT_TRUE(QFile::exists(frozen))
        << frozen.toStdString() << " missing: every earlier schema needs a frozen file";
    m_path = m_dir.filePath("clinic.sqlite");
    ASSERT_TRUE(QFile::copy(frozen, m_path));
    QFile::setPermissions(m_path, QFile::ReadOwner | QFile::WriteOwner);
  }
  QTemporaryDir m_dir;
  QString m_path;
};

// Schema 9's baseline: every row of a migrated clinic matches its latest audit entry, and the
// trial the migration found crashed is sealed when it is marked interrupted. (The frozen files
// were filled by direct SQL, so their entries are listed as such; that is not a mismatch.)
TEST_P(FrozenSchema, MigratedRecordsMatchTheAuditLog) {
  OpenReport report;
  auto db = Database::open(DatabaseConfig::sqlite(m_path), &report);
  ASSERT_TRUE(db) << report.message.toStdString();
  const ContentReport r = checkContent(*db);
  ASSERT_TRUE(r.error.isEmpty()) << r.error.toStdString();
  EXPECT_TRUE(r.mismatches.empty())
      << r.mismatches.front().table.toStdString() << " " << r.mismatches.front().id << ": "
      << r.mismatches.front().detail.toStdString();
  EXPECT_GT(r.rowsChecked, 0);
  EXPECT_EQ(r.trialsSealed, static_cast<qint64>(report.recoveredTrials.size()));
}

TEST_P(FrozenSchema, MigratesForwardKeepingEveryRecord) {
  OpenReport report;
  auto db = Database::open(DatabaseConfig::sqlite(m_path), &report);
  ASSERT_TRUE(db) << report.message.toStdString();
  EXPECT_EQ(report.foundVersion, GetParam());
  EXPECT_EQ(report.version, kSchemaVersion);
  ClinicalRecords records(*db);

  const auto p = records.patientByIdentifier("H-0001");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->name, QString::fromUtf8("Núria Soler"));
  EXPECT_EQ(p->birthDate, QDate(1975, 2, 3));
  EXPECT_EQ(p->height_mm, 1650.0);
  EXPECT_EQ(p->notes, GetParam() >= 2 ? QString("frozen v2") : QString());
  EXPECT_EQ(records.patients().size(), 2u);

  const auto sessions = records.sessionsOfPatient(p->id);
  ASSERT_EQ(sessions.size(), 2u);
  const Session& baseline = sessions[1];
  EXPECT_EQ(baseline.notes, "baseline");
  EXPECT_EQ(baseline.calibrationId, GetParam() >= 2 ? std::optional<qint64>(1) : std::nullopt);
  const auto cal = records.calibration(1);
  ASSERT_TRUE(cal);
  ASSERT_TRUE(cal->sensors[3]);
  EXPECT_DOUBLE_EQ(cal->sensors[3]->offset_mm, 53.0);

  const auto trials = records.trialsOfSession(baseline.id);
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_EQ(trials[0].status, TrialStatus::Complete);
  EXPECT_EQ(records.samples(trials[0].id).size(), 4u);
  EXPECT_EQ(records.samples(trials[0].id)[2].counts[6], 702);
  EXPECT_EQ(records.samples(trials[0].id)[3].rawFrame, QByteArray::fromHex("C0FFEE03"));
  EXPECT_EQ(records.poses(trials[0].id).size(), 4u);
  // The capture that was killed before the migration is recovered, with its samples.
  EXPECT_EQ(trials[1].status, TrialStatus::Interrupted);
  EXPECT_EQ(trials[1].sampleCount, 2);
  EXPECT_EQ(trials[1].endedAt_ms, 1736499700005);
  EXPECT_EQ(records.resultsOfSession(baseline.id).size(), GetParam() >= 2 ? 1u : 0u);
  // Schema 6: the patients have no diagnosis, no involved side and are not archived; every
  // trial is included; an exclusion and an archive can be written after the migration.
  EXPECT_TRUE(p->diagnosis.isEmpty());
  EXPECT_FALSE(p->involvedSide);
  EXPECT_FALSE(p->archivedAt.isValid());
  for (const Trial& t : trials) EXPECT_FALSE(t.excluded);
  EXPECT_TRUE(records.setTrialExclusion(trials[0].id, true, "migrated, then excluded"));
  EXPECT_TRUE(records.trial(trials[0].id)->excluded);
  EXPECT_TRUE(records.archivePatient(p->id, true));
  ASSERT_TRUE(records.setTrialExclusion(trials[0].id, false, {}));

  // The audit log starts with a sealed baseline of what was there before it existed (schema 3);
  // a file written at schema 3 or later logged the inserts themselves.
  const ChainReport chain = verifyAuditChain(*db);
  EXPECT_TRUE(chain.ok) << chain.message.toStdString();
  const auto baselineEntries = auditEntries(*db, "patients");
  ASSERT_GE(baselineEntries.size(), 2u);
  EXPECT_EQ(baselineEntries[0].operation, GetParam() >= 3 ? "INSERT" : "BASELINE");
  EXPECT_TRUE(baselineEntries[0].newValues.contains("H-0001"));

  // Calibrations from before schema 4 have no readings or IMU check; new ones keep them.
  if (GetParam() < 4) {
    EXPECT_TRUE(cal->points.empty());
    EXPECT_FALSE(cal->imus[0]);
  }
  Calibration next = *cal;
  next.id = 0;
  next.calibratedAt = cal->calibratedAt.addDays(1);
  next.points = {{2, 300.0, 120.0, 0.25}};
  next.imus[1] = ImuCalibration{Eigen::Vector3d(0.5, -0.5, 0.25), 1.001, 2.0};
  const WriteResult added = records.addCalibration(next);
  ASSERT_TRUE(added) << added.error.toStdString();
  const auto inUse = records.calibrationInUse(cal->deviceId);
  ASSERT_TRUE(inUse);
  EXPECT_EQ(inUse->id, added.id);
  ASSERT_EQ(inUse->points.size(), 1u);
  EXPECT_EQ(inUse->points[0].counts, 300.0);
  ASSERT_TRUE(inUse->imus[1]);
  EXPECT_EQ(inUse->imus[1]->tilt_deg, 2.0);

  // New writes work on the migrated file.
  EXPECT_TRUE(records.addPatient(samplePatient("H-0003", "New After Migration")));

  // Schema 11: an account from schema 10 signs in as before, and its wrong passwords now count.
  if (GetParam() >= 10) {
    EXPECT_TRUE(authenticate(*db, "frozen.admin", "frozen v10 password").account);
    for (int i = 0; i < kMaxFailedSignIns; ++i) authenticate(*db, "frozen.admin", "wrong guess");
    EXPECT_TRUE(findAccount(*db, "frozen.admin")->lockedAt(QDateTime::currentDateTimeUtc()));
  }
}

TEST_P(FrozenSchema, MigratedSchemaEqualsANewDatabase) {
  auto migrated = Database::open(DatabaseConfig::sqlite(m_path));
  ASSERT_TRUE(migrated);
  auto fresh = Database::open(DatabaseConfig::sqlite(m_dir.filePath("fresh.sqlite")));
  ASSERT_TRUE(fresh);
  EXPECT_EQ(schemaOf(*migrated), schemaOf(*fresh));
}

TEST_P(FrozenSchema, AnUntouchedBackupOfTheOldVersionIsKept) {
  OpenReport report;
  { ASSERT_TRUE(Database::open(DatabaseConfig::sqlite(m_path), &report)); }
  ASSERT_FALSE(report.migrationBackup.isEmpty());
  ASSERT_TRUE(QFile::exists(report.migrationBackup));
  QSqlDatabase raw = QSqlDatabase::addDatabase("QSQLITE", "backup-check");
  raw.setDatabaseName(report.migrationBackup);
  ASSERT_TRUE(raw.open());
  {
    QSqlQuery q(raw);
    ASSERT_TRUE(q.exec("PRAGMA user_version"));
    ASSERT_TRUE(q.next());
    EXPECT_EQ(q.value(0).toInt(), GetParam());
    ASSERT_TRUE(q.exec("SELECT status FROM trials WHERE id = 2"));
    ASSERT_TRUE(q.next());
    EXPECT_EQ(q.value(0).toString(), "recording");
  }
  raw.close();
  raw = QSqlDatabase();
  QSqlDatabase::removeDatabase("backup-check");
}

TEST_P(FrozenSchema, IsRefusedWhenMigrationIsNotAllowed) {
  OpenOptions options;
  options.migrate = false;
  OpenReport report;
  EXPECT_FALSE(Database::open(DatabaseConfig::sqlite(m_path), options, &report));
  EXPECT_EQ(report.status, OpenStatus::MigrationFailed);
  EXPECT_TRUE(report.message.contains("older schema")) << report.message.toStdString();
}

std::vector<int> earlierSchemas() {
  std::vector<int> v;
  for (int i = 1; i < kSchemaVersion; ++i) v.push_back(i);
  return v;
}

INSTANTIATE_TEST_SUITE_P(EveryEarlierSchema, FrozenSchema, ::testing::ValuesIn(earlierSchemas()),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return "v" + std::to_string(i.param);
                         });

}  // namespace
}  // namespace turmell::test
