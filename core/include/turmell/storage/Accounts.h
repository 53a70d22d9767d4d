#pragma once

#include <QByteArray>
#include <QDateTime>
#include <QString>
#include <optional>
#include <vector>

#include "turmell/storage/Database.h"

// The accounts of the people who use Turmell (issue 18): a name, a role and a password hashed
// with libsodium's Argon2id (crypto_pwhash_str). The accounts table is clinical: every change is
// audited and `db check` compares every account with its last audit entry.
//
// Who may open a database (accessMode):
//   - Accounts: at least one account besides a demo database's own: every command that reads or
//     changes clinical data signs in (authenticate) and is allowed what its role allows.
//   - SingleUser: the only account is the demo administrator of a simulated demo database
//     (`turmell-cli demo` on a new file): commands act as it without a login.
//   - Unprotected: no account at all (a database from before schema 10, or made through the
//     library): nothing can be checked; the GUI asks for the administrator at its first start,
//     `turmell-cli account add NAME --role administrator` creates one.
namespace turmell::storage {

enum class Role { Clinician, Administrator, Researcher };

// "clinician", "administrator", "researcher" (as stored).
QString toString(Role role);
std::optional<Role> roleFromString(const QString& text);

// What a command or a screen needs.
enum class Permission {
  Measure,              // calibrate, register, capture, edit a session's trials and notes
  ReadIdentifiable,     // open a patient's record, print a report, export named data
  ExportPseudonymised,  // export pseudonymised data (FHIR, C3D, CSV without the name)
  Administer,           // accounts, devices, backup and restore, the database check
  OwnPassword,          // change one's own password
};

bool allows(Role role, Permission permission);

// One line saying why `role` may not do `permission` ("a researcher account may export
// pseudonymised data only (--pseudonymise)").
QString refusal(Role role, Permission permission);

struct Account {
  qint64 id = 0;
  QString name;
  QString fullName;
  Role role = Role::Clinician;
  bool disabled = false;
  bool singleUser = false;  // the demo database's own administrator
  QString createdAt;        // UTC, ISO 8601
  QString passwordChangedAt;
  // Wrong passwords in a row since the last sign-in or lock, and until when the account is
  // locked (null: not locked; in the past: the lock is over). Schema 11 on (authenticate).
  int failedSignIns = 0;
  QDateTime lockedUntil;
  bool lockedAt(const QDateTime& now) const { return lockedUntil.isValid() && lockedUntil > now; }
};

// Limits on failed sign-ins: after kMaxFailedSignIns wrong passwords in a row the account is
// locked for kSignInLockMinutes, during which even the right password is refused; the count
// starts again after the lock. An administrator unlocks it at once (unlockAccount, a new
// password). Each failure and each refusal is an audit event naming who tried, from which OS
// user and host (docs/security.md, "Limits on failed sign-ins").
inline constexpr int kMaxFailedSignIns = 5;
inline constexpr int kSignInLockMinutes = 15;

// The demo administrator of `turmell-cli demo` (documented in docs/security.md): a simulated
// database holds no patient, so its password is published.
inline constexpr const char* kDemoAccountName = "demo";
inline constexpr const char* kDemoAccountPassword = "turmell-demo";

// Empty when `name` may name an account (1–32 of a–z, 0–9, '.', '_', '-', starting with a
// letter), else why not.
QString checkAccountName(const QString& name);
// Empty when `password` is acceptable (10–1024 bytes of UTF-8, not all one character), else why
// not.
QString checkPassword(const QByteArray& password);

// The Argon2id hash string of `password` (crypto_pwhash_str at libsodium's "interactive" cost:
// opslimit 2, memlimit 64 MiB), or empty (and *error) when libsodium fails (out of memory).
QString hashPassword(const QByteArray& password, QString* error = nullptr);
// Whether `password` matches `hash` (a crypto_pwhash_str string); false for a malformed hash.
bool verifyPassword(const QString& hash, const QByteArray& password);

enum class AccessMode { Unprotected, SingleUser, Accounts };
QString toString(AccessMode mode);

// The access mode of `db`. A database before schema 10 (read-only opens) is Unprotected.
// No value (and *error) when the accounts cannot be read.
std::optional<AccessMode> accessMode(Database& db, QString* error = nullptr);

// The demo account of a single-user database, which acts without a sign-in (for a database whose
// accessMode is SingleUser). No value (and *error) when there is none or the accounts cannot be
// read.
std::optional<Account> singleUserAccount(Database& db, QString* error = nullptr);

// Every account, by name. No value (and *error) when they cannot be read.
std::optional<std::vector<Account>> listAccounts(Database& db, QString* error = nullptr);
// The account called `name`, no value when there is none (or the read fails; *error says).
std::optional<Account> findAccount(Database& db, const QString& name, QString* error = nullptr);

struct NewAccount {
  QString name;
  QString fullName;
  Role role = Role::Clinician;
  QByteArray password;
  bool singleUser = false;
};

// Adds an account (audited through `db`'s actor). No value, and *error naming the problem
// (a bad or taken name, a weak password), on failure; nothing is written then.
std::optional<Account> addAccount(Database& db, const NewAccount& account, QString* error);
// Disables (or enables again) the account called `name`. The last enabled administrator cannot
// be disabled. False and *error on failure.
bool setAccountDisabled(Database& db, const QString& name, bool disabled, QString* error);
// Ends the lock of `name` and forgets its failed sign-ins (audited, SIGNIN_UNLOCKED). False and
// *error when there is no such account or the write fails.
bool unlockAccount(Database& db, const QString& name, QString* error);
// Replaces the password of `name`, which also ends a lock. False and *error on failure.
bool setAccountPassword(Database& db, const QString& name, const QByteArray& password,
                        QString* error);

struct SignIn {
  std::optional<Account> account;  // set when signed in
  QString message;                 // one line when not
  QDateTime lockedUntil;           // set when refused because the account is locked (UTC)
};

// Checks `name` and `password` against the accounts of `db` at `now`. One message for an unknown
// name and a wrong password (it does not tell which names exist); a disabled account is named as
// such only after its password was right. A wrong password counts against the account, and the
// kMaxFailedSignIns-th in a row locks it; a locked account is refused, naming the lock and when
// it ends, whatever the password (which is not checked). The right password clears the count.
// A database opened read-only cannot count: its refusals stand, uncounted.
SignIn authenticate(Database& db, const QString& name, const QByteArray& password,
                    const QDateTime& now = QDateTime::currentDateTimeUtc());

// Makes `db` record `account` (and its role) as the actor of everything it writes from now on.
void actAs(Database& db, const Account& account);

}  // namespace turmell::storage
