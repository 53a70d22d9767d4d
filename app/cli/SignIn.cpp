#include "SignIn.h"

#include <QFile>
#include <QFileInfo>
#include <cstdio>

#include "CliCommon.h"

#ifdef Q_OS_UNIX
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>
#endif

namespace turmell::cli {
namespace {

// Reads one line of at most 1024 bytes (and the newline) from `in`.
std::optional<QByteArray> firstLine(QIODevice& in, const QString& what, QString* error) {
  QByteArray line = in.readLine(1026);
  if (line.endsWith('\n')) line.chop(1);
  if (line.endsWith('\r')) line.chop(1);
  if (line.isEmpty()) {
    *error = QStringLiteral("%1 holds no password").arg(what);
    return std::nullopt;
  }
  if (line.size() > 1024) {
    *error = QStringLiteral("%1: the password is longer than 1024 bytes").arg(what);
    return std::nullopt;
  }
  return line;
}

#ifdef Q_OS_UNIX
// One line typed on the terminal without echo, or none at end of input.
std::optional<QByteArray> askTerminal(const QString& prompt) {
  std::fputs(prompt.toLocal8Bit().constData(), stderr);
  std::fflush(stderr);
  termios old{};
  const bool tty = ::tcgetattr(STDIN_FILENO, &old) == 0;
  if (tty) {
    termios quiet = old;
    quiet.c_lflag &= ~static_cast<tcflag_t>(ECHO);
    ::tcsetattr(STDIN_FILENO, TCSAFLUSH, &quiet);
  }
  char buffer[1100];
  const bool read = std::fgets(buffer, sizeof buffer, stdin) != nullptr;
  if (tty) ::tcsetattr(STDIN_FILENO, TCSAFLUSH, &old);
  std::fputs("\n", stderr);
  if (!read) return std::nullopt;
  QByteArray line(buffer);
  if (line.endsWith('\n')) line.chop(1);
  return line;
}
#endif

}  // namespace

SignInOptions signInOptionSpecs() {
  return {QCommandLineOption(
              QStringLiteral("user"),
              QStringLiteral("The account to sign in with (needed on a database with accounts)."),
              QStringLiteral("NAME")),
          QCommandLineOption(
              QStringLiteral("password-file"),
              QStringLiteral("Read the account's password from the first line of FILE (mode "
                             "0600; /dev/fd/N or - for standard input). Without it the password "
                             "is asked for on the terminal."),
              QStringLiteral("FILE"))};
}

std::optional<QByteArray> readSecret(const QString& file, const QString& prompt, bool confirm,
                                     QString* error) {
  if (!file.isEmpty()) {
    QFile in;
    if (file == QLatin1String("-")) {
      if (!in.open(stdin, QIODevice::ReadOnly)) {
        *error = QStringLiteral("cannot read standard input");
        return std::nullopt;
      }
      return firstLine(in, QStringLiteral("standard input"), error);
    }
#ifdef Q_OS_UNIX
    struct stat st {};
    if (::stat(QFile::encodeName(file).constData(), &st) == 0 && S_ISREG(st.st_mode) &&
        (st.st_mode & 077) != 0) {
      *error = QStringLiteral("%1 can be read by other users: chmod 600 %1").arg(file);
      return std::nullopt;
    }
#endif
    in.setFileName(file);
    if (!in.open(QIODevice::ReadOnly)) {
      *error = QStringLiteral("cannot read the password file %1: %2").arg(file, in.errorString());
      return std::nullopt;
    }
    return firstLine(in, file, error);
  }
#ifdef Q_OS_UNIX
  if (::isatty(STDIN_FILENO) == 0) {
    *error =
        QStringLiteral("no terminal to ask for the password on: give it with --password-file FILE");
    return std::nullopt;
  }
  const auto first = askTerminal(prompt);
  if (!first || first->isEmpty()) {
    *error = QStringLiteral("no password given");
    return std::nullopt;
  }
  if (confirm) {
    const auto again = askTerminal(QStringLiteral("Type it again: "));
    if (!again || *again != *first) {
      *error = QStringLiteral("the two passwords differ");
      return std::nullopt;
    }
  }
  return first;
#else
  Q_UNUSED(prompt);
  Q_UNUSED(confirm);
  *error = QStringLiteral("give the password with --password-file FILE");
  return std::nullopt;
#endif
}

std::optional<int> accessModeOf(storage::Database& db, const QString& command,
                                storage::AccessMode* mode) {
  QString error;
  const auto m = storage::accessMode(db, &error);
  if (!m) {
    printError(command, error);
    return kExitDataError;
  }
  *mode = *m;
  return std::nullopt;
}

std::optional<int> signIn(const QCommandLineParser& parser, const SignInOptions& options,
                          storage::Database& db, const QString& command, storage::Permission needed,
                          storage::AccessMode* modeOut) {
  if (parser.isSet(options.passwordFile) && !parser.isSet(options.user)) {
    printError(command, QStringLiteral("--password-file needs --user NAME"));
    return kExitUsage;
  }
  storage::AccessMode mode = storage::AccessMode::Unprotected;
  if (auto exit = accessModeOf(db, command, &mode)) return *exit;
  if (modeOut) *modeOut = mode;

  std::optional<storage::Account> account;
  if (parser.isSet(options.user)) {
    if (mode == storage::AccessMode::Unprotected) {
      printError(command,
                 QStringLiteral("--user: %1 has no accounts yet (its administrator is created "
                                "with: turmell-cli account add NAME --role administrator)")
                     .arg(db.config().describe()));
      return kExitDataError;
    }
    const QString name = parser.value(options.user);
    QString error;
    const auto password = readSecret(parser.value(options.passwordFile),
                                     QStringLiteral("Password for %1: ").arg(name), false, &error);
    if (!password) {
      printError(command, error);
      return kExitDataError;
    }
    const storage::SignIn in = storage::authenticate(db, name, *password);
    if (!in.account) {
      printError(command, in.message);
      return kExitDataError;
    }
    account = in.account;
  } else if (mode == storage::AccessMode::SingleUser) {
    QString error;
    account = storage::singleUserAccount(db, &error);
    if (!account) {
      printError(command, error);
      return kExitDataError;
    }
  } else if (mode == storage::AccessMode::Accounts) {
    printError(command,
               QStringLiteral("%1 has accounts: sign in with --user NAME (and --password-file "
                              "FILE, or type the password when asked)")
                   .arg(db.config().describe()));
    return kExitUsage;
  }
  if (account) {
    if (const QString why = storage::refusal(account->role, needed); !why.isEmpty()) {
      printError(command, QStringLiteral("%1: %2").arg(account->name, why));
      return kExitDataError;
    }
    storage::actAs(db, *account);
  }
  return std::nullopt;
}

}  // namespace turmell::cli
