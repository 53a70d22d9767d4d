// `turmell --port DEV [--baud N]`: the executable connects at start to a fixed serial port (a
// socat pseudo-terminal with the simulated device's bytes on its far end), and refuses
// unusable combinations with exit 2 and one line on stderr.
#include <gtest/gtest.h>

#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <memory>

#include "AcquisitionTestUtil.h"
#include "PtyDevice.h"

namespace turmell::app {
namespace {

using acquisition::test::PtyDevice;
using acquisition::test::PtyPair;

QString guiPath() { return QStringLiteral(TURMELL_GUI_PATH); }

struct GuiRun {
  int exitCode = -1;
  QString stderrText;
};

// Runs turmell to the end while this process's event loop keeps serving the pty device.
GuiRun runGui(const QStringList& args) {
  QProcess p;
  p.start(guiPath(), args);
  if (!p.waitForStarted()) return {};
  if (!QTest::qWaitFor([&] { return p.state() == QProcess::NotRunning; }, 120000)) {
    p.kill();
    p.waitForFinished();
    return {};
  }
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
          QString::fromLocal8Bit(p.readAllStandardError())};
}

// The turmell: lines of stderr (Qt's own log lines aside).
QStringList ourErrors(const QString& text) {
  QStringList lines;
  for (const QString& l : text.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
    if (l.startsWith(QLatin1String("turmell: "))) lines << l;
  }
  return lines;
}

TEST(PortOption, RefusesUnusableCombinationsWithOneLineAndExit2) {
  QTemporaryDir dir;
  const QString db = dir.filePath(QStringLiteral("records.sqlite"));
  const struct {
    QStringList args;
    QString names;
  } cases[] = {
      {{QStringLiteral("--baud"), QStringLiteral("115200")}, QStringLiteral("--baud needs --port")},
      {{QStringLiteral("--port"), dir.filePath(QStringLiteral("tty")), QStringLiteral("--baud"),
        QStringLiteral("fast")},
       QStringLiteral("fast")},
      {{QStringLiteral("--port"), dir.filePath(QStringLiteral("tty")), QStringLiteral("--baud"),
        QStringLiteral("-9600")},
       QStringLiteral("-9600")},
      {{QStringLiteral("--port"), QStringLiteral(" ")}, QStringLiteral("serial port path")},
      {{QStringLiteral("--port"), dir.filePath(QStringLiteral("tty")), QStringLiteral("--demo")},
       QStringLiteral("--demo")},
      // The demo's visits (the Progress view's demo): with --demo only, 1 to 12.
      {{QStringLiteral("--visits"), QStringLiteral("3")}, QStringLiteral("--visits needs --demo")},
      {{QStringLiteral("--demo"), QStringLiteral("--visits"), QStringLiteral("13")},
       QStringLiteral("--visits 13")},
      {{QStringLiteral("--demo"), QStringLiteral("--visits"), QStringLiteral("many")},
       QStringLiteral("--visits many")},
  };
  for (const auto& c : cases) {
    const GuiRun r = runGui(QStringList(c.args) << QStringLiteral("--database") << db);
    EXPECT_EQ(r.exitCode, 2) << c.args.join(' ').toStdString();
    const QStringList errors = ourErrors(r.stderrText);
    ASSERT_EQ(errors.size(), 1) << r.stderrText.toStdString();
    EXPECT_TRUE(errors[0].contains(c.names)) << errors[0].toStdString();
  }
}

TEST(PortOption, ConnectsToThePortAtStart) {
  if (!PtyPair::available()) GTEST_SKIP() << "socat is not installed";
  QTemporaryDir dir;
  PtyPair pty(dir.path());
  ASSERT_TRUE(pty.start());
  PtyDevice device(pty.b());
  ASSERT_TRUE(device.open(false));
  ASSERT_EQ(device.bytesFromHost(), 0);

  const QString shot = dir.filePath(QStringLiteral("port.png"));
  const GuiRun r =
      runGui({QStringLiteral("--port"), pty.a(), QStringLiteral("--baud"), QStringLiteral("500000"),
              QStringLiteral("--database"), dir.filePath(QStringLiteral("records.sqlite")),
              QStringLiteral("--screenshot"), shot});
  EXPECT_EQ(r.exitCode, 0) << r.stderrText.toStdString();
  EXPECT_TRUE(ourErrors(r.stderrText).isEmpty()) << r.stderrText.toStdString();
  // The application opened the port and talked to the device (its handshake and commands).
  EXPECT_GT(device.bytesFromHost(), 0);
  EXPECT_FALSE(QImage(shot).isNull());
}

TEST(PortOption, AMissingPortStillOpensTheWindow) {
  QTemporaryDir dir;
  const QString shot = dir.filePath(QStringLiteral("missing.png"));
  const GuiRun r =
      runGui({QStringLiteral("--port"), dir.filePath(QStringLiteral("no-such-tty")),
              QStringLiteral("--database"), dir.filePath(QStringLiteral("records.sqlite")),
              QStringLiteral("--screenshot"), shot});
  EXPECT_EQ(r.exitCode, 0) << r.stderrText.toStdString();
  EXPECT_FALSE(QImage(shot).isNull());
}

}  // namespace
}  // namespace turmell::app
