// `turmell` started where there is no display (a terminal on a server, an SSH session, a
// systemd unit): --help and --version answer as any program does, and a start without a
// display says so in one line and exits 1 instead of aborting in Qt Gui (exit 134 before).
#include <gtest/gtest.h>

#include <QProcess>
#include <QProcessEnvironment>

#include "turmell/Version.h"

namespace {

struct GuiRun {
  int exitCode = -1;
  bool crashed = true;
  QString out;
  QString err;
};

GuiRun runWithoutDisplay(const QStringList& args) {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.remove(QStringLiteral("DISPLAY"));
  env.remove(QStringLiteral("WAYLAND_DISPLAY"));
  env.remove(QStringLiteral("QT_QPA_PLATFORM"));
  QProcess p;
  p.setProcessEnvironment(env);
  p.start(QStringLiteral(TURMELL_GUI_PATH), args);
  GuiRun r;
  if (!p.waitForStarted(10000) || !p.waitForFinished(120000)) {
    p.kill();
    p.waitForFinished();
    return r;
  }
  r.crashed = p.exitStatus() != QProcess::NormalExit;
  r.exitCode = p.exitCode();
  r.out = QString::fromLocal8Bit(p.readAllStandardOutput());
  r.err = QString::fromLocal8Bit(p.readAllStandardError());
  return r;
}

TEST(GuiWithoutDisplay, HelpListsTheOptions) {
  for (const char* flag : {"--help", "-h"}) {
    const GuiRun r = runWithoutDisplay({QString::fromLatin1(flag)});
    ASSERT_FALSE(r.crashed) << flag << ": " << r.err.toStdString();
    EXPECT_EQ(r.exitCode, 0) << flag;
    EXPECT_TRUE(r.out.contains(QLatin1String("--demo"))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QLatin1String("--database"))) << r.out.toStdString();
  }
}

TEST(GuiWithoutDisplay, VersionPrintsTheVersion) {
  const GuiRun r = runWithoutDisplay({QStringLiteral("--version")});
  ASSERT_FALSE(r.crashed) << r.err.toStdString();
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_TRUE(r.out.contains(QString::fromLatin1(turmell::kVersion))) << r.out.toStdString();
}

TEST(GuiWithoutDisplay, AStartSaysThereIsNoDisplayAndExits1) {
  for (const QStringList& args : {QStringList{}, QStringList{QStringLiteral("--demo")}}) {
    const GuiRun r = runWithoutDisplay(args);
    ASSERT_FALSE(r.crashed) << r.err.toStdString();
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.startsWith(QLatin1String("turmell: no display"))) << r.err.toStdString();
    EXPECT_EQ(r.err.count(QLatin1Char('\n')), 1) << "one line: " << r.err.toStdString();
  }
}

}  // namespace
