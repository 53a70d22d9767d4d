#include "CliCommon.h"

#include <QCoreApplication>
#include <QFile>
#include <QTextStream>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>
#include <variant>

#include "turmell/device/ProfileLookup.h"

namespace turmell::cli {
namespace {

// The value of a "--option FILE" read by `load` (whose message names the file and what is wrong
// with it), or `fallback` when the option is not set. On a bad file prints the message and
// returns kExitDataError.
template <class T>
std::optional<int> fileOption(const QCommandLineParser& parser, const QCommandLineOption& option,
                              const QString& command,
                              std::variant<T, QString> (*load)(const QString&), const T& fallback,
                              T* value) {
  *value = fallback;
  if (!parser.isSet(option)) return std::nullopt;
  auto loaded = load(parser.value(option));
  if (const auto* message = std::get_if<QString>(&loaded)) {
    printError(command, *message);
    return kExitDataError;
  }
  *value = std::get<T>(std::move(loaded));
  return std::nullopt;
}

}  // namespace

void printError(const QString& command, const QString& message) {
  QString line = QStringLiteral("turmell-cli");
  if (!command.isEmpty()) line += QLatin1Char(' ') + command;
  line += QStringLiteral(": ") + message;
  line.replace(QLatin1Char('\n'), QLatin1Char(' '));
  const QByteArray bytes = line.toUtf8() + '\n';
  std::fwrite(bytes.constData(), 1, static_cast<std::size_t>(bytes.size()), stderr);
  std::fflush(stderr);
}

namespace {
// Set by the first failed or short write to standard output.
int g_stdoutErrno = 0;
}  // namespace

void printOut(const QByteArray& bytes) {
  if (g_stdoutErrno != 0) return;
  errno = 0;
  const std::size_t n = static_cast<std::size_t>(bytes.size());
  if (std::fwrite(bytes.constData(), 1, n, stdout) != n || std::fflush(stdout) != 0)
    g_stdoutErrno = errno != 0 ? errno : EIO;
}

std::optional<QString> standardOutputError() {
  if (g_stdoutErrno == 0) {
    errno = 0;
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) g_stdoutErrno = errno != 0 ? errno : EIO;
  }
  if (g_stdoutErrno == 0) return std::nullopt;
  return QStringLiteral("cannot write to standard output: %1")
      .arg(QString::fromLocal8Bit(std::strerror(g_stdoutErrno)));
}

void printOut(const QString& text) { printOut(text.toUtf8()); }

