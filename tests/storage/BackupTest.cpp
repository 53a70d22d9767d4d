#include <gtest/gtest.h>

#include <QDateTime>
#include <QFile>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QThread>

#include "StorageTestSupport.h"
#include "turmell/storage/AuditLog.h"
#include "turmell/storage/Backup.h"
#include "turmell/storage/CaptureWriter.h"

namespace turmell::test {
namespace {

using namespace turmell::storage;

class BackupRestore : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(m_dir.isValid()); }
  QString path(const char* name) { return m_dir.filePath(QLatin1String(name)); }
  QTemporaryDir m_dir;
};

TEST_F(BackupRestore, BackupIsAConsistentSnapshotWhileAnotherConnectionWrites) {
  auto db = Database::open(DatabaseConfig::sqlite(path("live.sqlite")));
  ASSERT_TRUE(db);
  ClinicalRecords records(*db);
  for (int i = 0; i < 20; ++i)
    ASSERT_TRUE(records.addPatient(samplePatient(QString("H-%1").arg(i), QString("P%1").arg(i))));

  // A second connection is in the middle of a write transaction.
  auto other = Database::open(DatabaseConfig::sqlite(path("live.sqlite")));
  ASSERT_TRUE(other);
  QString error;
  ASSERT_TRUE(other->begin(true, &error)) << error.toStdString();
  QSqlQuery q(other->connection());
  ASSERT_TRUE(q.exec("INSERT INTO patients (identifier, name) VALUES ('H-new', 'Uncommitted')"));

  const BackupReport b = backupDatabase(*db, path("backup.sqlite"));
  ASSERT_TRUE(b.ok) << b.message.toStdString();
  ASSERT_TRUE(other->commit(&error)) << error.toStdString();

  auto copy = Database::open(DatabaseConfig::sqlite(path("backup.sqlite")));
  ASSERT_TRUE(copy);
  ClinicalRecords copied(*copy);
  EXPECT_EQ(copied.patients().size(), 20u);
  EXPECT_FALSE(copied.patientByIdentifier("H-new"));
  EXPECT_TRUE(verifyAuditChain(*copy).ok);
  EXPECT_EQ(records.patients().size(), 21u);
}

TEST_F(BackupRestore, BackupsDuringACaptureAreIntact) {
  auto db = Database::open(DatabaseConfig::sqlite(path("live.sqlite")));
  ASSERT_TRUE(db);
  ClinicalRecords records(*db);
  Session s;
  s.patientId = records.addPatient(samplePatient("H-1", "Anna")).id;
  s.startedAt = QDateTime::currentDateTimeUtc();
  const qint64 trial = records.beginTrial(records.addSession(s).id, TrialKind::Neutral, 0).id;
  CaptureWriter writer(DatabaseConfig::sqlite(path("live.sqlite")), trial);
  qint64 seq = 0;
  for (int round = 0; round < 5; ++round) {
    for (int i = 0; i < 200; ++i, ++seq) writer.push(syntheticSample(seq, seq));
    QThread::msleep(30);
    const BackupReport b = backupFile(path("live.sqlite"), path("during.sqlite"));
    ASSERT_TRUE(b.ok) << b.message.toStdString();
    auto copy = Database::open(DatabaseConfig::sqlite(path("during.sqlite")));
    ASSERT_TRUE(copy);
    const auto samples = ClinicalRecords(*copy).samples(trial);
    for (std::size_t i = 0; i < samples.size(); ++i)
      ASSERT_EQ(samples[i].deviceSequence, qint64(i));
  }
  writer.finish();
}

TEST_F(BackupRestore, RestoreBringsTheBackupBackAndKeepsTheReplacedFile) {
  {
    auto db = Database::open(DatabaseConfig::sqlite(path("records.sqlite")));
    ASSERT_TRUE(db);
    ClinicalRecords records(*db);
    ASSERT_TRUE(records.addPatient(samplePatient("H-1", "Anna")));
    ASSERT_TRUE(backupDatabase(*db, path("monday.sqlite")).ok);
    ASSERT_TRUE(records.addPatient(samplePatient("H-2", "Bruno")));
  }
  // The live file is then damaged.
  {
    QFile f(path("records.sqlite"));
    ASSERT_TRUE(f.open(QIODevice::ReadWrite));
    f.seek(0);
    f.write("garbage garbage garbage");
  }
  ASSERT_FALSE(Database::open(DatabaseConfig::sqlite(path("records.sqlite"))));

  const BackupReport r = restoreDatabase(path("monday.sqlite"), path("records.sqlite"));
  ASSERT_TRUE(r.ok) << r.message.toStdString();
  EXPECT_TRUE(QFile::exists(path("records.sqlite.before-restore")));
  auto db = Database::open(DatabaseConfig::sqlite(path("records.sqlite")));
  ASSERT_TRUE(db);
  ClinicalRecords records(*db);
  EXPECT_TRUE(records.patientByIdentifier("H-1"));
  EXPECT_FALSE(records.patientByIdentifier("H-2"));
  EXPECT_TRUE(verifyAuditChain(*db).ok);
}

TEST_F(BackupRestore, RestoreRefusesForeignOrDamagedBackupsAndLeavesTheTargetAlone) {
  {
    auto db = Database::open(DatabaseConfig::sqlite(path("records.sqlite")));
    ASSERT_TRUE(db);
    ASSERT_TRUE(ClinicalRecords(*db).addPatient(samplePatient("H-1", "Anna")));
  }
  {
    QFile f(path("notes.txt"));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("not a backup");
  }
  const BackupReport r = restoreDatabase(path("notes.txt"), path("records.sqlite"));
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.message.contains("not a Turmell backup")) << r.message.toStdString();
  auto db = Database::open(DatabaseConfig::sqlite(path("records.sqlite")));
  ASSERT_TRUE(db);
  EXPECT_TRUE(ClinicalRecords(*db).patientByIdentifier("H-1"));
}

}  // namespace
}  // namespace turmell::test
