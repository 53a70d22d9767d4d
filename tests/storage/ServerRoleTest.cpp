// A clinic server's least-privilege application role (storage/ServerRoles.h, docs/security.md
// "The clinic server"): the tables' owner migrates and grants; the application's role writes a
// whole measured session through the real data path, and can neither change the schema, switch
// off the audit triggers nor rewrite the audit log. PostgreSQL only: needs TURMELL_TEST_PG (the
// owner) and TURMELL_TEST_PG_APP (the application's role), both from start-postgres.sh.
#include <gtest/gtest.h>

#include <QSqlError>
#include <QSqlQuery>

#include "StorageTestSupport.h"
#include "turmell/session/DemoSession.h"
#include "turmell/storage/AuditLog.h"
#include "turmell/storage/ContentCheck.h"
#include "turmell/storage/ServerRoles.h"

namespace turmell::test {
namespace {

using namespace turmell::storage;

class ServerRole : public BackendTest {
 protected:
  void SetUp() override {
    BackendTest::SetUp();
    if (IsSkipped()) return;
    const QString app = qEnvironmentVariable("TURMELL_TEST_PG_APP");
    if (app.isEmpty()) GTEST_SKIP() << "needs TURMELL_TEST_PG_APP (start-postgres.sh)";
    QString error;
    auto c = DatabaseConfig::postgres(app, &error);
    ASSERT_TRUE(c) << error.toStdString();
    m_app = *c;
    m_app.pgSchema = m_config.pgSchema;  // the owner's schema, dropped after the test
    m_app.actor = QStringLiteral("Clinic workstation");
  }

  // The owner's open migrates the schema; then the application's role gets its grants.
  void setUpServer() {
    auto owner = openOrFail();
    ASSERT_TRUE(owner);
    const ServerGrantReport grant = grantApplicationRole(*owner, m_app.pgUser);
    ASSERT_TRUE(grant.ok) << grant.message.toStdString();
    EXPECT_EQ(grant.auditLog, "audit_log");
    EXPECT_EQ(grant.readOnly, (QStringList{"secrets", "turmell_schema", "units"}));
    for (const char* t : {"patients", "sessions", "trials", "samples", "results", "accounts"})
      EXPECT_TRUE(grant.readWrite.contains(t)) << t;
    EXPECT_FALSE(grant.readWrite.contains("audit_log"));
    EXPECT_GT(grant.sequences, 0);
  }

