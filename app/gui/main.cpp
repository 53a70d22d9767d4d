#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFutureWatcher>
#include <QImage>
#include <QLibraryInfo>
#include <QLocale>
#include <QMessageBox>
#include <QPixmap>
#include <QScreen>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QTranslator>
#include <QtConcurrent/QtConcurrentRun>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>

#include "SessionController.h"
#include "StallMonitor.h"
#include "turmell/Version.h"
#include "turmell/analysis/SolverLogging.h"
#include "turmell/device/DeviceProfile.h"
#include "turmell/report/ReportLanguage.h"
#include "turmell/storage/DatabaseConfig.h"
#include "turmell/ui/AppSettings.h"
#include "turmell/ui/ConnectionDialog.h"
#include "turmell/ui/MainWindow.h"
#include "turmell/ui/NoticeBar.h"

namespace {

// Saves the whole window, 3D views included (QScreen::grabWindow, not QWidget::grab, which
// leaves window containers empty), then exits with 0 when saved and `ok`, else 1. The grab is
// on the GUI thread; the PNG encoding (~60 ms for a full window) runs on a worker so that the
// GUI thread is not blocked by it either.
void saveScreenshotAndExit(QWidget& window, const QString& path, bool ok) {
  QScreen* screen = window.screen();
  if (!screen) {
    std::fprintf(stderr, "turmell: no screen to take the screenshot from\n");
    QApplication::exit(1);
    return;
  }
  const QImage shot = screen->grabWindow(window.winId()).toImage();
  if (shot.isNull()) {
    std::fprintf(stderr, "turmell: the window could not be grabbed for the screenshot\n");
    QApplication::exit(1);
    return;
  }
  auto* watcher = new QFutureWatcher<bool>(&window);
  QObject::connect(watcher, &QFutureWatcher<bool>::finished, &window, [watcher, path, ok] {
    const bool saved = watcher->result();
    if (!saved) std::fprintf(stderr, "turmell: cannot write screenshot %s\n", qPrintable(path));
    QApplication::exit(saved && ok ? 0 : 1);
  });
  watcher->setFuture(QtConcurrent::run([shot, path] { return shot.save(path, "PNG"); }));
}

// Installs the application's and Qt's own translations for `language` ("en" needs none).
void installTranslations(QApplication& app, const QString& language) {
  if (language != QLatin1String("es")) return;
  auto* ours = new QTranslator(&app);
  if (ours->load(turmell::report::translationFile(turmell::report::Language::Spanish))) {
    QApplication::installTranslator(ours);
  } else {
    std::fprintf(stderr, "turmell: the Spanish translation is missing from this build\n");
  }
  auto* qt = new QTranslator(&app);
  if (qt->load(QLocale(QStringLiteral("es")), QStringLiteral("qtbase"), QStringLiteral("_"),
               QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    QApplication::installTranslator(qt);
  }
  QLocale::setDefault(QLocale(QLocale::Spanish, QLocale::Spain));
}

// True when the command line asks only for text (--help, --help-all, --version): that needs no
// display, and Qt Gui would abort without one.
bool asksForTextOnly(int argc, char* argv[]) {
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    if (std::strcmp(a, "-h") == 0 || std::strcmp(a, "--help") == 0 ||
        std::strcmp(a, "--help-all") == 0 || std::strcmp(a, "-v") == 0 ||
        std::strcmp(a, "--version") == 0 || std::strcmp(a, "-?") == 0)
      return true;
  }
  return false;
}

// False when Qt Gui has no way to show a window: no X11 or Wayland display and no platform
// chosen with QT_QPA_PLATFORM (offscreen, xcb, ...).
bool hasDisplay() {
  return !qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") ||
         !qEnvironmentVariableIsEmpty("DISPLAY") || !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
}

}  // namespace

