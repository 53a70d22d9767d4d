// The accounts of issue 18 (storage/Accounts.h): Argon2id hashes, sign-in, roles, the access
// mode, the audit log naming the signed-in account, the OS user and the host, and the accounts'
// content sealed like the clinical rows. Both backends.
#include <gtest/gtest.h>

#include <QSqlError>
#include <QSqlQuery>
#include <QSysInfo>

#include "StorageTestSupport.h"
#include "turmell/storage/Accounts.h"
#include "turmell/storage/AuditLog.h"
#include "turmell/storage/ContentCheck.h"

namespace turmell::test {
namespace {

using namespace turmell::storage;

const QByteArray kAlicePassword("correct horse battery");

TEST(PasswordHash, IsArgon2idSaltedAndVerifiesOnlyItsPassword) {
  const QString a = hashPassword(kAlicePassword);
  const QString b = hashPassword(kAlicePassword);
  ASSERT_FALSE(a.isEmpty());
  EXPECT_TRUE(a.startsWith(QStringLiteral("$argon2id$"))) << a.toStdString();
  // The pinned cost, recorded in the string: 64 MiB, 2 passes.
  EXPECT_TRUE(a.contains(QStringLiteral("$m=65536,t=2,"))) << a.toStdString();
  EXPECT_NE(a, b);  // a salt of its own each time
  EXPECT_FALSE(a.contains(QString::fromUtf8(kAlicePassword)));
  EXPECT_TRUE(verifyPassword(a, kAlicePassword));
  EXPECT_TRUE(verifyPassword(b, kAlicePassword));
  EXPECT_FALSE(verifyPassword(a, QByteArray("correct horse battery ")));
  EXPECT_FALSE(verifyPassword(a, QByteArray()));
  EXPECT_FALSE(verifyPassword(QStringLiteral("$argon2id$broken"), kAlicePassword));
  EXPECT_FALSE(verifyPassword(QString(), kAlicePassword));
}

TEST(AccountRules, NamesPasswordsAndRoles) {
  EXPECT_TRUE(checkAccountName(QStringLiteral("m.garcia-2")).isEmpty());
  for (const char* bad : {"", "Alice", "2alice", "al ice", "alice;drop", "ñandú",
                          "a-name-of-more-than-thirty-two-chars"})
    EXPECT_FALSE(checkAccountName(QString::fromUtf8(bad)).isEmpty()) << bad;
  EXPECT_TRUE(checkPassword(kAlicePassword).isEmpty());
  EXPECT_FALSE(checkPassword("short").isEmpty());
  EXPECT_FALSE(checkPassword("aaaaaaaaaaaaaaaa").isEmpty());
  EXPECT_FALSE(checkPassword(QByteArray(1025, 'x') + "y").isEmpty());

  EXPECT_TRUE(allows(Role::Clinician, Permission::Measure));
  EXPECT_TRUE(allows(Role::Clinician, Permission::ReadIdentifiable));
  EXPECT_FALSE(allows(Role::Clinician, Permission::Administer));
  EXPECT_FALSE(allows(Role::Researcher, Permission::ReadIdentifiable));
  EXPECT_FALSE(allows(Role::Researcher, Permission::Measure));
  EXPECT_TRUE(allows(Role::Researcher, Permission::ExportPseudonymised));
  EXPECT_TRUE(allows(Role::Researcher, Permission::OwnPassword));
  for (Permission p : {Permission::Measure, Permission::ReadIdentifiable,
                       Permission::ExportPseudonymised, Permission::Administer})
    EXPECT_TRUE(allows(Role::Administrator, p));
  EXPECT_TRUE(refusal(Role::Researcher, Permission::ReadIdentifiable).contains("pseudonymised"));
  EXPECT_TRUE(refusal(Role::Clinician, Permission::Measure).isEmpty());
  for (Role r : {Role::Clinician, Role::Administrator, Role::Researcher})
    EXPECT_EQ(roleFromString(toString(r)), r);
  EXPECT_FALSE(roleFromString(QStringLiteral("Administrator")));
}

TEST(ActorText, NamesContextAccountOsUserAndHost) {
  const ActorParts p = parseActor(QStringLiteral(
      "Dr. — Smith — account m.garcia (clinician), OS user mg on ws-3 (Turmell 0.1.0)"));
  EXPECT_EQ(p.context, QStringLiteral("Dr. — Smith"));
  EXPECT_EQ(p.account, QStringLiteral("m.garcia"));
  EXPECT_EQ(p.role, QStringLiteral("clinician"));
  EXPECT_EQ(p.osUser, QStringLiteral("mg"));
  EXPECT_EQ(p.host, QStringLiteral("ws-3"));
  EXPECT_EQ(p.version, QStringLiteral("0.1.0"));
  const ActorParts none =
      parseActor(QStringLiteral("turmell-cli capture — no account, OS user mg on ws-3 (Turmell "
                                "0.1.0)"));
  EXPECT_EQ(none.context, QStringLiteral("turmell-cli capture"));
  EXPECT_TRUE(none.account.isEmpty());
  EXPECT_EQ(none.osUser, QStringLiteral("mg"));
  const ActorParts old = parseActor(QStringLiteral("Test Examiner (Turmell 0.1.0)"));
  EXPECT_EQ(old.context, QStringLiteral("Test Examiner (Turmell 0.1.0)"));
  EXPECT_TRUE(old.osUser.isEmpty());
}

class Accounts : public BackendTest {};

TEST_P(Accounts, AccessModeFollowsTheAccounts) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  EXPECT_EQ(accessMode(*db), AccessMode::Unprotected);
  QString error;
  ASSERT_TRUE(addAccount(*db,
                         {QString::fromLatin1(kDemoAccountName), QStringLiteral("Demo"),
                          Role::Administrator, QByteArray(kDemoAccountPassword), true},
                         &error))
      << error.toStdString();
  EXPECT_EQ(accessMode(*db), AccessMode::SingleUser);
  ASSERT_TRUE(addAccount(*db,
                         {QStringLiteral("alice"), QStringLiteral("Alice Ortega"), Role::Clinician,
                          kAlicePassword, false},
                         &error))
      << error.toStdString();
  EXPECT_EQ(accessMode(*db), AccessMode::Accounts);  // the demo account alone no longer
  const auto all = listAccounts(*db);
  ASSERT_TRUE(all);
  ASSERT_EQ(all->size(), 2u);
  EXPECT_EQ(all->at(0).name, QStringLiteral("alice"));
  EXPECT_EQ(all->at(0).fullName, QStringLiteral("Alice Ortega"));
  EXPECT_EQ(all->at(0).role, Role::Clinician);
  EXPECT_FALSE(all->at(0).singleUser);
  EXPECT_TRUE(all->at(1).singleUser);
}

TEST_P(Accounts, SignInChecksThePasswordAndTheAccountsState) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  QString error;
  ASSERT_TRUE(addAccount(
      *db, {QStringLiteral("root.admin"), {}, Role::Administrator, kAlicePassword, false}, &error))
      << error.toStdString();
  ASSERT_TRUE(addAccount(*db, {QStringLiteral("alice"), {}, Role::Clinician, kAlicePassword, false},
                         &error));
  // Taken names and weak passwords are refused, and nothing is written.
  EXPECT_FALSE(addAccount(
      *db, {QStringLiteral("alice"), {}, Role::Researcher, kAlicePassword, false}, &error));
  EXPECT_TRUE(error.contains(QStringLiteral("already an account"))) << error.toStdString();
  EXPECT_FALSE(
      addAccount(*db, {QStringLiteral("bob"), {}, Role::Clinician, "short", false}, &error));
  EXPECT_FALSE(findAccount(*db, QStringLiteral("bob")));

