// turmell-cli account: the accounts of a records database (issue 18, storage/Accounts.h).
//
//   account add NAME --role ROLE [--full-name TEXT] [--new-password-file FILE]
//   account list [--json]
//   account disable NAME | enable NAME
//   account passwd NAME [--new-password-file FILE]
//
// Administrators manage accounts; anyone may change their own password. On a database without
// accounts the first one may be added without signing in, and must be an administrator.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLoggingCategory>

#include "CliCommon.h"
#include "Commands.h"
#include "SignIn.h"
#include "turmell/storage/Accounts.h"

namespace turmell::cli {
namespace {

const QString kSubcommands = QStringLiteral("add, list, disable, enable, unlock, passwd");

QJsonObject toJson(const storage::Account& a) {
  return {{QStringLiteral("name"), a.name},
          {QStringLiteral("full_name"), a.fullName},
          {QStringLiteral("role"), storage::toString(a.role)},
          {QStringLiteral("disabled"), a.disabled},
          {QStringLiteral("demo"), a.singleUser},
          {QStringLiteral("created_at"), a.createdAt},
          {QStringLiteral("password_changed_at"), a.passwordChangedAt},
          {QStringLiteral("failed_signins"), a.failedSignIns},
          {QStringLiteral("locked_until"),
           a.lockedAt(QDateTime::currentDateTimeUtc())
               ? QJsonValue(a.lockedUntil.toUTC().toString(Qt::ISODateWithMs))
               : QJsonValue()}};
}

QString listText(const std::vector<storage::Account>& accounts) {
  if (accounts.empty()) return QStringLiteral("no accounts\n");
  QString text;
  for (const storage::Account& a : accounts) {
    QString line = QStringLiteral("%1  %2").arg(a.name, -32).arg(storage::toString(a.role), -13);
    QStringList notes;
    if (!a.fullName.isEmpty()) notes << a.fullName;
    if (a.disabled) notes << QStringLiteral("disabled");
    if (a.singleUser) notes << QStringLiteral("demo database's own account");
    if (a.lockedAt(QDateTime::currentDateTimeUtc()))
      notes << QStringLiteral("locked until %1 UTC (account unlock %2)")
                   .arg(a.lockedUntil.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm")), a.name);
    else if (a.failedSignIns > 0)
      notes << QStringLiteral("%1 wrong password(s) since the last sign-in").arg(a.failedSignIns);
    text += (line + QStringLiteral("  ") + notes.join(QStringLiteral(", "))).trimmed() +
            QLatin1Char('\n');
  }
  return text;
}

}  // namespace

int runAccount(const QStringList& arguments) {
  // One line on stderr for a problem; the storage log's migrations of a new file are not news.
  QLoggingCategory::setFilterRules(QStringLiteral("turmell.storage.info=false"));
  const QString sub = arguments.value(1);
  const QString command = QStringLiteral("account %1").arg(sub).trimmed();
  if (sub.isEmpty() || sub.startsWith(QLatin1Char('-'))) {
    if (sub == QLatin1String("--help") || sub == QLatin1String("-h")) {
      printOut(QStringLiteral("Usage: turmell-cli account <%1> [options]\n"
                              "Manages the accounts of a records database (administrators; "
                              "anyone may change their own password).\n"
                              "'turmell-cli account <subcommand> --help' describes one.\n")
                   .arg(kSubcommands.split(QStringLiteral(", ")).join(QLatin1Char('|'))));
      return kExitOk;
    }
    printError(QStringLiteral("account"),
               QStringLiteral("no subcommand given (%1)").arg(kSubcommands));
    return kExitUsage;
  }
  if (!kSubcommands.split(QStringLiteral(", ")).contains(sub)) {
    printError(QStringLiteral("account"),
               QStringLiteral("unknown subcommand \"%1\" (%2)").arg(sub, kSubcommands));
    return kExitUsage;
  }
  const bool add = sub == QLatin1String("add");
  const bool list = sub == QLatin1String("list");
  const bool passwd = sub == QLatin1String("passwd");

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("turmell-cli %1").arg(command));
  const QCommandLineOption database(
      QStringLiteral("database"),
      QStringLiteral("Records database: an SQLite file or \"postgresql:host=... dbname=...\" "
                     "(default: the platform's data folder)."),
      QStringLiteral("DB"));
  const QCommandLineOption role(QStringLiteral("role"),
                                QStringLiteral("add: clinician, administrator or researcher."),
                                QStringLiteral("ROLE"));
  const QCommandLineOption fullName(QStringLiteral("full-name"),
                                    QStringLiteral("add: the person's name, as reports print it."),
                                    QStringLiteral("TEXT"));
  const QCommandLineOption newPasswordFile(
      QStringLiteral("new-password-file"),
      QStringLiteral("add, passwd: the new password, the first line of FILE (mode 0600; - for "
                     "standard input). Without it it is asked for twice on the terminal."),
      QStringLiteral("FILE"));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("list: print JSON."));
  const SignInOptions signInOptions = signInOptionSpecs();
  parser.addOptions({database, signInOptions.user, signInOptions.passwordFile});
  if (add) parser.addOptions({role, fullName});
  if (add || passwd) parser.addOption(newPasswordFile);
  if (list) parser.addOption(json);
  if (!list) parser.addPositionalArgument(QStringLiteral("NAME"), QStringLiteral("The account."));