std::optional<double> parseNumber(const QString& text) {
  bool ok = false;
  const double value = text.trimmed().toDouble(&ok);
  if (!ok || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<std::pair<double, double>> parseRange(const QString& text) {
  // The first ':' not at position 0 separates MIN and MAX (MIN may be negative).
  const qsizetype colon = text.indexOf(QLatin1Char(':'), 1);
  if (colon < 0) return std::nullopt;
  const auto lo = parseNumber(text.left(colon));
  const auto hi = parseNumber(text.mid(colon + 1));
  if (!lo || !hi || *lo > *hi) return std::nullopt;
  return std::pair{*lo, *hi};
}

std::optional<int> parseOrExit(QCommandLineParser& parser, const QStringList& arguments,
                               const QString& command) {
  const QCommandLineOption help({QStringLiteral("h"), QStringLiteral("help")},
                                QStringLiteral("Show this help."));
  parser.addOption(help);
  if (!parser.parse(arguments)) {
    printError(command, parser.errorText() + QStringLiteral(" (see --help)"));
    return kExitUsage;
  }
  if (parser.isSet(help)) {
    QString text = parser.helpText();
    // QCommandLineParser names the program by the executable's path; show the invocation.
    const QStringList appArguments = QCoreApplication::arguments();
    const QString program = appArguments.isEmpty() ? arguments.first() : appArguments.first();
    text.replace(QStringLiteral("Usage: ") + program,
                 QStringLiteral("Usage: turmell-cli ") + command);
    printOut(text);
    return kExitOk;
  }
  return std::nullopt;
}

std::optional<int> parseOptionsOrExit(QCommandLineParser& parser, const QStringList& arguments,
                                      const QString& command) {
  if (auto exit = parseOrExit(parser, arguments, command)) return exit;
  if (!parser.positionalArguments().isEmpty()) {
    printError(
        command,
        QStringLiteral("unexpected argument \"%1\"").arg(parser.positionalArguments().first()));
    return kExitUsage;
  }
  return std::nullopt;
}

std::optional<int> requireOptions(const QCommandLineParser& parser,
                                  std::initializer_list<const QCommandLineOption*> options,
                                  const QString& command) {
  for (const QCommandLineOption* option : options) {
    if (parser.isSet(*option)) continue;
    const QString value =
        option->valueName().isEmpty() ? QString() : QLatin1Char(' ') + option->valueName();
    printError(command, QStringLiteral("--%1%2 is required").arg(option->names().first(), value));
    return kExitUsage;
  }
  return std::nullopt;
}

std::optional<int> anthropometryOption(const QCommandLineParser& parser,
                                       const QCommandLineOption& option, const QString& command,
                                       kinematics::Anthropometry* anthropometry) {
  return fileOption(parser, option, command, kinematics::loadAnthropometry,
                    kinematics::Anthropometry{}, anthropometry);
}

QCommandLineOption deviceOptionSpec(const QString& purpose) {
  const QStringList names = device::installedDeviceProfileNames();
  return QCommandLineOption(
      QStringLiteral("device"),
      QStringLiteral("Device profile%1: an installed name%2 or a JSON file (default: the "
                     "built-in prototype).")
          .arg(purpose.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(purpose),
               names.isEmpty() ? QString()
                               : QStringLiteral(" (%1)").arg(names.join(QStringLiteral(", ")))),
      QStringLiteral("NAME|FILE"));
}

std::optional<int> deviceProfileOption(const QCommandLineParser& parser,
                                       const QCommandLineOption& option, const QString& command,
                                       device::DeviceProfile* profile) {
  return fileOption(parser, option, command, device::findDeviceProfile,
                    device::defaultDeviceProfile(), profile);
}

std::optional<int> databaseOption(const QCommandLineParser& parser,
                                  const QCommandLineOption& option, const QString& command,
                                  DatabaseFile file, storage::DatabaseConfig* config) {
  const QString value =
      parser.isSet(option) ? parser.value(option) : storage::DatabaseConfig::defaultSqlitePath();
  QString error;
  auto parsed = storage::DatabaseConfig::fromString(value, &error);
  if (!parsed) {
    printError(command, QStringLiteral("--%1: %2").arg(option.names().first(), error));
    return kExitUsage;
  }
  if (file == DatabaseFile::MustExist && parsed->backend == storage::Backend::Sqlite &&
      !QFile::exists(parsed->sqlitePath)) {
    printError(command, QStringLiteral("%1 does not exist").arg(parsed->sqlitePath));
    return kExitDataError;
  }
  *config = *parsed;
  return std::nullopt;
}

std::optional<int> sessionOption(const QCommandLineParser& parser, const QCommandLineOption& option,
                                 const QString& command, qint64* sessionId) {
  bool ok = false;
  *sessionId = parser.value(option).toLongLong(&ok);
  if (!ok || *sessionId <= 0) {
    printError(command, QStringLiteral("--%1 \"%2\" is not a session id")
                            .arg(option.names().first(), parser.value(option)));
    return kExitUsage;
  }
  return std::nullopt;
}

QJsonArray toJson(const Eigen::Vector3d& v) { return QJsonArray{v.x(), v.y(), v.z()}; }

QJsonArray toJson(const Eigen::Matrix<double, 6, 1>& v) {
  QJsonArray a;
  for (int i = 0; i < 6; ++i) a.append(v[i]);
  return a;
}

std::optional<storage::Patient> findPatient(storage::ClinicalRecords& records, const QString& who,
                                            QString* error) {
  std::optional<storage::Patient> found = records.patientByIdentifier(who);
  if (!found) {
    bool isId = false;
    const qint64 id = who.toLongLong(&isId);
    if (isId && id > 0) found = records.patient(id);
  }
  if (!found && error)
    *error =
        records.lastReadError().isEmpty()
            ? QStringLiteral("no patient \"%1\" (neither an identifier nor a record id)").arg(who)
            : records.lastReadError();
  return found;
}

}  // namespace turmell::cli