  EXPECT_TRUE(authenticate(*db, QStringLiteral("alice"), kAlicePassword).account);
  const SignIn wrong = authenticate(*db, QStringLiteral("alice"), "correct horse");
  const SignIn unknown = authenticate(*db, QStringLiteral("mallory"), kAlicePassword);
  EXPECT_FALSE(wrong.account);
  EXPECT_FALSE(unknown.account);
  EXPECT_EQ(wrong.message, unknown.message);  // it does not tell which names exist

  ASSERT_TRUE(setAccountDisabled(*db, QStringLiteral("alice"), true, &error))
      << error.toStdString();
  const SignIn disabled = authenticate(*db, QStringLiteral("alice"), kAlicePassword);
  EXPECT_FALSE(disabled.account);
  EXPECT_TRUE(disabled.message.contains(QStringLiteral("disabled")));
  ASSERT_TRUE(setAccountDisabled(*db, QStringLiteral("alice"), false, &error));
  // The last administrator stays.
  EXPECT_FALSE(setAccountDisabled(*db, QStringLiteral("root.admin"), true, &error));
  EXPECT_TRUE(error.contains(QStringLiteral("last administrator"))) << error.toStdString();

  ASSERT_TRUE(setAccountPassword(*db, QStringLiteral("alice"), "a new long password", &error))
      << error.toStdString();
  EXPECT_FALSE(authenticate(*db, QStringLiteral("alice"), kAlicePassword).account);
  EXPECT_TRUE(authenticate(*db, QStringLiteral("alice"), "a new long password").account);
  EXPECT_FALSE(setAccountPassword(*db, QStringLiteral("nobody"), "a new long password", &error));
}

