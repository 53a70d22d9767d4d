#include <gtest/gtest.h>

#include <QFile>
#include <QRandomGenerator>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>

#include "turmell/report/ReportData.h"
#include "turmell/report/ReportExport.h"
#include "turmell/session/DemoSession.h"
#include "turmell/storage/AuditLog.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Database.h"

// The export's audit entry on the server backend: PostgreSQL from TURMELL_TEST_PG (see
// tests/storage/start-postgres.sh), in a schema of its own that is dropped afterwards.
namespace turmell::test {
namespace {

using namespace turmell::report;

TEST(ReportOnPostgres, RecordsTheExportInTheSealedAuditChain) {
  const QString settings = qEnvironmentVariable("TURMELL_TEST_PG");
  if (settings.isEmpty()) GTEST_SKIP() << "needs TURMELL_TEST_PG (tests/storage/start-postgres.sh)";
  QString error;
  auto config = storage::DatabaseConfig::postgres(settings, &error);
  ASSERT_TRUE(config) << error.toStdString();
  config->pgSchema = QStringLiteral("turmell_report_%1")
                         .arg(QRandomGenerator::global()->generate64() % 1000000000000ULL);
  config->actor = QStringLiteral("Report Test");
  QTemporaryDir dir;
  {
    storage::OpenReport open;
    auto db = storage::Database::open(*config, &open);
    ASSERT_TRUE(db) << open.message.toStdString();
    storage::ClinicalRecords records(*db);
    session::DemoOptions options;
    options.flexionTrials = 1;
    options.inversionTrials = 1;
    const session::DemoOutcome demo = session::runDemoSession(records, options);
    ASSERT_TRUE(demo.ok()) << demo.error.toStdString();
    const auto data = loadReportData(records, demo.sessionId, &error);
    ASSERT_TRUE(data && data->result) << error.toStdString();
    const QString path = dir.filePath(QStringLiteral("report.pdf"));
    const ExportOutcome out = exportReport(*db, *data, {}, ExportFormat::Pdf, path);
    ASSERT_TRUE(out.ok) << out.message.toStdString();
    EXPECT_TRUE(QFile::exists(path));
    const auto entries = storage::auditEntries(*db, QStringLiteral("sessions"), demo.sessionId);
    ASSERT_FALSE(entries.empty());
    EXPECT_EQ(entries.back().operation, QStringLiteral("EXPORT"));
    EXPECT_TRUE(entries.back().chainSeq.has_value());
    EXPECT_TRUE(entries.back().newValues.contains(out.sha256));
    const storage::ChainReport chain = storage::verifyAuditChain(*db);
    EXPECT_TRUE(chain.ok) << chain.message.toStdString();
  }
  {
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), QStringLiteral("drop"));
    db.setHostName(config->pgHost);
    db.setPort(config->pgPort);
    db.setDatabaseName(config->pgDatabase);
    db.setUserName(config->pgUser);
    db.setPassword(config->pgPassword);
    db.setConnectOptions(config->postgresConnectOptions());
    if (db.open())
      QSqlQuery(db).exec(QStringLiteral("DROP SCHEMA IF EXISTS %1 CASCADE").arg(config->pgSchema));
    db.close();
  }
  QSqlDatabase::removeDatabase(QStringLiteral("drop"));
}

}  // namespace
}  // namespace turmell::test
