#include <QCoreApplication>
#include <QDir>
#include <QGuiApplication>
#include <QStringList>
#include <cstring>
#include <functional>
#include <memory>
#include <utility>

#include <sys/stat.h>
#include <unistd.h>

#include "CliCommon.h"
#include "Commands.h"
#include "turmell/Version.h"
#include "turmell/analysis/SolverLogging.h"

namespace {

struct Subcommand {
  const char* name;
  const char* summary;
  std::function<int(const QStringList&)> run;
};

// Subcommands, in the order of the data path.
const std::vector<Subcommand>& subcommands() {
  static const std::vector<Subcommand> table{
      {"fk", "forward kinematics of the ankle model at (θ1, θ2)", turmell::cli::runFk},
      {"workspace", "maximal wire length per module over a (θ1, θ2) range",
       turmell::cli::runWorkspace},
      {"device", "the device profile, its conditioning and a pose noise study",
       turmell::cli::runDevice},
      {"calibrate", "eq. 41 offset and scale per sensor from readings at known lengths",
       turmell::cli::runCalibrate},
      {"trilaterate", "platform vertices from the seven wire lengths (CSV in, CSV out)",
       turmell::cli::runTrilaterate},
      {"fit", "talocrural and subtalar axes and range of motion from labelled poses",
       turmell::cli::runFit},
      {"simulate", "the simulated device's byte stream for a scripted movement",
       turmell::cli::runSimulate},
      {"record", "record a serial device's raw bytes with host timestamps",
       turmell::cli::runRecord},
      {"decode", "decode a byte stream or recording: frame counters or samples",
       turmell::cli::runDecode},
      {"capture", "capture a trial (simulated or serial device) into the records database",
       turmell::cli::runCapture},
      {"db", "check, back up or restore a clinical records database", turmell::cli::runDb},
      {"export", "a stored session's poses (fit input) or raw frames as CSV",
       turmell::cli::runExport},
      {"demo", "a whole simulated session (trials and analysis) into the records database",
       turmell::cli::runDemo},
      {"report", "a session's report (PDF, results or per-sample CSV) or a progress report",
       turmell::cli::runReport},
      {"progress", "one patient's results over visits: changes, left against right",
       turmell::cli::runProgress},
      {"account", "the accounts of a records database: add, list, disable, passwd",
       turmell::cli::runAccount},
  };
  return table;
}

QString usage() {
  QString text = QStringLiteral(
      "Usage: turmell-cli <command> [options]\n"
      "Scriptable interface to the Turmell-Meter software. Millimetres and degrees throughout.\n\n"
      "Commands:\n");
  for (const Subcommand& c : subcommands())
    text += QStringLiteral("  %1%2\n")
                .arg(QString::fromLatin1(c.name), -14)
                .arg(QString::fromUtf8(c.summary));
  text += QStringLiteral(
      "\n'turmell-cli <command> --help' describes a command.\n"
      "Exit codes: 0 success, 1 unusable input data, 2 usage error.\n");
  return text;
}

// The exit code of a command that returned `code`: every command's output is checked, and a
// failed write to standard output turns success into exit code 1.
int finished(int code, const QString& command) {
  if (const auto error = turmell::cli::standardOutputError()) {
    turmell::cli::printError(command, *error);
    if (code == turmell::cli::kExitOk) code = turmell::cli::kExitDataError;
  }
  return code;
}

}  // namespace

int main(int argc, char* argv[]) {
  turmell::analysis::initialiseSolverLogging(argv[0]);
  // Reports paint text and images: they need Qt Gui, which runs headless on the offscreen
  // platform; every other command stays a QCoreApplication. QGuiApplication gets the program
  // name only (it would take "--session ID" for X11 session management and drop it): the
  // command's arguments are read from argv below.
  const bool gui = argc > 1 && std::strcmp(argv[1], "report") == 0;
  int guiArgc = 1;
  std::unique_ptr<QCoreApplication> app;
  if (gui) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    // Without a login session there is no XDG_RUNTIME_DIR and Qt Gui warns on stderr, which
    // must carry nothing but the command's own error line: give it a private one.
    if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
      const QByteArray dir = QDir::tempPath().toLocal8Bit() + "/runtime-" +
                             QByteArray::number(static_cast<qulonglong>(::getuid()));
      ::mkdir(dir.constData(), 0700);
      qputenv("XDG_RUNTIME_DIR", dir);
    }
    app = std::make_unique<QGuiApplication>(guiArgc, argv);
  } else {
    app = std::make_unique<QCoreApplication>(argc, argv);
  }
  QCoreApplication::setApplicationName(QStringLiteral("turmell-cli"));
  QCoreApplication::setOrganizationName(QString::fromLatin1(turmell::kOrganizationName));
  QCoreApplication::setApplicationVersion(QString::fromLatin1(turmell::kVersion));

  QStringList args = QCoreApplication::arguments();
  if (gui) {
    args.clear();
    for (int i = 0; i < argc; ++i) args << QString::fromLocal8Bit(argv[i]);
  }
  if (args.size() < 2) {
    turmell::cli::printError({}, QStringLiteral("no command given (see --help)"));
    return turmell::cli::kExitUsage;
  }
  const QString first = args.at(1);
  if (first == QLatin1String("--help") || first == QLatin1String("-h") ||
      first == QLatin1String("help")) {
    turmell::cli::printOut(usage());
    return finished(turmell::cli::kExitOk, {});
  }
  if (first == QLatin1String("--version") || first == QLatin1String("-v")) {
    turmell::cli::printOut(
        QStringLiteral("turmell-cli %1\n").arg(QString::fromLatin1(turmell::kVersion)));
    return finished(turmell::cli::kExitOk, {});
  }
  for (const Subcommand& c : subcommands()) {
    if (first == QLatin1String(c.name)) {
      QStringList rest = args.mid(2);
      rest.prepend(first);
      return finished(c.run(rest), first);
    }
  }
  turmell::cli::printError({}, QStringLiteral("unknown command \"%1\" (see --help)").arg(first));
  return turmell::cli::kExitUsage;
}