  QStringList rest = arguments.mid(1);
  rest[0] = QStringLiteral("turmell-cli %1").arg(command);
  if (auto exit =
          list ? parseOptionsOrExit(parser, rest, command) : parseOrExit(parser, rest, command))
    return *exit;
  QString name;
  if (!list) {
    const QStringList positional = parser.positionalArguments();
    if (positional.size() != 1) {
      printError(command, positional.isEmpty()
                              ? QStringLiteral("the account NAME is required")
                              : QStringLiteral("unexpected argument \"%1\"").arg(positional[1]));
      return kExitUsage;
    }
    name = positional[0];
  }
  std::optional<storage::Role> newRole;
  if (add) {
    if (auto exit = requireOptions(parser, {&role}, command)) return *exit;
    newRole = storage::roleFromString(parser.value(role));
    if (!newRole) {
      printError(command, QStringLiteral("--role \"%1\" is not clinician, administrator or "
                                         "researcher")
                              .arg(parser.value(role)));
      return kExitUsage;
    }
    if (const QString why = storage::checkAccountName(name); !why.isEmpty()) {
      printError(command, why);
      return kExitUsage;
    }
  }

  storage::DatabaseConfig config;
  if (auto exit =
          databaseOption(parser, database, command,
                         add ? DatabaseFile::MayBeCreated : DatabaseFile::MustExist, &config))
    return *exit;
  config.actor = QStringLiteral("turmell-cli %1").arg(command);
  storage::OpenReport report;
  auto db = storage::Database::open(config, &report);
  if (!db) {
    printError(command, report.message);
    return kExitDataError;
  }
  storage::AccessMode mode = storage::AccessMode::Unprotected;
  if (auto exit = accessModeOf(*db, command, &mode)) return *exit;

  // Who may do this: the first account of an unprotected database is its administrator, added
  // by whoever set the database up; a password of one's own; else an administrator.
  if (mode == storage::AccessMode::Unprotected && !list) {
    if (!add) {
      printError(command, QStringLiteral("there is no account called %1 (%2 has no accounts)")
                              .arg(name, config.describe()));
      return kExitDataError;
    }
    if (*newRole != storage::Role::Administrator) {
      printError(command, QStringLiteral("the first account of a database must be its "
                                         "administrator (--role administrator)"));
      return kExitDataError;
    }
  } else {
    const bool own = passwd && parser.value(signInOptions.user) == name;
    if (auto exit =
            signIn(parser, signInOptions, *db, command,
                   own ? storage::Permission::OwnPassword : storage::Permission::Administer))
      return *exit;
  }

  QString error;
  if (list) {
    const auto accounts = storage::listAccounts(*db, &error);
    if (!accounts) {
      printError(command, error);
      return kExitDataError;
    }
    if (parser.isSet(json)) {
      QJsonArray all;
      for (const storage::Account& a : *accounts) all.append(toJson(a));
      printOut(QJsonDocument(QJsonObject{{QStringLiteral("access"), storage::toString(mode)},
                                         {QStringLiteral("accounts"), all}})
                   .toJson(QJsonDocument::Indented));
    } else {
      printOut(listText(*accounts));
    }
    return kExitOk;
  }
  if (add || passwd) {
    if (!add && !storage::findAccount(*db, name, &error)) {
      printError(command, error.isEmpty()
                              ? QStringLiteral("there is no account called %1").arg(name)
                              : error);
      return kExitDataError;
    }
    const auto password =
        readSecret(parser.value(newPasswordFile), QStringLiteral("New password for %1: ").arg(name),
                   true, &error);
    if (!password) {
      printError(command, error);
      return kExitDataError;
    }
    // (addAccount and setAccountPassword refuse a weak password with their own message.)
    if (add) {
      const auto added = storage::addAccount(
          *db, {name, parser.value(fullName).trimmed(), *newRole, *password, false}, &error);
      if (!added) {
        printError(command, error);
        return kExitDataError;
      }
      printOut(QStringLiteral("added %1 (%2)\n").arg(added->name, storage::toString(added->role)));
    } else {
      if (!storage::setAccountPassword(*db, name, *password, &error)) {
        printError(command, error);
        return kExitDataError;
      }
      printOut(QStringLiteral("changed the password of %1\n").arg(name));
    }
    return kExitOk;
  }
  if (sub == QLatin1String("unlock")) {
    if (!storage::unlockAccount(*db, name, &error)) {
      printError(command, error);
      return kExitDataError;
    }
    printOut(QStringLiteral("unlocked %1: its failed sign-ins are forgotten\n").arg(name));
    return kExitOk;
  }
  const bool disable = sub == QLatin1String("disable");
  if (!storage::setAccountDisabled(*db, name, disable, &error)) {
    printError(command, error);
    return kExitDataError;
  }
  printOut(QStringLiteral("%1 %2\n").arg(
      disable ? QStringLiteral("disabled") : QStringLiteral("enabled"), name));
  return kExitOk;
}

}  // namespace turmell::cli