// The limit on failed sign-ins: kMaxFailedSignIns wrong passwords in a row lock the account for
// kSignInLockMinutes, during which the right password is refused too; the lock ends on its own
// or by an administrator; every failure, lock and unlock is an audit event; the right password
// clears the count. The clock is passed in, so the lock's end is tested without waiting.
TEST_P(Accounts, WrongPasswordsInARowLockTheAccountForAWhile) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  QString error;
  ASSERT_TRUE(addAccount(
      *db, {QStringLiteral("root.admin"), {}, Role::Administrator, kAlicePassword, false}, &error));
  ASSERT_TRUE(addAccount(*db, {QStringLiteral("alice"), {}, Role::Clinician, kAlicePassword, false},
                         &error));
  const QDateTime t0 = QDateTime(QDate(2026, 12, 21), QTime(9, 0), Qt::UTC);
  const QString plain = authenticate(*db, "mallory", "guess one two", t0).message;

  // Four wrong passwords read as an unknown name's; a right one clears the count.
  for (int i = 0; i < kMaxFailedSignIns - 1; ++i) {
    const SignIn s = authenticate(*db, "alice", "guess one two", t0.addSecs(i));
    EXPECT_FALSE(s.account);
    EXPECT_EQ(s.message, plain);
  }
  EXPECT_EQ(findAccount(*db, "alice")->failedSignIns, kMaxFailedSignIns - 1);
  ASSERT_TRUE(authenticate(*db, "alice", kAlicePassword, t0.addSecs(10)).account);
  EXPECT_EQ(findAccount(*db, "alice")->failedSignIns, 0);

  // Five in a row lock it, and the message says until when.
  SignIn last;
  for (int i = 0; i < kMaxFailedSignIns; ++i)
    last = authenticate(*db, "alice", "guess one two", t0.addSecs(20 + i));
  const QDateTime end = t0.addSecs(20 + kMaxFailedSignIns - 1 + 60 * kSignInLockMinutes);
  EXPECT_TRUE(last.message.contains("the account alice is locked until 2026-12-21 09:15 UTC"))
      << last.message.toStdString();
  const auto locked = findAccount(*db, "alice");
  ASSERT_TRUE(locked);
  EXPECT_EQ(locked->lockedUntil, end);
  EXPECT_TRUE(locked->lockedAt(end.addSecs(-1)));
  // While locked even the right password is refused, and the lock does not move.
  const SignIn right = authenticate(*db, "alice", kAlicePassword, end.addSecs(-60));
  EXPECT_FALSE(right.account);
  EXPECT_TRUE(right.message.contains("locked until")) << right.message.toStdString();
  EXPECT_EQ(findAccount(*db, "alice")->lockedUntil, end);
  // Other accounts are not affected.
  EXPECT_TRUE(authenticate(*db, "root.admin", kAlicePassword, end.addSecs(-60)).account);
  // After the lock the right password signs in, and clears the lock.
  ASSERT_TRUE(authenticate(*db, "alice", kAlicePassword, end.addSecs(1)).account);
  EXPECT_FALSE(findAccount(*db, "alice")->lockedUntil.isValid());

  // An administrator unlocks at once; so does a new password.
  for (int i = 0; i < kMaxFailedSignIns; ++i) authenticate(*db, "alice", "guess one two", end);
  ASSERT_TRUE(findAccount(*db, "alice")->lockedAt(end.addSecs(1)));
  ASSERT_TRUE(unlockAccount(*db, "alice", &error)) << error.toStdString();
  EXPECT_TRUE(authenticate(*db, "alice", kAlicePassword, end.addSecs(2)).account);
  for (int i = 0; i < kMaxFailedSignIns; ++i) authenticate(*db, "alice", "guess one two", end);
  ASSERT_TRUE(setAccountPassword(*db, "alice", "a new long password", &error));
  EXPECT_TRUE(authenticate(*db, "alice", "a new long password", end.addSecs(2)).account);
  EXPECT_FALSE(unlockAccount(*db, "nobody", &error));
  EXPECT_TRUE(error.contains("no account called nobody")) << error.toStdString();

  // The audit log holds each failure with who tried, the locks and the unlock; the chain and the
  // content check still pass (events change no row).
  int failed = 0, locks = 0, unlocks = 0;
  for (const AuditEntry& e : auditEntries(*db, "accounts", findAccount(*db, "alice")->id)) {
    failed += e.operation == "SIGNIN_FAILED";
    locks += e.operation == "SIGNIN_LOCKED";
    unlocks += e.operation == "SIGNIN_UNLOCKED";
    if (e.operation.startsWith("SIGNIN")) {
      EXPECT_FALSE(parseActor(e.who).osUser.isEmpty()) << e.who.toStdString();
      EXPECT_EQ(parseActor(e.who).host, QSysInfo::machineHostName());
    }
  }
  EXPECT_EQ(locks, 3);
  EXPECT_EQ(unlocks, 1);
  // 4 + 4 before each lock, 4 twice more, and the right password refused while locked.
  EXPECT_EQ(failed, 4 + 4 + 4 + 4 + 1);
  EXPECT_TRUE(verifyAuditChain(*db).ok);
  const ContentReport content = checkContent(*db);
  EXPECT_TRUE(content.ok) << content.error.toStdString();
}