  DatabaseConfig m_app;
};

// Each statement is refused by the server's privileges, not by the application.
void expectRefused(Database& db, const QString& statement) {
  QSqlQuery q(db.connection());
  EXPECT_FALSE(q.exec(statement)) << statement.toStdString();
  const QString why = q.lastError().text();
  EXPECT_TRUE(why.contains("permission denied") || why.contains("must be owner"))
      << statement.toStdString() << ": " << why.toStdString();
}

TEST_P(ServerRole, TheApplicationRoleMeasuresAWholeSessionAndCannotTouchTheSchemaOrTheLog) {
  setUpServer();
  OpenReport report;
  auto app = Database::open(m_app, &report);
  ASSERT_TRUE(app) << report.message.toStdString();
  ClinicalRecords records(*app);
  session::DemoOptions options;
  options.seed = 3;
  const session::DemoOutcome demo = session::runDemoSession(records, options);
  ASSERT_TRUE(demo.ok()) << demo.error.toStdString();
  EXPECT_GT(demo.resultId, 0);
  EXPECT_TRUE(verifyAuditChain(*app).ok);
  const ContentReport clean = checkContent(*app);
  EXPECT_TRUE(clean.ok) << clean.error.toStdString();
  EXPECT_GT(clean.trialsSealed, 0);

  for (const char* statement :
       {"DROP TABLE results", "ALTER TABLE results ADD COLUMN forged TEXT",
        "ALTER TABLE patients DISABLE TRIGGER ALL", "ALTER TABLE audit_log DISABLE TRIGGER ALL",
        "CREATE TABLE scratch (id INTEGER)", "CREATE SCHEMA scratch",
        "UPDATE audit_log SET who = 'nobody'", "UPDATE audit_log SET new_values = '{}'",
        "DELETE FROM audit_log", "TRUNCATE audit_log", "UPDATE secrets SET value = 'known'",
        "UPDATE turmell_schema SET version = 1", "DELETE FROM units",
        "CREATE OR REPLACE FUNCTION turmell_audit() RETURNS trigger LANGUAGE plpgsql AS "
        "$$ BEGIN RETURN NEW; END $$"})
    expectRefused(*app, QString::fromLatin1(statement));

  // What the role may do by hand, it cannot hide: a direct UPDATE is logged and db check names it.
  QSqlQuery q(app->connection());
  ASSERT_TRUE(q.exec(
      QStringLiteral("UPDATE results SET dorsiflexion_deg = 45 WHERE id = %1").arg(demo.resultId)))
      << q.lastError().text().toStdString();
  const ContentReport edited = checkContent(*app);
  EXPECT_FALSE(edited.ok);
  ASSERT_EQ(edited.directSql.size(), 1u);
  EXPECT_EQ(edited.directSql[0].table, "results");
  EXPECT_TRUE(edited.directSql[0].who.startsWith("direct SQL (" + m_app.pgUser))
      << edited.directSql[0].who.toStdString();
}

TEST_P(ServerRole, TheApplicationRoleDoesNotMigrateAndSaysWhoCan) {
  const QString hint =
      "turmell-cli db grant --database <the owner's settings> --role " + m_app.pgUser;
  {
    // No schema yet: the role may not create one.
    OpenReport report;
    EXPECT_FALSE(Database::open(m_app, &report));
    EXPECT_EQ(report.status, OpenStatus::MigrationFailed);
    EXPECT_TRUE(report.message.contains(hint)) << report.message.toStdString();
  }
  setUpServer();
  {
    // An older schema than this version's: the owner migrates it, not the application.
    auto owner = openOrFail();
    ASSERT_TRUE(owner);
    ASSERT_TRUE(
        QSqlQuery(owner->connection())
            .exec(
                QStringLiteral("UPDATE turmell_schema SET version = %1").arg(kSchemaVersion - 1)));
  }
  OpenReport report;
  EXPECT_FALSE(Database::open(m_app, &report));
  EXPECT_EQ(report.status, OpenStatus::MigrationFailed);
  EXPECT_TRUE(report.message.contains(QStringLiteral("has schema %1 and this version needs %2")
                                          .arg(kSchemaVersion - 1)
                                          .arg(kSchemaVersion)))
      << report.message.toStdString();
  EXPECT_TRUE(report.message.contains(hint)) << report.message.toStdString();
}

TEST_P(ServerRole, GrantsOnlyToARoleOfItsOwn) {
  auto owner = openOrFail();
  ASSERT_TRUE(owner);
  const auto refusal = [&](const QString& role) {
    const ServerGrantReport r = grantApplicationRole(*owner, role);
    EXPECT_FALSE(r.ok) << role.toStdString();
    return r.message.toStdString();
  };
  EXPECT_NE(refusal(m_config.pgUser).find("owns nothing"), std::string::npos);
  EXPECT_NE(refusal("turmell_no_such_role").find("does not exist"), std::string::npos);
  EXPECT_NE(refusal("Robert'); DROP TABLE patients; --").find("lower-case identifier"),
            std::string::npos);
  EXPECT_NE(refusal("postgres").find("superuser"), std::string::npos);

  QTemporaryDir dir;
  auto file = Database::open(DatabaseConfig::sqlite(dir.filePath("a.sqlite")));
  ASSERT_TRUE(file);
  const ServerGrantReport r = grantApplicationRole(*file, m_app.pgUser);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.message.contains("SQLite")) << r.message.toStdString();
}

INSTANTIATE_TEST_SUITE_P(Postgres, ServerRole, ::testing::Values(Backend::Postgres), backendName);

}  // namespace
}  // namespace turmell::test