int main(int argc, char* argv[]) {
  turmell::analysis::initialiseSolverLogging(argv[0]);
  // Qt3D's OpenGL renderer: the RHI one renders captures upside down under Mesa.
  if (qEnvironmentVariableIsEmpty("QT3D_RENDERER")) qputenv("QT3D_RENDERER", "opengl");
  // --session ID is taken out before QApplication sees it: Qt's own X11 session management
  // consumes "-session"/"--session" and its value.
  std::optional<QString> sessionArgument;
  {
    int kept = 1;
    for (int i = 1; i < argc; ++i) {
      const QByteArray a(argv[i]);
      if (a == "--session" || a == "-session") {
        sessionArgument = i + 1 < argc ? QString::fromLocal8Bit(argv[++i]) : QString();
      } else if (a.startsWith("--session=")) {
        sessionArgument = QString::fromLocal8Bit(a.mid(10));
      } else {
        argv[kept++] = argv[i];
      }
    }
    argv[kept] = nullptr;
    argc = kept;
  }
  const bool textOnly = asksForTextOnly(argc, argv);
  if (!textOnly && !hasDisplay()) {
    std::fprintf(stderr,
                 "turmell: no display to show the window on (DISPLAY and WAYLAND_DISPLAY are "
                 "not set). Start it from a desktop session, under xvfb-run, or with "
                 "QT_QPA_PLATFORM=offscreen; turmell-cli needs no display.\n");
    return 1;
  }
  // --help and --version are answered by a QCoreApplication (parser.process() exits there);
  // everything else runs in a QApplication.
  std::unique_ptr<QCoreApplication> application =
      textOnly ? std::make_unique<QCoreApplication>(argc, argv)
               : std::make_unique<QApplication>(argc, argv);
  QApplication::setApplicationName(QString::fromLatin1(turmell::kApplicationName));
  QApplication::setOrganizationName(QString::fromLatin1(turmell::kOrganizationName));
  QApplication::setApplicationVersion(QString::fromLatin1(turmell::kVersion));

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("Turmell-Meter ankle axis measurement."));
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption screenshot(
      QStringLiteral("screenshot"),
      QStringLiteral("Save the whole window as a PNG once it is shown (after --demo: once the "
                     "demo has finished), then exit."),
      QStringLiteral("FILE"));
  const QCommandLineOption demo(
      QStringLiteral("demo"),
      QStringLiteral("Run a scripted session on the simulated device (demo patient, neutral, "
                     "flexion, inversion, analysis) and end on the Results view."));
  const QCommandLineOption visits(
      QStringLiteral("visits"),
      QStringLiteral("With --demo: instead of the live session, a demo patient measured on the "
                     "simulated device over N visits (1 to 12, two weeks apart) of both ankles, "
                     "the involved left one catching up; ends on the Progress view."),
      QStringLiteral("N"));
  const QCommandLineOption database(
      QStringLiteral("database"),
      QStringLiteral("The records database (an SQLite file, or postgresql:host=... ). Default: "
                     "the settings' database, else the application data location; --demo "
                     "without --database uses a temporary one."),
      QStringLiteral("DB"));
  const QCommandLineOption language(QStringLiteral("lang"),
                                    QStringLiteral("User interface language: en or es."),
                                    QStringLiteral("LANG"));
  const QCommandLineOption view(
      QStringLiteral("view"),
      QStringLiteral("The workspace view to show at the end: live, capture, results, report or "
                     "progress."),
      QStringLiteral("VIEW"));
  const QCommandLineOption port(
      QStringLiteral("port"),
      QStringLiteral("Connect to the device on this serial port at start (e.g. /dev/rfcomm0, "
                     "/dev/ttyACM0, a pseudo-terminal); it reconnects by itself when the port "
                     "comes back."),
      QStringLiteral("DEV"));
  const QCommandLineOption baud(
      QStringLiteral("baud"),
      QStringLiteral("The serial baud rate with --port (default: the settings' last baud "
                     "rate, 500000 unless changed)."),
      QStringLiteral("N"));
  const QCommandLineOption simulate(
      QStringLiteral("simulate"),
      QStringLiteral("Connect the built-in simulated device at start (no hardware; every view, "
                     "the window title and the reports say SIMULATED)."));
  parser.addOption(simulate);
  const QCommandLineOption sessionOption(
      QStringLiteral("session"),
      QStringLiteral("Open this stored session of the database (its patient, its newest result, "
                     "chart, surface and report) and show its Results view."),
      QStringLiteral("ID"));
  parser.addOption(sessionOption);
  parser.addOption(screenshot);
  parser.addOption(port);
  parser.addOption(baud);
  parser.addOption(demo);
  parser.addOption(visits);
  parser.addOption(database);
  parser.addOption(language);
  parser.addOption(view);
  parser.process(*application);
  QApplication& app = *static_cast<QApplication*>(application.get());

  // --port DEV [--baud N]: a fixed serial port to connect to at start.
  std::optional<turmell::ui::ConnectionRequest> startConnection;
  if (parser.isSet(baud) && !parser.isSet(port)) {
    std::fprintf(stderr, "turmell: --baud needs --port\n");
    return 2;
  }
  if (parser.isSet(port) && parser.isSet(demo)) {
    std::fprintf(stderr,
                 "turmell: --port and --demo exclude each other (the demo uses the "
                 "simulated device)\n");
    return 2;
  }
  if (parser.isSet(port) && parser.isSet(simulate)) {
    std::fprintf(stderr, "turmell: --port and --simulate exclude each other\n");
    return 2;
  }
  if (parser.isSet(port) && parser.value(port).trimmed().isEmpty()) {
    std::fprintf(stderr, "turmell: --port needs a serial port path\n");
    return 2;
  }

  int demoVisits = 0;
  if (parser.isSet(visits)) {
    bool ok = false;
    demoVisits = parser.value(visits).toInt(&ok);
    if (!parser.isSet(demo)) {
      std::fprintf(stderr, "turmell: --visits needs --demo\n");
      return 2;
    }
    if (!ok || demoVisits < 1 || demoVisits > 12) {
      std::fprintf(stderr, "turmell: --visits %s is not a number of visits from 1 to 12\n",
                   qPrintable(parser.value(visits)));
      return 2;
    }
  }

  std::optional<qint64> openSessionId;
  if (sessionArgument) {
    bool ok = false;
    const qint64 id = sessionArgument->toLongLong(&ok);
    if (!ok || id <= 0) {
      std::fprintf(stderr, "turmell: --session %s is not a session id (a positive whole number)\n",
                   qPrintable(*sessionArgument));
      return 2;
    }
    if (parser.isSet(demo)) {
      std::fprintf(stderr, "turmell: --session and --demo exclude each other\n");
      return 2;
    }
    if (!parser.isSet(database)) {
      std::fprintf(stderr, "turmell: --session needs --database\n");
      return 2;
    }
    openSessionId = id;
  }

  QSettings store;
  turmell::ui::AppSettings settings = turmell::ui::AppSettings::load(store);
  if (parser.isSet(port)) {
    turmell::ui::ConnectionRequest request;
    request.kind = turmell::ui::LinkKind::Device;
    request.port = parser.value(port).trimmed();
    if (settings.lastBaud > 0) request.baud = settings.lastBaud;
    if (parser.isSet(baud)) {
      bool ok = false;
      const int n = parser.value(baud).toInt(&ok);
      if (!ok || n <= 0) {
        std::fprintf(stderr, "turmell: --baud %s is not a positive whole number\n",
                     qPrintable(parser.value(baud)));
        return 2;
      }
      request.baud = n;
    }
    startConnection = request;
  }
  if (parser.isSet(simulate)) {
    turmell::ui::ConnectionRequest request;
    request.kind = turmell::ui::LinkKind::Simulated;
    startConnection = request;
  }
  if (parser.isSet(language)) settings.language = parser.value(language);
  installTranslations(app, settings.language);

  // The device profile: the settings' file, else the built-in prototype.
  turmell::device::DeviceProfile profile = turmell::device::defaultDeviceProfile();
  QString profileProblem;
  if (!settings.deviceProfilePath.isEmpty()) {
    auto loaded = turmell::device::loadDeviceProfile(settings.deviceProfilePath);
    if (auto* p = std::get_if<turmell::device::DeviceProfile>(&loaded)) {
      profile = *p;
    } else {
      profileProblem = std::get<QString>(loaded);
    }
  }

  // The records database.
  QTemporaryDir demoDir;
  QString dbText = parser.value(database);
  if (dbText.isEmpty() && parser.isSet(demo)) {
    dbText = demoDir.filePath(QStringLiteral("demo.sqlite"));
  }
  if (dbText.isEmpty()) dbText = settings.databasePath;
  if (dbText.isEmpty()) dbText = turmell::storage::DatabaseConfig::defaultSqlitePath();
  QString configError;
  const auto config = turmell::storage::DatabaseConfig::fromString(dbText, &configError);
  if (!config) {
    std::fprintf(stderr, "turmell: %s\n", qPrintable(configError));
    return 2;
  }
  if (config->backend == turmell::storage::Backend::Sqlite) {
    QDir().mkpath(QFileInfo(config->sqlitePath).absolutePath());
  }

  turmell::ui::MainWindow window;
  const bool temporaryDemoDatabase = parser.isSet(demo) && parser.value(database).isEmpty();
  if (temporaryDemoDatabase) {
    window.setDatabaseNote(
        QCoreApplication::translate("main", "DEMO — temporary database, deleted on exit"));
  }
  turmell::app::SessionController controller(window, settings, *config, profile);
  QString dbMessage;
  const bool recordsOk = controller.openRecords(&dbMessage);
  // Before the notices below: connecting clears the notice bar.
  if (startConnection) controller.connectTo(*startConnection);
  // Before the window shows a patient: on records with accounts, who is working (issue 18).
  // The simulated demo is single-user and offers no administrator.
  if (recordsOk && !controller.signInAtStart(!parser.isSet(demo) && !parser.isSet(simulate)))
    return 0;
  window.show();
  if (!recordsOk) {
    window.notice()->showNotice(QCoreApplication::translate("main",
                                                            "The records database could not be "
                                                            "opened: %1")
                                    .arg(dbMessage));
  }
  if (!profileProblem.isEmpty()) {
    window.notice()->showNotice(
        QCoreApplication::translate("main",
                                    "The device profile could not be loaded (%1); "
                                    "using the built-in prototype.")
            .arg(profileProblem));
  }

  auto finalView = [&] {
    const QString v = parser.value(view);
    using View = turmell::ui::MainWindow::View;
    if (v == QLatin1String("live")) window.showView(View::Live);
    if (v == QLatin1String("capture")) window.showView(View::Capture);
    if (v == QLatin1String("results")) window.showView(View::Results);
    if (v == QLatin1String("report")) window.showView(View::Report);
    if (v == QLatin1String("progress")) window.showView(View::Progress);
  };
  auto takeScreenshotAndExit = [&](bool ok) {
    finalView();
    // Give the window (and its 3D views) time to lay out and render a few frames.
    QTimer::singleShot(1500, &window, [&window, &parser, &screenshot, ok] {
      saveScreenshotAndExit(window, parser.value(screenshot), ok);
    });
  };

  if (openSessionId) {
    if (!recordsOk) {
      std::fprintf(stderr, "turmell: %s\n", qPrintable(dbMessage));
      return 1;
    }
    if (!controller.openSession(*openSessionId)) {
      std::fprintf(stderr, "turmell: session %lld cannot be opened: %s\n",
                   static_cast<long long>(*openSessionId), qPrintable(window.notice()->text()));
      return 1;
    }
    window.showView(turmell::ui::MainWindow::View::Results);
  }

  if (parser.isSet(demo)) {
    if (!recordsOk) return 1;
    QObject::connect(&controller, &turmell::app::SessionController::demoFinished, &window,
                     [&](bool ok) {
                       if (!ok) std::fprintf(stderr, "turmell: the demo session failed\n");
                       if (parser.isSet(screenshot)) {
                         takeScreenshotAndExit(ok);
                       } else {
                         finalView();
                       }
                     });
    if (demoVisits > 0)
      QTimer::singleShot(300, &controller,
                         [&controller, demoVisits] { controller.runDemoVisits(demoVisits); });
    else
      QTimer::singleShot(300, &controller, &turmell::app::SessionController::runDemo);
  } else if (parser.isSet(screenshot)) {
    const auto opened = controller.workspace();
    if (openSessionId && opened && !opened->results.empty()) {
      // Once the stored result's chart and surface are on screen.
      auto taken = std::make_shared<bool>(false);
      QObject::connect(&controller, &turmell::app::SessionController::resultShown, &window,
                       [&, taken](qint64) {
                         if (*taken) return;
                         *taken = true;
                         takeScreenshotAndExit(true);
                       });
    } else {
      takeScreenshotAndExit(true);
    }
  } else {
    finalView();
  }
  // TURMELL_STALL_REPORT=FILE: the GUI thread's longest stalls, written at exit (docs/gui.md).
  turmell::app::StallMonitor stalls(qEnvironmentVariable("TURMELL_STALL_REPORT"));
  return app.exec();
}