TEST_P(Accounts, TheAuditLogNamesTheAccountTheOsUserAndTheHost) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  QString error;
  const auto alice = addAccount(
      *db, {QStringLiteral("alice"), {}, Role::Clinician, kAlicePassword, false}, &error);
  ASSERT_TRUE(alice) << error.toStdString();
  // Before a sign-in: no account.
  ActorParts created =
      parseActor(auditEntries(*db, QStringLiteral("accounts"), alice->id).back().who);
  EXPECT_EQ(created.context, QStringLiteral("Test Examiner"));
  EXPECT_TRUE(created.account.isEmpty());
  EXPECT_FALSE(created.osUser.isEmpty());
  EXPECT_EQ(created.host, QSysInfo::machineHostName());

  actAs(*db, *alice);
  ClinicalRecords records(*db);
  const qint64 patient = records.addPatient(samplePatient("H-7", "Ida Marsh")).id;
  const ActorParts p =
      parseActor(auditEntries(*db, QStringLiteral("patients"), patient).back().who);
  EXPECT_EQ(p.context, QStringLiteral("Test Examiner"));
  EXPECT_EQ(p.account, QStringLiteral("alice"));
  EXPECT_EQ(p.role, QStringLiteral("clinician"));
  EXPECT_EQ(p.osUser, created.osUser);
  EXPECT_EQ(p.host, QSysInfo::machineHostName());
  EXPECT_TRUE(verifyAuditChain(*db).ok);
}

TEST_P(Accounts, AHashOrRoleSwappedBehindTheLogIsFound) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  QString error;
  const auto alice = addAccount(
      *db, {QStringLiteral("alice"), {}, Role::Researcher, kAlicePassword, false}, &error);
  ASSERT_TRUE(alice) << error.toStdString();
  EXPECT_TRUE(checkContent(*db).ok);
  // Someone with the file makes alice an administrator, with the audit triggers off.
  QSqlQuery q(db->connection());
  const QString update =
      QStringLiteral("UPDATE accounts SET role = 'administrator' WHERE id = %1").arg(alice->id);
  if (GetParam() == Backend::Postgres) {
    ASSERT_TRUE(q.exec(QStringLiteral("ALTER TABLE accounts DISABLE TRIGGER USER")));
    ASSERT_TRUE(q.exec(update)) << q.lastError().text().toStdString();
    ASSERT_TRUE(q.exec(QStringLiteral("ALTER TABLE accounts ENABLE TRIGGER USER")));
  } else {
    ASSERT_TRUE(q.exec(QStringLiteral("DROP TRIGGER audit_accounts_update")));
    ASSERT_TRUE(q.exec(update)) << q.lastError().text().toStdString();
  }
  const ContentReport r = checkContent(*db);
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.mismatches.size(), 1u);
  EXPECT_EQ(r.mismatches[0].table, QStringLiteral("accounts"));
  EXPECT_EQ(r.mismatches[0].id, alice->id);
  EXPECT_EQ(r.mismatches[0].reason, QStringLiteral("changed"));
}

TURMELL_BOTH_BACKENDS(Accounts);

}  // namespace
}  // namespace turmell::test
