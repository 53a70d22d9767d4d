// turmell-cli account and the sign-in of the commands that read or change clinical data (issue
// 18, app/cli/SignIn.h): the demo database's single-user mode, the first administrator of a
// database without accounts, --user with --password-file, the roles' gates (a researcher gets
// pseudonymised exports only), and the audit log naming the account.
#include <gtest/gtest.h>

#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>

#include <sys/stat.h>

#include "CliRunner.h"
#include "turmell/storage/AuditLog.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/ContentCheck.h"
#include "turmell/storage/Database.h"

namespace turmell::test {
namespace {

// A password file of mode `mode`.
QString passwordFile(const QTemporaryDir& dir, const QString& name, const QByteArray& password,
                     int mode = 0600) {
  const QString path = dir.filePath(name);
  QFile f(path);
  EXPECT_TRUE(f.open(QIODevice::WriteOnly));
  f.write(password + "\n");
  f.close();
  ::chmod(QFile::encodeName(path).constData(), static_cast<mode_t>(mode));
  return path;
}

std::unique_ptr<storage::Database> openReadOnly(const QString& path) {
  storage::OpenOptions o;
  o.readOnly = true;
  return storage::Database::open(storage::DatabaseConfig::sqlite(path), o);
}

TEST(AccountCli, ADemoDatabaseIsSingleUserUntilAnotherAccountIsAdded) {
  QTemporaryDir dir;
  const QString db = dir.filePath("demo.sqlite");
  const CliResult demo = runCli({"demo", "--database", db, "--json"});
  ASSERT_EQ(demo.exitCode, 0) << demo.errLine().toStdString();
  const QString session = QString::number(demo.json().value("session").toInteger());

  // Single-user: no sign-in, acting as the documented demo administrator.
  const CliResult list = runCli({"account", "list", "--database", db, "--json"});
  ASSERT_EQ(list.exitCode, 0) << list.errLine().toStdString();
  EXPECT_EQ(list.json().value("access").toString(), QStringLiteral("single-user"));
  const QJsonArray accounts = list.json().value("accounts").toArray();
  ASSERT_EQ(accounts.size(), 1);
  EXPECT_EQ(accounts[0].toObject().value("name").toString(), QStringLiteral("demo"));
  EXPECT_EQ(accounts[0].toObject().value("role").toString(), QStringLiteral("administrator"));
  EXPECT_TRUE(accounts[0].toObject().value("demo").toBool());
  const CliResult check = runCli({"db", "check", "--database", db, "--json"});
  EXPECT_EQ(check.exitCode, 0) << check.errLine().toStdString();
  EXPECT_EQ(check.json().value("access").toString(), QStringLiteral("single-user"));
  // A demo database takes no real patient's measurement.
  const CliResult real =
      runCli({"capture", "--port", dir.filePath("no-such-port"), "--database", db, "--patient",
              "Real Person", "--side", "left", "--trial", "neutral", "--seconds", "1"});
  EXPECT_EQ(real.exitCode, 1);
  EXPECT_TRUE(real.errLine().contains("demo database")) << real.errLine().toStdString();

  // Another account ends single-user mode: from now on every command signs in.
  const QString alicePw = passwordFile(dir, "alice.pw", "alice's long password");
  const QString demoPw = passwordFile(dir, "demo.pw", "turmell-demo");
  const QString ritaPw = passwordFile(dir, "rita.pw", "rita's long password");
  const CliResult add = runCli({"account", "add", "alice", "--role", "clinician", "--full-name",
                                "Alice Ortega", "--new-password-file", alicePw, "--database", db});
  ASSERT_EQ(add.exitCode, 0) << add.errLine().toStdString();
  const QStringList csv{"report",    "--database", db,
                        "--session", session,      "--format",
                        "csv",       "--out",      dir.filePath("results.csv")};
  const CliResult anonymous = runCli(csv);
  EXPECT_EQ(anonymous.exitCode, 2);
  EXPECT_TRUE(anonymous.errLine().contains("sign in with --user"))
      << anonymous.errLine().toStdString();
  EXPECT_FALSE(QFile::exists(dir.filePath("results.csv")));
  const CliResult wrong = runCli(csv + QStringList{"--user", "alice", "--password-file", ritaPw});
  EXPECT_EQ(wrong.exitCode, 1);
  EXPECT_EQ(wrong.errLine(),
            QStringLiteral("turmell-cli report: the account name or the password is wrong"));
  const CliResult alice = runCli(csv + QStringList{"--user", "alice", "--password-file", alicePw});
  EXPECT_EQ(alice.exitCode, 0) << alice.errLine().toStdString();
  EXPECT_TRUE(QFile::exists(dir.filePath("results.csv")));
  // The password from standard input.
  const CliResult piped =
      runCli({"account", "list", "--database", db, "--user", "demo", "--password-file", "-"},
             "turmell-demo\n");
  EXPECT_EQ(piped.exitCode, 0) << piped.errLine().toStdString();
  EXPECT_TRUE(QString::fromUtf8(piped.out).contains("alice")) << piped.out.toStdString();
  // A clinician manages no accounts.
  const CliResult notAdmin =
      runCli({"account", "add", "rita", "--role", "researcher", "--new-password-file", ritaPw,
              "--database", db, "--user", "alice", "--password-file", alicePw});
  EXPECT_EQ(notAdmin.exitCode, 1);
  EXPECT_TRUE(notAdmin.errLine().contains("only an administrator"))
      << notAdmin.errLine().toStdString();

  // A researcher: pseudonymised exports only.
  ASSERT_EQ(runCli({"account", "add", "rita", "--role", "researcher", "--new-password-file", ritaPw,
                    "--database", db, "--user", "demo", "--password-file", demoPw})
                .exitCode,
            0);
  const QStringList asRita{"--user", "rita", "--password-file", ritaPw};
  const CliResult ritaReport = runCli(csv + asRita);
  EXPECT_EQ(ritaReport.exitCode, 1);
  EXPECT_TRUE(ritaReport.errLine().contains("pseudonymised")) << ritaReport.errLine().toStdString();
  const QString fhir = dir.filePath("bundle.json");
  const CliResult named = runCli(
      QStringList{"export", "--database", db, "--session", session, "--fhir", fhir} + asRita);
  EXPECT_EQ(named.exitCode, 1);
  EXPECT_FALSE(QFile::exists(fhir));
  const CliResult pseudonymised = runCli(QStringList{"export", "--database", db, "--session",
                                                     session, "--fhir", fhir, "--pseudonymise"} +
                                         asRita);
  EXPECT_EQ(pseudonymised.exitCode, 0) << pseudonymised.errLine().toStdString();
  EXPECT_TRUE(QFile::exists(fhir));
  {
    auto readBack = openReadOnly(db);
    ASSERT_TRUE(readBack);
    const auto entries = storage::auditEntries(*readBack, QStringLiteral("sessions"));
    ASSERT_FALSE(entries.empty());
    const storage::ActorParts who = storage::parseActor(entries.back().who);
    EXPECT_EQ(entries.back().operation, QStringLiteral("EXPORT"));
    EXPECT_EQ(who.context, QStringLiteral("turmell-cli export"));
    EXPECT_EQ(who.account, QStringLiteral("rita"));
    EXPECT_EQ(who.role, QStringLiteral("researcher"));
    EXPECT_FALSE(who.osUser.isEmpty());
    EXPECT_FALSE(who.host.isEmpty());
    EXPECT_TRUE(storage::checkContent(*readBack).ok);
  }
  // Disabled, rita cannot sign in any more.
  ASSERT_EQ(runCli({"account", "disable", "rita", "--database", db, "--user", "demo",
                    "--password-file", demoPw})
                .exitCode,
            0);
  const CliResult disabled = runCli(QStringList{"export", "--database", db, "--session", session,
                                                "--fhir", fhir, "--pseudonymise"} +
                                    asRita);
  EXPECT_EQ(disabled.exitCode, 1);
  EXPECT_TRUE(disabled.errLine().contains("disabled")) << disabled.errLine().toStdString();
}

TEST(AccountCli, TheFirstAccountOfADatabaseWithoutAccountsIsItsAdministrator) {
  QTemporaryDir dir;
  const QString db = dir.filePath("clinic.sqlite");
  {
    auto open = storage::Database::open(storage::DatabaseConfig::sqlite(db));
    ASSERT_TRUE(open);
    storage::Patient p;
    p.identifier = QStringLiteral("H-1");
    p.name = QStringLiteral("Ida Marsh");
    storage::ClinicalRecords(*open).addPatient(p);
  }
  const QString bossPw = passwordFile(dir, "boss.pw", "the boss's long password");
  const QString lax = passwordFile(dir, "lax.pw", "a long password for all", 0644);
  const QStringList exportMissing{"export", "--database",          db, "--session", "99",
                                  "--fhir", dir.filePath("x.json")};
  // Unprotected: commands run without a sign-in, and --user has nothing to sign in to.
  EXPECT_TRUE(runCli(exportMissing).errLine().contains("session 99 does not exist"));
  const CliResult noAccounts =
      runCli(exportMissing + QStringList{"--user", "boss", "--password-file", bossPw});
  EXPECT_EQ(noAccounts.exitCode, 1);
  EXPECT_TRUE(noAccounts.errLine().contains("has no accounts yet"))
      << noAccounts.errLine().toStdString();

  const CliResult clinician = runCli({"account", "add", "bob", "--role", "clinician",
                                      "--new-password-file", bossPw, "--database", db});
  EXPECT_EQ(clinician.exitCode, 1);
  EXPECT_TRUE(clinician.errLine().contains("must be its administrator"))
      << clinician.errLine().toStdString();
  const CliResult weak =
      runCli({"account", "add", "boss", "--role", "administrator", "--new-password-file",
              passwordFile(dir, "weak.pw", "short"), "--database", db});
  EXPECT_EQ(weak.exitCode, 1);
  EXPECT_TRUE(weak.errLine().contains("too short")) << weak.errLine().toStdString();
  const CliResult others = runCli({"account", "add", "boss", "--role", "administrator",
                                   "--new-password-file", lax, "--database", db});
  EXPECT_EQ(others.exitCode, 1);
  EXPECT_TRUE(others.errLine().contains("chmod 600")) << others.errLine().toStdString();
  const CliResult badName = runCli({"account", "add", "Boss Man", "--role", "administrator",
                                    "--new-password-file", bossPw, "--database", db});
  EXPECT_EQ(badName.exitCode, 2);
  const CliResult boss = runCli({"account", "add", "boss", "--role", "administrator",
                                 "--new-password-file", bossPw, "--database", db});
  ASSERT_EQ(boss.exitCode, 0) << boss.errLine().toStdString();
  EXPECT_EQ(QString::fromUtf8(boss.out), QStringLiteral("added boss (administrator)\n"));

  // Protected now.
  const CliResult anonymous = runCli(exportMissing);
  EXPECT_EQ(anonymous.exitCode, 2);
  const CliResult signedIn =
      runCli(exportMissing + QStringList{"--user", "boss", "--password-file", bossPw});
  EXPECT_EQ(signedIn.exitCode, 1);
  EXPECT_TRUE(signedIn.errLine().contains("session 99 does not exist"))
      << signedIn.errLine().toStdString();
  // No password on the command line, and none without a user.
  EXPECT_EQ(runCli(exportMissing + QStringList{"--user", "boss", "--password", "x"}).exitCode, 2);
  EXPECT_EQ(runCli(exportMissing + QStringList{"--password-file", bossPw}).exitCode, 2);
  // No terminal to ask on.
  const CliResult noTerminal = runCli(exportMissing + QStringList{"--user", "boss"});
  EXPECT_EQ(noTerminal.exitCode, 1);
  EXPECT_TRUE(noTerminal.errLine().contains("--password-file"))
      << noTerminal.errLine().toStdString();
  // The last administrator stays.
  const CliResult last = runCli({"account", "disable", "boss", "--database", db, "--user", "boss",
                                 "--password-file", bossPw});
  EXPECT_EQ(last.exitCode, 1);
  EXPECT_TRUE(last.errLine().contains("last administrator")) << last.errLine().toStdString();
  // Everyone changes their own password.
  const QString newPw = passwordFile(dir, "new.pw", "another long password");
  ASSERT_EQ(runCli({"account", "passwd", "boss", "--new-password-file", newPw, "--database", db,
                    "--user", "boss", "--password-file", bossPw})
                .exitCode,
            0);
  EXPECT_EQ(
      runCli(exportMissing + QStringList{"--user", "boss", "--password-file", bossPw}).exitCode, 1);
  EXPECT_TRUE(runCli(exportMissing + QStringList{"--user", "boss", "--password-file", newPw})
                  .errLine()
                  .contains("session 99"));
  const CliResult check = runCli(
      {"db", "check", "--database", db, "--user", "boss", "--password-file", newPw, "--json"});
  EXPECT_EQ(check.exitCode, 0) << check.errLine().toStdString();
  EXPECT_EQ(check.json().value("access").toString(), QStringLiteral("accounts"));
}

// Five wrong passwords in a row lock an account for 15 minutes (storage/Accounts.h): the CLI
// says so and until when, `account list` shows it, and an administrator's `account unlock`
// ends it; a locked administrator cannot unlock itself.
TEST(AccountCli, WrongPasswordsLockAnAccountUntilAnAdministratorUnlocksIt) {
  QTemporaryDir dir;
  const QString db = dir.filePath("clinic.sqlite");
  const QString bossPw = passwordFile(dir, "boss.pw", "the boss's long password");
  const QString rosaPw = passwordFile(dir, "rosa.pw", "rosa's own long password");
  const QString wrongPw = passwordFile(dir, "wrong.pw", "a guessed long password");
  ASSERT_EQ(runCli({"account", "add", "boss", "--role", "administrator", "--new-password-file",
                    bossPw, "--database", db})
                .exitCode,
            0);
  const QStringList asBoss{"--database", db, "--user", "boss", "--password-file", bossPw};
  ASSERT_EQ(runCli(QStringList{"account", "add", "rosa", "--role", "clinician",
                               "--new-password-file", rosaPw} +
                   asBoss)
                .exitCode,
            0);
  const QStringList listRosa{"progress", "--database", db, "--patient", "H-1"};
  CliResult r;
  for (int i = 0; i < 5; ++i)
    r = runCli(listRosa + QStringList{"--user", "rosa", "--password-file", wrongPw});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(r.errLine().contains("the account rosa is locked until"))
      << r.errLine().toStdString();
  // The right password is refused while locked.
  const CliResult right =
      runCli(listRosa + QStringList{"--user", "rosa", "--password-file", rosaPw});
  EXPECT_EQ(right.exitCode, 1);
  EXPECT_TRUE(right.errLine().contains("account unlock rosa")) << right.errLine().toStdString();

  const CliResult list = runCli(QStringList{"account", "list", "--json"} + asBoss);
  ASSERT_EQ(list.exitCode, 0) << list.errLine().toStdString();
  bool seen = false;
  for (const QJsonValue& a : list.json().value("accounts").toArray()) {
    if (a.toObject().value("name").toString() != "rosa") continue;
    seen = true;
    EXPECT_TRUE(a.toObject().value("locked_until").isString());
  }
  EXPECT_TRUE(seen);
  EXPECT_TRUE(QString::fromUtf8(runCli(QStringList{"account", "list"} + asBoss).out)
                  .contains("locked until"));

  // Only an administrator unlocks; then the right password signs in again.
  const CliResult self = runCli(
      {"account", "unlock", "rosa", "--database", db, "--user", "rosa", "--password-file", rosaPw});
  EXPECT_EQ(self.exitCode, 1);
  const CliResult unlock = runCli(QStringList{"account", "unlock", "rosa"} + asBoss);
  ASSERT_EQ(unlock.exitCode, 0) << unlock.errLine().toStdString();
  const CliResult again =
      runCli(listRosa + QStringList{"--user", "rosa", "--password-file", rosaPw});
  EXPECT_FALSE(again.errLine().contains("locked")) << again.errLine().toStdString();
  EXPECT_FALSE(again.errLine().contains("password is wrong")) << again.errLine().toStdString();

  // The audit log holds the attempts, with the lock and the unlock.
  auto open = openReadOnly(db);
  ASSERT_TRUE(open);
  int locks = 0, unlocks = 0;
  for (const storage::AuditEntry& e : storage::auditEntries(*open, "accounts")) {
    locks += e.operation == "SIGNIN_LOCKED";
    unlocks += e.operation == "SIGNIN_UNLOCKED";
  }
  EXPECT_EQ(locks, 1);
  EXPECT_EQ(unlocks, 1);
}

}  // namespace
}  // namespace turmell::test
