#include <gtest/gtest.h>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QTranslator>

#include "turmell/ui/AppSettings.h"
#include "turmell/ui/ConnectionDialog.h"

namespace turmell::ui {
namespace {

TEST(ConnectionDialog, AcceptsATypedPortThatIsNotDetected) {
  ConnectionRequest last;
  last.kind = LinkKind::Device;
  last.port = QStringLiteral("/tmp/ttyTurmell");
  last.baud = 1000000;
  ConnectionDialog dialog({QStringLiteral("/dev/ttyACM0")}, last);
  const ConnectionRequest r = dialog.request();
  EXPECT_EQ(r.kind, LinkKind::Device);
  EXPECT_EQ(r.port, QStringLiteral("/tmp/ttyTurmell"));
  EXPECT_EQ(r.baud, 1000000);
}

TEST(ConnectionDialog, ReplayNeedsAFile) {
  ConnectionRequest last;
  last.kind = LinkKind::Replay;
  ConnectionDialog dialog({}, last);
  auto* box = dialog.findChild<QDialogButtonBox*>();
  ASSERT_NE(box, nullptr);
  EXPECT_FALSE(box->button(QDialogButtonBox::Ok)->isEnabled());
}

TEST(AppSettings, SurviveASaveAndLoad) {
  QTemporaryDir dir;
  QSettings settings(dir.filePath(QStringLiteral("t.ini")), QSettings::IniFormat);
  AppSettings a;
  a.language = QStringLiteral("es");
  a.jerkThreshold = 0.35;
  a.trialsPerKind = 4;
  a.databasePath = QStringLiteral("/data/clinic.sqlite");
  a.romRepeatability_deg = 1.9;
  a.save(settings);
  const AppSettings b = AppSettings::load(settings);
  EXPECT_DOUBLE_EQ(b.romRepeatability_deg, 1.9);
  EXPECT_EQ(b.language, QStringLiteral("es"));
  EXPECT_DOUBLE_EQ(b.jerkThreshold, 0.35);
  EXPECT_EQ(b.trialsPerKind, 4);
  EXPECT_EQ(b.databasePath, QStringLiteral("/data/clinic.sqlite"));
}

TEST(AppSettings, RejectUnknownLanguagesAndWildCounts) {
  QTemporaryDir dir;
  QSettings settings(dir.filePath(QStringLiteral("t.ini")), QSettings::IniFormat);
  settings.setValue(QStringLiteral("ui/language"), QStringLiteral("klingon"));
  settings.setValue(QStringLiteral("capture/trialsPerKind"), 1000);
  settings.setValue(QStringLiteral("clinical/romRepeatabilityDeg"), -3.0);
  const AppSettings a = AppSettings::load(settings);
  EXPECT_EQ(a.language, QStringLiteral("en"));
  EXPECT_EQ(a.trialsPerKind, 10);
  EXPECT_DOUBLE_EQ(a.romRepeatability_deg, 0.0);
  // Unset: the borrowed default (docs/clinical.md).
  EXPECT_DOUBLE_EQ(AppSettings{}.romRepeatability_deg, 2.8);
}

TEST(Translations, SpanishIsEmbeddedAndComplete) {
  QTranslator translator;
  ASSERT_TRUE(translator.load(QStringLiteral(":/i18n/turmell_es.qm")));
  EXPECT_EQ(translator.translate("turmell::ui::MainWindow", "Results"),
            QStringLiteral("Resultados"));
  EXPECT_FALSE(translator.translate("turmell::ui::StatusBanner", "No patient selected").isEmpty());
}

}  // namespace
}  // namespace turmell::ui

#include <QApplication>

#include "turmell/ui/CaptureView.h"
#include "turmell/ui/MainWindow.h"

namespace turmell::ui {
namespace {

TEST(Translations, TheSpanishWindowFitsA1280By800Screen) {
  QTranslator translator;
  ASSERT_TRUE(translator.load(QStringLiteral(":/i18n/turmell_es.qm")));
  QApplication::installTranslator(&translator);
  {
    MainWindow window;
    SessionContext c;
    c.patientName = QStringLiteral("María de los Ángeles Fernández-Villaverde");
    c.patientIdentifier = QStringLiteral("HCL-2026-000123");
    c.side = Side::Right;
    c.calibrationDate = QDateTime::currentDateTime().addDays(-40);
    window.setContext(c);
    LinkStatus link;
    link.kind = LinkKind::Simulated;
    link.frameRate_hz = 200;
    link.droppedFrames = 12;
    window.setLinkStatus(link);
    window.resize(1280, 800);
    window.show();
    EXPECT_LE(window.minimumSizeHint().width(), 1280);
    EXPECT_LE(window.width(), 1280);
    EXPECT_EQ(window.action(MainWindow::Action::ShowResults)->text(),
              QStringLiteral("&Resultados"));
    // Every view, the Capture view with the 3D pane beside it and a capture under way (its
    // longest button text): the window grew past the screen in the walk of session 6.
    window.captureView()->setPlan(1, 2);
    window.captureView()->begin();
    for (MainWindow::View v : {MainWindow::View::Live, MainWindow::View::Capture,
                               MainWindow::View::Results, MainWindow::View::Report}) {
      window.showView(v);
      QApplication::processEvents();
      EXPECT_LE(window.minimumSizeHint().width(), 1280) << "view " << static_cast<int>(v);
      EXPECT_LE(window.width(), 1280) << "view " << static_cast<int>(v);
    }
  }
  QApplication::removeTranslator(&translator);
}

}  // namespace
}  // namespace turmell::ui
