#include <gtest/gtest.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRandomGenerator>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <cmath>
#include <map>

#include "CliRunner.h"
#include "turmell/report/ReportData.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Database.h"

// turmell-cli demo, and the promise the report stands on: the stored result of a session equals
// 'turmell-cli fit' of 'turmell-cli export --poses' of that session, in every printed number.
namespace turmell::test {
namespace {

using namespace turmell::storage;

void expectVector(const QJsonValue& json, const Eigen::VectorXd& stored, const char* what) {
  const QJsonArray a = json.toArray();
  ASSERT_EQ(a.size(), stored.size()) << what;
  for (int i = 0; i < a.size(); ++i)
    EXPECT_EQ(a.at(i).toDouble(), stored[i]) << what << "[" << i << "]";
}

// JSON null for a value the fit could not give; the stored result then holds no value.
void expectOptional(const QJsonValue& json, const std::optional<double>& stored, const char* what) {
  if (json.isNull()) {
    EXPECT_FALSE(stored) << what;
  } else {
    ASSERT_TRUE(stored) << what;
    EXPECT_EQ(json.toDouble(), *stored) << what;
  }
}

void expectAxis(const QJsonObject& fit, const AxisResult& stored, const char* name) {
  SCOPED_TRACE(name);
  expectVector(fit.value("direction"), stored.direction, "direction");
  expectVector(fit.value("point"), stored.point_mm, "point");
  ASSERT_TRUE(stored.plucker);
  expectVector(fit.value("plucker"), *stored.plucker, "plucker");
  expectOptional(fit.value("direction_ci95_deg"), stored.directionCi95_deg, "direction_ci95_deg");
  expectOptional(fit.value("point_ci95_mm"), stored.pointCi95_mm, "point_ci95_mm");
  ASSERT_TRUE(stored.identifiable);
  EXPECT_EQ(fit.value("identifiable").toBool(), *stored.identifiable);
  expectOptional(fit.value("range_deg"), stored.range_deg, "range_deg");
  EXPECT_EQ(fit.value("reason").toString(), stored.reason);
}

// Exports the session's poses, fits them with the CLI and compares with the stored result.
void expectExportFitEqualsStoredResult(const QString& database, qint64 sessionId, qint64 resultId,
                                       const QString& dir) {
  const QString poses = dir + QStringLiteral("/session-%1.csv").arg(sessionId);
  const CliResult exported = runCli({"export", "--database", database, "--session",
                                     QString::number(sessionId), "--poses", poses});
  ASSERT_EQ(exported.exitCode, 0) << exported.errLine().toStdString();
  const CliResult fitted = runCli({"fit", "--poses", poses, "--json"});
  ASSERT_EQ(fitted.exitCode, 0) << fitted.errLine().toStdString();
  const QJsonObject fit = fitted.json();

  QString error;
  auto config = DatabaseConfig::fromString(database, &error);
  ASSERT_TRUE(config) << error.toStdString();
  auto db = Database::open(*config);
  ASSERT_TRUE(db);
  ClinicalRecords records(*db);
  const auto stored = records.result(resultId);
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->sessionId, sessionId);
  EXPECT_EQ(fit.value("method").toString(), stored->method);
  expectAxis(fit.value("tc").toObject(), stored->tc, "tc");
  expectAxis(fit.value("st").toObject(), stored->st, "st");
  const QJsonObject rom = fit.value("rom").toObject();
  expectOptional(rom.value("dorsiflexion_deg"), stored->dorsiflexion_deg, "dorsiflexion_deg");
  expectOptional(rom.value("plantarflexion_deg"), stored->plantarflexion_deg, "plantarflexion");
  expectOptional(rom.value("inversion_deg"), stored->inversion_deg, "inversion_deg");
  expectOptional(rom.value("eversion_deg"), stored->eversion_deg, "eversion_deg");
  expectOptional(rom.value("dorsiflexion_ci95_deg"), stored->dorsiflexionCi95_deg, "dorsi ci");
  expectOptional(rom.value("plantarflexion_ci95_deg"), stored->plantarflexionCi95_deg,
                 "plantar ci");
  expectOptional(rom.value("inversion_ci95_deg"), stored->inversionCi95_deg, "inversion ci");
  expectOptional(rom.value("eversion_ci95_deg"), stored->eversionCi95_deg, "eversion ci");
  expectOptional(fit.value("rms_mm"), stored->rms_mm, "rms_mm");
  ASSERT_TRUE(stored->neutralSamples && stored->flexionSamples && stored->inversionSamples);
  EXPECT_EQ(fit.value("samples").toInteger(),
            *stored->neutralSamples + *stored->flexionSamples + *stored->inversionSamples);
  ASSERT_TRUE(stored->solver);
  EXPECT_EQ(fit.value("converged").toBool(), stored->solver->converged);
}

TEST(DemoCli, LeftThenRightSessionsInOneDatabaseEachReproducedByExportAndFit) {
  QTemporaryDir dir;
  const QString db = dir.filePath("demo.sqlite");
  const CliResult left = runCli({"demo", "--database", db, "--patient", "Laia Demo", "--side",
                                 "left", "--seed", "3", "--json"});
  ASSERT_EQ(left.exitCode, 0) << left.errLine().toStdString();
  const QJsonObject l = left.json();
  EXPECT_EQ(l.value("database").toString(), db);
  EXPECT_EQ(l.value("side").toString(), "left");
  EXPECT_EQ(l.value("trials").toArray().size(), 5);
  EXPECT_GT(l.value("result").toInteger(), 0);

  const CliResult right = runCli({"demo", "--database", db, "--patient", "Laia Demo", "--side",
                                  "right", "--seed", "4", "--json"});
  ASSERT_EQ(right.exitCode, 0) << right.errLine().toStdString();
  const QJsonObject r = right.json();
  EXPECT_EQ(r.value("patient").toInteger(), l.value("patient").toInteger());
  EXPECT_NE(r.value("session").toInteger(), l.value("session").toInteger());
  EXPECT_EQ(r.value("side").toString(), "right");

  expectExportFitEqualsStoredResult(db, l.value("session").toInteger(),
                                    l.value("result").toInteger(), dir.path());
  expectExportFitEqualsStoredResult(db, r.value("session").toInteger(),
                                    r.value("result").toInteger(), dir.path());
}

// As a clinic server runs it (docs/security.md, "The clinic server"): the tables' owner sets the
// schema up with 'db grant', and everything else runs as the application's role, which owns
// nothing: the demo session, export, fit and db check.
TEST(DemoCli, OnPostgresqlTheResultIsReproducedByExportAndFitToo) {
  const QString settings = qEnvironmentVariable("TURMELL_TEST_PG");
  const QString appSettings = qEnvironmentVariable("TURMELL_TEST_PG_APP");
  if (settings.isEmpty() || appSettings.isEmpty())
    GTEST_SKIP() << "needs TURMELL_TEST_PG and TURMELL_TEST_PG_APP "
                    "(tests/storage/start-postgres.sh)";
  const QString schema = QStringLiteral("turmell_demo_cli_%1")
                             .arg(QRandomGenerator::global()->generate64() % 1000000000ULL);
  const QString owner = QStringLiteral("postgresql:%1 schema=%2").arg(settings, schema);
  const QString db = QStringLiteral("postgresql:%1 schema=%2").arg(appSettings, schema);
  auto appConfig = DatabaseConfig::postgres(appSettings);
  ASSERT_TRUE(appConfig);
  const QString role = appConfig->pgUser;
  QTemporaryDir dir;

  // Before the owner has made the schema, the application's role is told who can.
  const CliResult early = runCli({"demo", "--database", db});
  EXPECT_EQ(early.exitCode, 1);
  EXPECT_TRUE(early.errLine().contains("turmell-cli db grant")) << early.errLine().toStdString();

  const CliResult grant = runCli({"db", "grant", "--database", owner, "--role", role, "--json"});
  ASSERT_EQ(grant.exitCode, 0) << grant.errLine().toStdString();
  EXPECT_EQ(grant.json().value("role").toString(), role);
  EXPECT_EQ(grant.json().value("append_and_seal").toString(), "audit_log");
  EXPECT_TRUE(grant.json().value("read_write").toArray().contains(QJsonValue("patients")));
  EXPECT_TRUE(grant.json().value("read_only").toArray().contains(QJsonValue("secrets")));
  // Granted again (after an upgrade): the same, without error.
  EXPECT_EQ(runCli({"db", "grant", "--database", owner, "--role", role}).exitCode, 0);

  const CliResult demo = runCli({"demo", "--database", db, "--json"});
  EXPECT_EQ(demo.exitCode, 0) << demo.errLine().toStdString();
  if (demo.exitCode == 0)
    expectExportFitEqualsStoredResult(db, demo.json().value("session").toInteger(),
                                      demo.json().value("result").toInteger(), dir.path());
  const CliResult check = runCli({"db", "check", "--database", db});
  EXPECT_EQ(check.exitCode, 0) << check.errLine().toStdString();

  // The owner is no application role, and an SQLite file has no roles.
  const CliResult self = runCli(
      {"db", "grant", "--database", owner, "--role", DatabaseConfig::postgres(settings)->pgUser});
  EXPECT_EQ(self.exitCode, 1);
  EXPECT_TRUE(self.errLine().contains("owns nothing")) << self.errLine().toStdString();
  const CliResult sqlite =
      runCli({"db", "grant", "--database", dir.filePath("a.sqlite"), "--role", role});
  EXPECT_EQ(sqlite.exitCode, 2);
  EXPECT_TRUE(sqlite.errLine().contains("PostgreSQL")) << sqlite.errLine().toStdString();
  {
    auto config = DatabaseConfig::postgres(settings);
    ASSERT_TRUE(config);
    QSqlDatabase c = QSqlDatabase::addDatabase("QPSQL", "demo-cli-drop");
    c.setHostName(config->pgHost);
    c.setPort(config->pgPort);
    c.setDatabaseName(config->pgDatabase);
    c.setUserName(config->pgUser);
    c.setPassword(config->pgPassword);
    c.setConnectOptions(config->postgresConnectOptions());
    if (c.open()) QSqlQuery(c).exec(QStringLiteral("DROP SCHEMA IF EXISTS %1 CASCADE").arg(schema));
    c.close();
  }
  QSqlDatabase::removeDatabase("demo-cli-drop");
}

TEST(DemoCli, SameSeedGivesTheSameNumbers) {
  QTemporaryDir dir;
  const QString a = dir.filePath("a.sqlite");
  const QString b = dir.filePath("b.sqlite");
  for (const QString& db : {a, b})
    ASSERT_EQ(runCli({"demo", "--database", db, "--seed", "11", "--json"}).exitCode, 0);
  auto first = Database::open(DatabaseConfig::sqlite(a));
  auto second = Database::open(DatabaseConfig::sqlite(b));
  ASSERT_TRUE(first && second);
  ClinicalRecords ra(*first), rb(*second);
  const auto x = ra.resultsOfSession(1);
  const auto y = rb.resultsOfSession(1);
  ASSERT_EQ(x.size(), 1u);
  ASSERT_EQ(y.size(), 1u);
  EXPECT_EQ(x[0].tc.direction, y[0].tc.direction);
  EXPECT_EQ(x[0].tc.point_mm, y[0].tc.point_mm);
  EXPECT_EQ(x[0].st.direction, y[0].st.direction);
  EXPECT_EQ(x[0].st.point_mm, y[0].st.point_mm);
  EXPECT_EQ(x[0].inversion_deg, y[0].inversion_deg);
  EXPECT_EQ(x[0].rms_mm, y[0].rms_mm);
  EXPECT_EQ(x[0].parameters, y[0].parameters);
}

TEST(DemoCli, PrintsASummaryWithoutJson) {
  QTemporaryDir dir;
  const CliResult r = runCli({"demo", "--database", dir.filePath("d.sqlite")});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const QString text = QString::fromUtf8(r.out);
  EXPECT_TRUE(text.startsWith("Demo session 1 (left ankle) of patient 1")) << text.toStdString();
  EXPECT_TRUE(text.contains("TC axis: direction")) << text.toStdString();
  EXPECT_TRUE(text.contains("ROM: dorsiflexion")) << text.toStdString();
}

// A snagged wire in the first flexion trial: the demo's IMU check names it in that trial only,
// and 'db check --json' finds the same from the stored samples.
TEST(DemoCli, AnInjectedSnagIsNamedWarnedAboutAndLeftOutOfTheReproducibleFit) {
  QTemporaryDir dir;
  const QString db = dir.filePath("d.sqlite");
  const CliResult r =
      runCli({"demo", "--database", db, "--fault", "snag", "--fault-sensor", "l2M1", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const QJsonArray checks = r.json().value("imu_checks").toArray();
  ASSERT_EQ(checks.size(), 5);
  std::map<qint64, QJsonArray> demoFaults;
  for (const QJsonValue& v : checks) {
    const QJsonObject c = v.toObject();
    EXPECT_TRUE(c.value("checked").toBool());
    const QJsonArray faults = c.value("faults").toArray();
    demoFaults[c.value("trial").toInteger()] = faults;
    if (c.value("fault_injected").toBool()) {
      EXPECT_EQ(c.value("kind").toString(), "flexion");
      ASSERT_EQ(faults.size(), 1);
      EXPECT_EQ(faults[0].toObject().value("kind").toString(), "wire_snag");
      EXPECT_EQ(faults[0].toObject().value("sensor").toString(), "l2M1");
    } else {
      EXPECT_TRUE(faults.isEmpty()) << c.value("trial").toInteger();
    }
  }
  const CliResult check = runCli({"db", "check", "--database", db, "--json"});
  ASSERT_EQ(check.exitCode, 0) << check.errLine().toStdString();
  const QJsonArray trials = check.json().value("trials").toArray();
  ASSERT_EQ(trials.size(), 5);
  for (const QJsonValue& v : trials) {
    const QJsonObject t = v.toObject();
    EXPECT_EQ(t.value("faults").toArray(), demoFaults[t.value("id").toInteger()])
        << t.value("id").toInteger();
  }
  // Not accepted silently: one warning line naming the trial, the fault, the wire and the
  // samples left out; the result's fit lists the same and leaves them out of the export too.
  qint64 faultedTrial = 0;
  int excluded = 0;
  for (const QJsonValue& v : r.json().value("fit_imu_check").toArray()) {
    const QJsonObject c = v.toObject();
    if (c.value("faults").toArray().isEmpty()) {
      EXPECT_EQ(c.value("excluded_samples").toInt(), 0);
      continue;
    }
    faultedTrial = c.value("trial").toInteger();
    excluded = c.value("excluded_samples").toInt();
    EXPECT_EQ(c.value("faults").toArray()[0].toObject().value("sensor").toString(), "l2M1");
  }
  ASSERT_GT(faultedTrial, 0);
  EXPECT_GT(excluded, 0);
  const QString warning = r.errLine();
  EXPECT_TRUE(warning.contains(
      QStringLiteral("warning: trial %1 (flexion): wire_snag on wire l2M1").arg(faultedTrial)))
      << warning.toStdString();
  EXPECT_TRUE(warning.contains(QStringLiteral("%1 of ").arg(excluded))) << warning.toStdString();
  EXPECT_EQ(warning.count(QLatin1Char('\n')), 0) << "one line";
  expectExportFitEqualsStoredResult(db, r.json().value("session").toInteger(),
                                    r.json().value("result").toInteger(), dir.path());

  const CliResult bad = runCli({"demo", "--database", db, "--fault", "slack"});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_TRUE(bad.errLine().contains("--fault-sensor")) << bad.errLine().toStdString();
}

// A base that slips during the first flexion trial: the trial is not left out but turned back
// into its starting frame by the base gyro, the warning says so, the fit estimates the slip's
// translation, and the exported poses (with their offset columns) refit to the stored result.
TEST(DemoCli, AnInjectedBaseSlipIsTurnedBackAndTheExportStillReproducesTheFit) {
  QTemporaryDir dir;
  const QString db = dir.filePath("d.sqlite");
  const CliResult r = runCli({"demo", "--database", db, "--fault", "base_slip", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  int slipped = 0;
  for (const QJsonValue& v : r.json().value("fit_imu_check").toArray()) {
    const QJsonObject c = v.toObject();
    EXPECT_EQ(c.value("excluded_samples").toInt(), 0);
    if (c.value("faults").toArray().isEmpty()) {
      EXPECT_EQ(c.value("reframed_samples").toInt(), 0);
      continue;
    }
    ++slipped;
    EXPECT_EQ(c.value("faults").toArray()[0].toObject().value("kind").toString(), "base_slip");
    EXPECT_GT(c.value("reframed_samples").toInt(), 1500);
    EXPECT_NEAR(c.value("slip_rotation_deg").toDouble(), 3.0, 0.15);
  }
  EXPECT_EQ(slipped, 1);
  const QString warning = r.errLine();
  EXPECT_TRUE(warning.contains("base_slip")) << warning.toStdString();
  EXPECT_TRUE(warning.contains("turned back by the base")) << warning.toStdString();
  EXPECT_FALSE(warning.contains("left out")) << warning.toStdString();
  const qint64 session = r.json().value("session").toInteger();
  expectExportFitEqualsStoredResult(db, session, r.json().value("result").toInteger(), dir.path());
  QFile poses(dir.filePath(QStringLiteral("session-%1.csv").arg(session)));
  ASSERT_TRUE(poses.open(QIODevice::ReadOnly));
  EXPECT_TRUE(poses.readAll().contains("C_z,offset_group,offset_scale\n"));

  // The report compares the model with the poses as the fit saw them: the slipped trial's model
  // residual is a clean trial's (about 0.5 mm), not the 3.9 mm of its stored, slipped poses.
  auto db2 = Database::open(DatabaseConfig::sqlite(db));
  ASSERT_TRUE(db2);
  ClinicalRecords records(*db2);
  QString error;
  const auto data = turmell::report::loadReportData(records, session, &error);
  ASSERT_TRUE(data) << error.toStdString();
  int checked = 0;
  for (const turmell::report::TrialReport& t : data->trials) {
    ASSERT_TRUE(t.modelResidual_mm) << t.trial.id;
    EXPECT_LT(*t.modelResidual_mm, 0.8) << "trial " << t.trial.id;
    if (t.imuCheck && !t.imuCheck->faults.empty()) {
      ++checked;
      ASSERT_TRUE(t.imuCheck->slipOffset_mm) << "the stored result keeps the fitted shift";
      EXPECT_LT((*t.imuCheck->slipOffset_mm - Eigen::Vector3d(0.0, 2.0, -2.0)).norm(), 0.5);
    }
  }
  EXPECT_EQ(checked, 1);
}

TEST(DemoCli, BadArgumentsAreNamed) {
  QTemporaryDir dir;
  const QString db = dir.filePath("d.sqlite");
  const CliResult noDb = runCli({"demo"});
  EXPECT_EQ(noDb.exitCode, 2);
  EXPECT_TRUE(noDb.errLine().contains("--database")) << noDb.errLine().toStdString();
  const CliResult side = runCli({"demo", "--database", db, "--side", "middle"});
  EXPECT_EQ(side.exitCode, 2);
  EXPECT_TRUE(side.errLine().contains("middle")) << side.errLine().toStdString();
  const CliResult seed = runCli({"demo", "--database", db, "--seed", "-4"});
  EXPECT_EQ(seed.exitCode, 2);
  EXPECT_TRUE(seed.errLine().contains("--seed")) << seed.errLine().toStdString();
  EXPECT_EQ(runCli({"demo", "--database", db, "--patient", "  "}).exitCode, 2);
  EXPECT_EQ(runCli({"demo", "--database", db, "stray"}).exitCode, 2);
  EXPECT_EQ(runCli({"demo", "--database", ":memory:"}).exitCode, 2);
  EXPECT_EQ(runCli({"demo", "--database", "postgresql:port=x dbname=y"}).exitCode, 2);
  // A path under a regular file cannot become a database.
  QFile plain(dir.filePath("plain.txt"));
  ASSERT_TRUE(plain.open(QIODevice::WriteOnly));
  plain.close();
  const CliResult unwritable = runCli({"demo", "--database", dir.filePath("plain.txt/d.sqlite")});
  EXPECT_EQ(unwritable.exitCode, 1);
  EXPECT_FALSE(unwritable.errLine().isEmpty());
  EXPECT_EQ(unwritable.errLine().count('\n'), 0) << "one line";
  EXPECT_FALSE(QFile::exists(db)) << "no database is created on a usage error";
}

}  // namespace
}  // namespace turmell::test
