#include "turmell/storage/Accounts.h"

#include <sodium.h>

#include <QJsonObject>
#include <QRegularExpression>
#include <QSqlQuery>

#include "SqlUtil.h"
#include "turmell/storage/AuditLog.h"

namespace turmell::storage {
namespace {

// libsodium's "interactive" cost, pinned here rather than taken from whatever the library
// version calls interactive: ~0.1 s and 64 MiB per hash on a laptop. The hash string records
// its own settings, so a later change of these verifies old hashes as before.
constexpr unsigned long long kOpsLimit = 2;
constexpr std::size_t kMemLimit = 64u * 1024u * 1024u;

bool sodiumReady() {
  static const bool ready = sodium_init() >= 0;
  return ready;
}

const char* kColumns =
    "id, name, full_name, role, disabled, single_user, created_at, password_changed_at";

Account accountFrom(const QSqlQuery& q) {
  Account a;
  a.id = q.value(0).toLongLong();
  a.name = q.value(1).toString();
  a.fullName = q.value(2).toString();
  a.role = roleFromString(q.value(3).toString()).value_or(Role::Researcher);
  a.disabled = q.value(4).toInt() != 0;
  a.singleUser = q.value(5).toInt() != 0;
  a.createdAt = q.value(6).toString();
  a.passwordChangedAt = q.value(7).toString();
  return a;
}

bool hasAccountsTable(Database& db) { return db.schemaVersion() >= 10; }
bool hasSignInGuard(Database& db) { return db.schemaVersion() >= 11; }

// Forgets the account's failed sign-ins and lock (a right password, an unlock, a new password).
bool clearGuard(QSqlDatabase& c, qint64 accountId, QString* error) {
  QSqlQuery g(c);
  g.prepare(QStringLiteral("DELETE FROM signin_guard WHERE account_id = ?"));
  g.addBindValue(accountId);
  return sql::execPrepared(g, error);
}

// The account's failed sign-ins and lock (Account::failedSignIns, lockedUntil), read into `a`.
bool readGuard(QSqlDatabase& c, Account& a, QString* error) {
  QSqlQuery q(c);
  q.prepare(QStringLiteral("SELECT failures, locked_until FROM signin_guard WHERE account_id = ?"));
  q.addBindValue(a.id);
  if (!sql::execPrepared(q, error)) return false;
  a.failedSignIns = 0;
  a.lockedUntil = QDateTime();
  if (q.next()) {
    a.failedSignIns = q.value(0).toInt();
    if (!q.value(1).isNull())
      a.lockedUntil = QDateTime::fromString(q.value(1).toString(), Qt::ISODateWithMs);
  }
  return true;
}

bool readGuards(Database& db, std::vector<Account>& accounts, QString* error) {
  if (!hasSignInGuard(db)) return true;
  for (Account& a : accounts)
    if (!readGuard(db.connection(), a, error)) return false;
  return true;
}

QString lockedMessage(const Account& a) {
  return QStringLiteral(
             "the account %1 is locked until %2 UTC after %3 wrong passwords in a row: try again "
             "then, or ask an administrator to unlock it (turmell-cli account unlock %1)")
      .arg(a.name, a.lockedUntil.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm")))
      .arg(kMaxFailedSignIns);
}

AuditEvent signInEvent(Database& db, const Account& a, const char* operation,
                       const QJsonObject& values) {
  return AuditEvent{db.actor(), QStringLiteral("accounts"), a.id, QLatin1String(operation), values};
}

// A hash to verify unknown names against, so that they take as long as known ones.
const QString& dummyHash() {
  static const QString h = hashPassword(QByteArrayLiteral("not an account of this database"));
  return h;
}

}  // namespace

QString toString(Role role) {
  switch (role) {
    case Role::Clinician:
      return QStringLiteral("clinician");
    case Role::Administrator:
      return QStringLiteral("administrator");
    case Role::Researcher:
      return QStringLiteral("researcher");
  }
  return {};
}

std::optional<Role> roleFromString(const QString& text) {
  for (Role r : {Role::Clinician, Role::Administrator, Role::Researcher})
    if (text == toString(r)) return r;
  return std::nullopt;
}

bool allows(Role role, Permission permission) {
  switch (role) {
    case Role::Administrator:
      return true;
    case Role::Clinician:
      return permission != Permission::Administer;
    case Role::Researcher:
      return permission == Permission::ExportPseudonymised || permission == Permission::OwnPassword;
  }
  return false;
}

QString refusal(Role role, Permission permission) {
  if (allows(role, permission)) return {};
  if (role == Role::Researcher)
    return permission == Permission::ReadIdentifiable
               ? QStringLiteral(
                     "a researcher account may read pseudonymised data only "
                     "(turmell-cli export --pseudonymise)")
               : QStringLiteral(
                     "a researcher account may not change the records (it reads pseudonymised "
                     "data only)");
  return QStringLiteral("only an administrator account may do this");
}

QString checkAccountName(const QString& name) {
  static const QRegularExpression valid(QStringLiteral("^[a-z][a-z0-9._-]{0,31}$"));
  if (name.isEmpty()) return QStringLiteral("an account needs a name");
  if (!valid.match(name).hasMatch())
    return QStringLiteral(
               "\"%1\" cannot name an account: use 1 to 32 lower-case letters, digits, '.', '_' "
               "or '-', starting with a letter")
        .arg(name);
  return {};
}

QString checkPassword(const QByteArray& password) {
  if (password.size() < 10)
    return QStringLiteral("the password is too short: use at least 10 characters");
  if (password.size() > 1024) return QStringLiteral("the password is longer than 1024 bytes");
  if (password.count(password.front()) == password.size())
    return QStringLiteral("the password repeats one character");
  return {};
}

QString hashPassword(const QByteArray& password, QString* error) {
  if (!sodiumReady()) {
    if (error) *error = QStringLiteral("libsodium could not be initialised");
    return {};
  }
  char out[crypto_pwhash_STRBYTES];
  if (crypto_pwhash_str(out, password.constData(), static_cast<unsigned long long>(password.size()),
                        kOpsLimit, kMemLimit) != 0) {
    if (error) *error = QStringLiteral("not enough memory to hash the password (64 MiB)");
    return {};
  }
  return QString::fromLatin1(out);
}

bool verifyPassword(const QString& hash, const QByteArray& password) {
  if (!sodiumReady() || hash.isEmpty()) return false;
  const QByteArray h = hash.toLatin1();
  if (h.size() >= crypto_pwhash_STRBYTES) return false;
  return crypto_pwhash_str_verify(h.constData(), password.constData(),
                                  static_cast<unsigned long long>(password.size())) == 0;
}

QString toString(AccessMode mode) {
  switch (mode) {
    case AccessMode::Unprotected:
      return QStringLiteral("unprotected");
    case AccessMode::SingleUser:
      return QStringLiteral("single-user");
    case AccessMode::Accounts:
      return QStringLiteral("accounts");
  }
  return {};
}

std::optional<AccessMode> accessMode(Database& db, QString* error) {
  if (!hasAccountsTable(db)) return AccessMode::Unprotected;
  QSqlQuery q(db.connection());
  if (!q.exec(QStringLiteral("SELECT COUNT(*), SUM(CASE WHEN single_user = 1 AND disabled = 0 "
                             "THEN 1 ELSE 0 END) FROM accounts"))) {
    if (error) *error = QStringLiteral("cannot read the accounts: %1").arg(sql::errorText(q));
    return std::nullopt;
  }
  q.next();
  const qint64 all = q.value(0).toLongLong();
  const qint64 single = q.value(1).toLongLong();
  if (all == 0) return AccessMode::Unprotected;
  if (all == 1 && single == 1) return AccessMode::SingleUser;
  return AccessMode::Accounts;
}

std::optional<Account> singleUserAccount(Database& db, QString* error) {
  QSqlQuery q(db.connection());
  if (!q.exec(QStringLiteral("SELECT %1 FROM accounts WHERE single_user = 1 AND disabled = 0")
                  .arg(QLatin1String(kColumns)))) {
    if (error) *error = QStringLiteral("cannot read the accounts: %1").arg(sql::errorText(q));
    return std::nullopt;
  }
  if (!q.next()) {
    if (error) *error = QStringLiteral("%1 has no demo account").arg(db.config().describe());
    return std::nullopt;
  }
  return accountFrom(q);
}

std::optional<std::vector<Account>> listAccounts(Database& db, QString* error) {
  std::vector<Account> out;
  if (!hasAccountsTable(db)) return out;
  QSqlQuery q(db.connection());
  if (!q.exec(
          QStringLiteral("SELECT %1 FROM accounts ORDER BY name").arg(QLatin1String(kColumns)))) {
    if (error) *error = QStringLiteral("cannot read the accounts: %1").arg(sql::errorText(q));
    return std::nullopt;
  }
  while (q.next()) out.push_back(accountFrom(q));
  if (!readGuards(db, out, error)) return std::nullopt;
  return out;
}

std::optional<Account> findAccount(Database& db, const QString& name, QString* error) {
  if (!hasAccountsTable(db)) return std::nullopt;
  QSqlQuery q(db.connection());
  q.prepare(QStringLiteral("SELECT %1 FROM accounts WHERE name = ?").arg(QLatin1String(kColumns)));
  q.addBindValue(name);
  if (!sql::execPrepared(q, error)) return std::nullopt;
  if (!q.next()) return std::nullopt;
  Account a = accountFrom(q);
  if (hasSignInGuard(db) && !readGuard(db.connection(), a, error)) return std::nullopt;
  return a;
}

std::optional<Account> addAccount(Database& db, const NewAccount& account, QString* error) {
  if (QString why = checkAccountName(account.name); !why.isEmpty()) {
    if (error) *error = why;
    return std::nullopt;
  }
  if (QString why = checkPassword(account.password); !why.isEmpty()) {
    if (error) *error = why;
    return std::nullopt;
  }
  if (!hasAccountsTable(db)) {
    if (error)
      *error = QStringLiteral("this database is too old for accounts (schema %1)")
                   .arg(db.schemaVersion());
    return std::nullopt;
  }
  const QString hash = hashPassword(account.password, error);
  if (hash.isEmpty()) return std::nullopt;
  const bool ok = db.write(
      [&](QSqlDatabase& c, QString* e) {
        QSqlQuery taken(c);
        taken.prepare(QStringLiteral("SELECT 1 FROM accounts WHERE name = ?"));
        taken.addBindValue(account.name);
        if (!sql::execPrepared(taken, e)) return false;
        if (taken.next()) {
          if (e) *e = QStringLiteral("there is already an account called %1").arg(account.name);
          return false;
        }
        const QString now = sql::nowUtcText();
        QSqlQuery q(c);
        q.prepare(QStringLiteral(
            "INSERT INTO accounts (name, full_name, role, password_hash, disabled, single_user, "
            "created_at, password_changed_at) VALUES (?, ?, ?, ?, 0, ?, ?, ?)"));
        q.addBindValue(account.name);
        // A null QString binds as NULL; the column holds '' for no name.
        q.addBindValue(account.fullName.isNull() ? QStringLiteral("") : account.fullName);
        q.addBindValue(toString(account.role));
        q.addBindValue(hash);
        q.addBindValue(account.singleUser ? 1 : 0);
        q.addBindValue(now);
        q.addBindValue(now);
        return sql::execPrepared(q, e);
      },
      error);
  if (!ok) return std::nullopt;
  return findAccount(db, account.name, error);
}

bool setAccountDisabled(Database& db, const QString& name, bool disabled, QString* error) {
  return db.write(
      [&](QSqlDatabase& c, QString* e) {
        QSqlQuery q(c);
        q.prepare(QStringLiteral("SELECT role, disabled FROM accounts WHERE name = ?"));
        q.addBindValue(name);
        if (!sql::execPrepared(q, e)) return false;
        if (!q.next()) {
          if (e) *e = QStringLiteral("there is no account called %1").arg(name);
          return false;
        }
        const bool admin = q.value(0).toString() == toString(Role::Administrator);
        if ((q.value(1).toInt() != 0) == disabled) return true;  // already so: nothing to write
        if (disabled && admin) {
          const auto others = sql::scalar(
              c,
              QStringLiteral("SELECT COUNT(*) FROM accounts WHERE role = 'administrator' AND "
                             "disabled = 0"),
              e);
          if (!others) return false;
          if (others->toLongLong() <= 1) {
            if (e)
              *e = QStringLiteral(
                       "%1 is the last administrator: add another administrator before "
                       "disabling it")
                       .arg(name);
            return false;
          }
        }
        QSqlQuery u(c);
        u.prepare(QStringLiteral("UPDATE accounts SET disabled = ? WHERE name = ?"));
        u.addBindValue(disabled ? 1 : 0);
        u.addBindValue(name);
        return sql::execPrepared(u, e);
      },
      error);
}

bool setAccountPassword(Database& db, const QString& name, const QByteArray& password,
                        QString* error) {
  if (QString why = checkPassword(password); !why.isEmpty()) {
    if (error) *error = why;
    return false;
  }
  const QString hash = hashPassword(password, error);
  if (hash.isEmpty()) return false;
  return db.write(
      [&](QSqlDatabase& c, QString* e) {
        QSqlQuery u(c);
        u.prepare(QStringLiteral(
            "UPDATE accounts SET password_hash = ?, password_changed_at = ? WHERE name = ?"));
        u.addBindValue(hash);
        u.addBindValue(sql::nowUtcText());
        u.addBindValue(name);
        if (!sql::execPrepared(u, e)) return false;
        if (u.numRowsAffected() != 1) {
          if (e) *e = QStringLiteral("there is no account called %1").arg(name);
          return false;
        }
        if (!hasSignInGuard(db)) return true;
        QSqlQuery g(c);
        g.prepare(
            QStringLiteral("DELETE FROM signin_guard WHERE account_id = (SELECT id FROM accounts "
                           "WHERE name = ?)"));
        g.addBindValue(name);
        return sql::execPrepared(g, e);
      },
      error);
}

bool unlockAccount(Database& db, const QString& name, QString* error) {
  if (!hasSignInGuard(db)) {
    if (error)
      *error = QStringLiteral("this database is too old for sign-in limits (schema %1)")
                   .arg(db.schemaVersion());
    return false;
  }
  QString e;
  std::optional<Account> a = findAccount(db, name, &e);
  if (!a) {
    if (error) *error = e.isEmpty() ? QStringLiteral("there is no account called %1").arg(name) : e;
    return false;
  }
  if (a->failedSignIns == 0 && !a->lockedUntil.isValid()) return true;  // nothing to undo
  return db.write(
      [&](QSqlDatabase& c, QString* err) {
        if (!clearGuard(c, a->id, err)) return false;
        return appendAuditEvent(
            c,
            signInEvent(
                db, *a, "SIGNIN_UNLOCKED",
                QJsonObject{{QStringLiteral("failures"), a->failedSignIns},
                            {QStringLiteral("locked_until"),
                             a->lockedUntil.isValid() ? QJsonValue(sql::utcText(a->lockedUntil))
                                                      : QJsonValue()}}),
            err);
      },
      error);
}

SignIn authenticate(Database& db, const QString& name, const QByteArray& password,
                    const QDateTime& now) {
  SignIn out;
  std::optional<Account> account;
  QString hash;
  if (hasAccountsTable(db)) {
    QSqlQuery q(db.connection());
    q.prepare(QStringLiteral("SELECT %1, password_hash FROM accounts WHERE name = ?")
                  .arg(QLatin1String(kColumns)));
    q.addBindValue(name);
    QString error;
    if (!sql::execPrepared(q, &error)) {
      out.message = QStringLiteral("cannot read the accounts: %1").arg(error);
      return out;
    }
    if (q.next()) {
      account = accountFrom(q);
      hash = q.value(8).toString();
    }
  }
  const bool guarded = account && hasSignInGuard(db);
  if (guarded) {
    QString error;
    if (!readGuard(db.connection(), *account, &error)) {
      out.message = QStringLiteral("cannot read the accounts: %1").arg(error);
      return out;
    }
    if (account->lockedAt(now)) {
      out.message = lockedMessage(*account);
      out.lockedUntil = account->lockedUntil;
      // Recorded, not counted: the lock's end does not move.
      QString why;
      if (!db.write(
              [&](QSqlDatabase& c, QString* e) {
                return appendAuditEvent(
                    c,
                    signInEvent(db, *account, "SIGNIN_FAILED",
                                QJsonObject{{QStringLiteral("reason"), QStringLiteral("locked")},
                                            {QStringLiteral("locked_until"),
                                             sql::utcText(account->lockedUntil)}}),
                    e);
              },
              &why))
        qCWarning(lcStorage) << "a refused sign-in of" << account->name
                             << "was not recorded:" << why;
      return out;
    }
  }
  const bool right = verifyPassword(account ? hash : dummyHash(), password);
  if (!account || !right) {
    out.message = QStringLiteral("the account name or the password is wrong");
    if (!guarded) return out;
    // One more wrong password in a row, counted atomically (two workstations may fail at once);
    // the kMaxFailedSignIns-th locks the account and starts the count again.
    int failures = 0;
    QDateTime lockedUntil;
    QString why;
    const bool counted = db.write(
        [&](QSqlDatabase& c, QString* e) {
          QSqlQuery up(c);
          up.prepare(QStringLiteral(
              "INSERT INTO signin_guard (account_id, failures, locked_until) VALUES (?, 1, NULL) "
              "ON CONFLICT (account_id) DO UPDATE SET failures = signin_guard.failures + 1"));
          up.addBindValue(account->id);
          if (!sql::execPrepared(up, e)) return false;
          Account guard = *account;
          if (!readGuard(c, guard, e)) return false;
          failures = guard.failedSignIns;
          if (failures >= kMaxFailedSignIns) {
            lockedUntil = now.addSecs(60 * kSignInLockMinutes);
            QSqlQuery lock(c);
            lock.prepare(QStringLiteral(
                "UPDATE signin_guard SET failures = 0, locked_until = ? WHERE account_id = ?"));
            lock.addBindValue(sql::utcText(lockedUntil));
            lock.addBindValue(account->id);
            if (!sql::execPrepared(lock, e)) return false;
          }
          QJsonObject values{{QStringLiteral("reason"), QStringLiteral("wrong password")},
                             {QStringLiteral("failures"), failures}};
          if (lockedUntil.isValid())
            values.insert(QStringLiteral("locked_until"), sql::utcText(lockedUntil));
          return appendAuditEvent(
              c,
              signInEvent(db, *account, lockedUntil.isValid() ? "SIGNIN_LOCKED" : "SIGNIN_FAILED",
                          values),
              e);
        },
        &why);
    if (!counted) {
      qCWarning(lcStorage) << "a failed sign-in of" << account->name << "was not counted:" << why;
    } else if (lockedUntil.isValid()) {
      // The first kMaxFailedSignIns − 1 failures read as an unknown name's do; the lock is named.
      account->lockedUntil = lockedUntil;
      out.message = lockedMessage(*account);
      out.lockedUntil = lockedUntil;
    }
    return out;
  }
  if (guarded && (account->failedSignIns > 0 || account->lockedUntil.isValid())) {
    QString why;
    if (!db.write([&](QSqlDatabase& c, QString* e) { return clearGuard(c, account->id, e); }, &why))
      qCWarning(lcStorage) << "the failed sign-ins of" << account->name
                           << "were not cleared:" << why;
    account->failedSignIns = 0;
    account->lockedUntil = QDateTime();
  }
  if (account->disabled) {
    out.message =
        QStringLiteral("the account %1 is disabled: ask an administrator").arg(account->name);
    return out;
  }
  out.account = account;
  return out;
}

void actAs(Database& db, const Account& account) {
  db.setAccount(account.name, toString(account.role));
}

}  // namespace turmell::storage
