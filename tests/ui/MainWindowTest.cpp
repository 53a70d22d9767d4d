#include <gtest/gtest.h>

#include <QAction>
#include <QSet>
#include <QTabWidget>
#include <QTest>

#include "turmell/ui/MainWindow.h"
#include "turmell/ui/StatusBanner.h"

namespace turmell::ui {
namespace {

TEST(MainWindow, OpensWithTheFiveViewsAndNoPatient) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  EXPECT_TRUE(window.windowTitle().startsWith(QStringLiteral("Turmell")));
  ASSERT_EQ(window.workspace()->count(), 5);  // Live, Capture, Results, Report, Progress
  EXPECT_EQ(window.workspace()->tabText(static_cast<int>(MainWindow::View::Progress)),
            QStringLiteral("Progress"));
  EXPECT_EQ(window.banner()->patientText(), QStringLiteral("No patient selected"));
  EXPECT_EQ(window.banner()->linkText(), QStringLiteral("Disconnected"));
}

TEST(MainWindow, EveryActionWithAShortcutHasADistinctOne) {
  MainWindow window;
  QSet<QString> seen;
  for (int i = 0; i <= static_cast<int>(MainWindow::Action::About); ++i) {
    const QKeySequence key = window.action(static_cast<MainWindow::Action>(i))->shortcut();
    if (key.isEmpty()) continue;
    EXPECT_FALSE(seen.contains(key.toString())) << key.toString().toStdString();
    seen.insert(key.toString());
  }
  EXPECT_GE(seen.size(), 12);
}

TEST(MainWindow, CaptureNeedsALinkAPatientAndASide) {
  MainWindow window;
  QAction* capture = window.action(MainWindow::Action::Capture);
  EXPECT_FALSE(capture->isEnabled());

  LinkStatus link;
  link.kind = LinkKind::Simulated;
  window.setLinkStatus(link);
  EXPECT_FALSE(capture->isEnabled());

  SessionContext context;
  context.patientName = QStringLiteral("Ana Pérez");
  window.setContext(context);
  EXPECT_FALSE(capture->isEnabled()) << "no side chosen";

  context.side = Side::Left;
  window.setContext(context);
  EXPECT_TRUE(capture->isEnabled());
  EXPECT_EQ(window.banner()->sideText(), QStringLiteral("LEFT ankle"));

  window.setLinkStatus({});
  EXPECT_FALSE(capture->isEnabled());
}

TEST(MainWindow, ShortcutsSwitchTheWorkspaceView) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  window.activateWindow();
  QTest::keyClick(&window, Qt::Key_3, Qt::ControlModifier);
  EXPECT_EQ(window.currentView(), MainWindow::View::Results);
  QTest::keyClick(&window, Qt::Key_2, Qt::ControlModifier);
  EXPECT_EQ(window.currentView(), MainWindow::View::Capture);
  window.action(MainWindow::Action::ShowReport)->trigger();
  EXPECT_EQ(window.currentView(), MainWindow::View::Report);
  QTest::keyClick(&window, Qt::Key_5, Qt::ControlModifier);
  EXPECT_EQ(window.currentView(), MainWindow::View::Progress);
}

TEST(MainWindow, ToolbarActionsEmitTheirRequests) {
  MainWindow window;
  int connects = 0, analyses = 0;
  QObject::connect(&window, &MainWindow::connectRequested, [&] { ++connects; });
  QObject::connect(&window, &MainWindow::analyseRequested, [&] { ++analyses; });
  window.action(MainWindow::Action::Connect)->trigger();
  SessionContext context;
  context.patientName = QStringLiteral("X");
  context.side = Side::Right;
  window.setContext(context);
  window.action(MainWindow::Action::Analyse)->trigger();
  EXPECT_EQ(connects, 1);
  EXPECT_EQ(analyses, 1);
  EXPECT_EQ(window.currentView(), MainWindow::View::Results);
}

}  // namespace
}  // namespace turmell::ui
