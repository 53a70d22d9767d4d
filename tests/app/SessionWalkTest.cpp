// A whole Monday-morning session as a physiotherapist meets it, in the real main window and its
// controller (built as main.cpp builds them) over a real SQLite database and the simulated device
// chosen in the Connect dialog: new patient (the form) → new session, right ankle → connect →
// calibrate (the wizard, wire by wire) → register the malleoli (the wizard) → the guided capture
// of five trials (live angles while they record) → analyse → the report, exported as a PDF →
// close the application and open it again (the stored result on screen at once) → a new session
// of the left ankle (nothing of the right one on screen) → its capture and analysis → the
// left/right comparison.
//
// Every step is driven through the window's own actions, dialogs and wizard buttons, and checked
// against the database and the views' state. TURMELL_WALK_SCREENSHOTS=<folder> saves every screen
// (walk-NN-name.png; TURMELL_WALK_LANG=es for the Spanish window, "-es" suffix) for docs/gui.md:
//   TURMELL_WALK_SCREENSHOTS=docs/screenshots QT3D_RENDERER=opengl
//     xvfb-run -a -s '-screen 0 1400x900x24' build/ci/tests/app/app_walk_tests
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QLabel>
#include <QLibraryInfo>
#include <QLineEdit>
#include <QListView>
#include <QLocale>
#include <QPlainTextEdit>
#include <QProcess>
#include <QPushButton>
#include <QRadioButton>
#include <QScreen>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QTranslator>
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>

#include "AnswerModal.h"
#include "SessionController.h"
#include "turmell/device/DeviceProfile.h"
#include "turmell/session/PatientProgress.h"
#include "turmell/session/SessionWorkspace.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Database.h"
#include "turmell/storage/DatabaseConfig.h"
#include "turmell/ui/AppSettings.h"
#include "turmell/ui/CalibrationWizard.h"
#include "turmell/ui/CaptureView.h"
#include "turmell/ui/MainWindow.h"
#include "turmell/ui/NewSessionDialog.h"
#include "turmell/ui/NoticeBar.h"
#include "turmell/ui/PatientDialog.h"
#include "turmell/ui/PatientPanel.h"
#include "turmell/ui/ProgressView.h"
#include "turmell/ui/RegistrationWizard.h"
#include "turmell/ui/ReportView.h"
#include "turmell/ui/ResultsView.h"
#include "turmell/ui/StatusBanner.h"

namespace turmell::app {
namespace {

constexpr int kTimeout_ms = 180000;  // shared 2-core machine, sanitizers

bool spanish() { return qEnvironmentVariable("TURMELL_WALK_LANG") == QLatin1String("es"); }

// The window (or the dialog on top of it) as a PNG in TURMELL_WALK_SCREENSHOTS.
void screenshot(QWidget& widget, const QString& name) {
  const QString dir = qEnvironmentVariable("TURMELL_WALK_SCREENSHOTS");
  if (dir.isEmpty()) return;
  QTest::qWait(600);  // the 3D view's next frames
  QWidget* top = widget.window();
  const QString file = QStringLiteral("%1/walk-%2%3.png")
                           .arg(dir, name, spanish() ? QStringLiteral("-es") : QString());
  EXPECT_TRUE(top->screen()->grabWindow(top->winId()).save(file)) << file.toStdString();
}

using test::answerNextModal;

template <typename T>
T* child(QWidget& parent, const char* name) {
  T* w = parent.findChild<T*>(QString::fromLatin1(name));
  EXPECT_NE(w, nullptr) << name;
  return w;
}

void click(QAbstractButton* b) {
  ASSERT_NE(b, nullptr);
  ASSERT_TRUE(QTest::qWaitFor([b] { return b->isEnabled(); }, kTimeout_ms))
      << b->objectName().toStdString() << " stays disabled";
  QTest::mouseClick(b, Qt::LeftButton);
}

void next(QWizard& w) { click(w.button(QWizard::NextButton)); }

struct Stored {
  qint64 patient = 0;
  qint64 rightSession = 0;
  qint64 leftSession = 0;
  qint64 rightResult = 0;
};

class SessionWalk : public ::testing::Test {
 protected:
  void SetUp() override {
    if (spanish()) {
      ASSERT_TRUE(m_translator.load(QStringLiteral(":/i18n/turmell_es.qm")));
      QCoreApplication::installTranslator(&m_translator);
      if (m_qt.load(QStringLiteral("qtbase_es"),
                    QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(&m_qt);
      QLocale::setDefault(QLocale(QLocale::Spanish, QLocale::Spain));  // as main.cpp does
    }
    m_path = m_dir.filePath(QStringLiteral("clinic.sqlite"));
  }
  void TearDown() override {
    m_controller.reset();
    m_window.reset();
    QCoreApplication::removeTranslator(&m_translator);
    QCoreApplication::removeTranslator(&m_qt);
    QLocale::setDefault(m_locale);
  }

  // Starts the application as main.cpp does (no --simulate: nothing is connected).
  void start() {
    m_controller.reset();
    m_window = std::make_unique<ui::MainWindow>();
    ui::AppSettings settings;
    settings.language = spanish() ? QStringLiteral("es") : QStringLiteral("en");
    m_controller = std::make_unique<SessionController>(*m_window, settings,
                                                       storage::DatabaseConfig::sqlite(m_path),
                                                       device::defaultDeviceProfile());
    QString message;
    ASSERT_TRUE(m_controller->openRecords(&message)) << message.toStdString();
    m_window->resize(1280, 800);
    m_window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
  }

  std::unique_ptr<storage::ClinicalRecords> records() {
    m_db = storage::Database::open(storage::DatabaseConfig::sqlite(m_path));
    EXPECT_TRUE(m_db);
    return std::make_unique<storage::ClinicalRecords>(*m_db);
  }

  void newSession(ui::Side side, const char* shot) {
    const auto answered = answerNextModal<ui::NewSessionDialog>([&](ui::NewSessionDialog& d) {
      // No side is chosen for the examiner: OK waits for one.
      EXPECT_EQ(d.side(), ui::Side::Unknown);
      child<QRadioButton>(d, side == ui::Side::Right ? "sideRight" : "sideLeft")->click();
      child<QLineEdit>(d, "examiner")->setText(QStringLiteral("Dr. Marta Puig"));
      if (shot) screenshot(d, QString::fromLatin1(shot));
      d.accept();
    });
    m_window->action(ui::MainWindow::Action::NewSession)->trigger();
    ASSERT_TRUE(*answered);
    ASSERT_TRUE(m_controller->workspace());
  }

  void trigger(ui::MainWindow::Action a) {
    QAction* action = m_window->action(a);
    ASSERT_TRUE(QTest::qWaitFor([action] { return action->isEnabled(); }, kTimeout_ms))
        << action->text().toStdString() << " stays disabled";
    action->trigger();
  }

  void calibrate() {
    ASSERT_NO_FATAL_FAILURE(trigger(ui::MainWindow::Action::Calibrate));
    auto* wizard = m_window->findChild<ui::CalibrationWizard*>();
    ASSERT_NE(wizard, nullptr);
    ASSERT_TRUE(QTest::qWaitForWindowExposed(wizard));
    next(*wizard);  // past the introduction
    for (int i = 0; i < device::kSensorCount; ++i) {
      ASSERT_EQ(wizard->currentId(), ui::CalibrationWizard::FirstWirePageId + i);
      QWidget& page = *wizard->currentPage();
      // Each gauge length in turn, as the page asks: Record once the reading is steady.
      auto* table = child<QTableWidget>(page, "pointsTable");
      const int points = static_cast<int>(
          ui::CalibrationWizard::defaultGaugeLengths(device::defaultDeviceProfile()).size());
      for (int k = 0; k < points; ++k) {
        click(child<QPushButton>(page, "recordPoint"));
        ASSERT_EQ(table->rowCount(), k + 1);
      }
      if (i == 0) screenshot(*wizard, QStringLiteral("03-calibration-wire"));
      next(*wizard);
    }
    ASSERT_EQ(wizard->currentId(), ui::CalibrationWizard::ImuPageId);
    click(child<QPushButton>(*wizard->currentPage(), "checkImu"));
    next(*wizard);
    ASSERT_EQ(wizard->currentId(), ui::CalibrationWizard::VerifyPageId);
    click(child<QPushButton>(*wizard->currentPage(), "verify"));
    screenshot(*wizard, QStringLiteral("04-calibration-verify"));
    next(*wizard);
    ASSERT_EQ(wizard->currentId(), ui::CalibrationWizard::SummaryPageId);
    child<QLineEdit>(*wizard->currentPage(), "examiner")->setText(QStringLiteral("Dr. Marta Puig"));
    click(wizard->button(QWizard::FinishButton));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !m_window->findChild<ui::CalibrationWizard*>(); },
                                kTimeout_ms));
  }

  void registerMalleoli(const char* shot) {
    ASSERT_NO_FATAL_FAILURE(trigger(ui::MainWindow::Action::Register));
    auto* wizard = m_window->findChild<ui::RegistrationWizard*>();
    ASSERT_NE(wizard, nullptr);
    ASSERT_TRUE(QTest::qWaitForWindowExposed(wizard));
    next(*wizard);
    ASSERT_EQ(wizard->currentId(), ui::RegistrationWizard::MmpPageId);
    click(child<QPushButton>(*wizard->currentPage(), "recordTip"));
    next(*wizard);
    ASSERT_EQ(wizard->currentId(), ui::RegistrationWizard::MlpPageId);
    click(child<QPushButton>(*wizard->currentPage(), "recordTip"));
    next(*wizard);
    ASSERT_EQ(wizard->currentId(), ui::RegistrationWizard::AttachmentPageId);
    click(child<QPushButton>(*wizard->currentPage(), "checkAttachment"));
    next(*wizard);
    ASSERT_EQ(wizard->currentId(), ui::RegistrationWizard::ResultPageId);
    if (shot) screenshot(*wizard, QString::fromLatin1(shot));
    click(wizard->button(QWizard::FinishButton));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !m_window->findChild<ui::RegistrationWizard*>(); },
                                kTimeout_ms));
    ASSERT_TRUE(m_controller->workspace()->registration);
  }

  // The guided capture, all five steps accepted as they are; `shot`: the screenshot of the
  // first flexion trial while it records (live angles) and of the finished plan.
  void capture(const QString& prefix) {
    ASSERT_NO_FATAL_FAILURE(trigger(ui::MainWindow::Action::Capture));
    ASSERT_EQ(m_window->currentView(), ui::MainWindow::View::Capture);
    ui::CaptureView* view = m_window->captureView();
    ASSERT_EQ(view->steps().size(), 5u);
    click(child<QPushButton>(*view, "beginCapture"));
    for (std::size_t step = 0; step < view->steps().size(); ++step) {
      const ui::CaptureView::Step& s = view->steps()[step];
      if (s.kind == ui::TrialKind::Flexion && s.repetition == 1 && !prefix.isEmpty()) {
        ASSERT_TRUE(QTest::qWaitFor(
            [&] {
              return view->steps()[step].state == ui::CaptureView::StepState::Recording &&
                     !view->liveAnglesText().isEmpty() &&
                     view->liveAnglesText().contains(QStringLiteral("θ1"));
            },
            kTimeout_ms))
            << view->liveAnglesText().toStdString();
        QTest::qWait(2500);  // some of the range reached
        screenshot(*m_window, prefix + QStringLiteral("capture-live-angles"));
      }
      ASSERT_TRUE(QTest::qWaitFor(
          [&] { return view->steps()[step].state == ui::CaptureView::StepState::Review; },
          kTimeout_ms))
          << "step " << step;
      click(child<QPushButton>(*view, "acceptTrial"));
      ASSERT_TRUE(QTest::qWaitFor(
          [&] { return view->steps()[step].state == ui::CaptureView::StepState::Accepted; },
          kTimeout_ms));
    }
    ASSERT_TRUE(view->finished());
    if (!prefix.isEmpty()) screenshot(*m_window, prefix + QStringLiteral("capture-done"));
  }

  qint64 analyse() {
    qint64 shown = 0;
    auto c = QObject::connect(m_controller.get(), &SessionController::resultShown, m_window.get(),
                              [&](qint64 id) { shown = id; });
    m_window->action(ui::MainWindow::Action::Analyse)->trigger();
    EXPECT_TRUE(QTest::qWaitFor([&] { return shown != 0; }, kTimeout_ms));
    QObject::disconnect(c);
    return shown;
  }

  QTemporaryDir m_dir;
  QString m_path;
  QTranslator m_translator;
  QTranslator m_qt;
  QLocale m_locale;  // the default before the test
  std::unique_ptr<storage::Database> m_db;
  std::unique_ptr<ui::MainWindow> m_window;
  std::unique_ptr<SessionController> m_controller;
};

TEST_F(SessionWalk, NewPatientToBothAnklesAnalysedReportedAndReopened) {
  Stored stored;
  ASSERT_NO_FATAL_FAILURE(start());
  EXPECT_FALSE(m_controller->workspace());
  EXPECT_EQ(m_window->linkStatus().kind, ui::LinkKind::Disconnected);  // nothing simulated
  screenshot(*m_window, QStringLiteral("01-start"));

  // New patient: the whole record in one form.
  const auto patientAnswered = answerNextModal<ui::PatientDialog>([&](ui::PatientDialog& d) {
    child<QLineEdit>(d, "identifier")->setText(QStringLiteral("H-2031"));
    child<QLineEdit>(d, "name")->setText(QStringLiteral("Ana Pérez Núñez"));
    child<QCheckBox>(d, "birthKnown")->setChecked(true);
    child<QDateEdit>(d, "birthDate")->setDate(QDate(1988, 4, 12));
    auto* sex = child<QComboBox>(d, "sex");
    sex->setCurrentIndex(sex->findData(static_cast<int>(storage::Sex::Female)));
    child<QSpinBox>(d, "height")->setValue(1680);
    child<QDoubleSpinBox>(d, "weight")->setValue(61.5);
    auto* involved = child<QComboBox>(d, "involvedSide");
    involved->setCurrentIndex(involved->findData(static_cast<int>(storage::Side::Right)));
    child<QPlainTextEdit>(d, "diagnosis")
        ->setPlainText(QStringLiteral("Lateral ankle sprain, grade II, 6 weeks ago"));
    screenshot(d, QStringLiteral("02-new-patient"));
    d.accept();
  });
  m_window->action(ui::MainWindow::Action::NewPatient)->trigger();
  ASSERT_TRUE(*patientAnswered);
  {
    auto r = records();
    const auto p = r->patientByIdentifier(QStringLiteral("H-2031"));
    ASSERT_TRUE(p);
    stored.patient = p->id;
    EXPECT_EQ(p->birthDate, QDate(1988, 4, 12));
    EXPECT_EQ(p->involvedSide, storage::Side::Right);
  }

  // New session of the right ankle.
  ASSERT_NO_FATAL_FAILURE(newSession(ui::Side::Right, "02b-new-session"));
  stored.rightSession = m_controller->workspace()->session.id;
  EXPECT_EQ(m_controller->workspace()->session.side, storage::Side::Right);

  // Connect: the simulated device only because it is chosen here.
  const auto connectAnswered = answerNextModal<QDialog>([&](QDialog& d) {
    EXPECT_EQ(d.objectName(), QStringLiteral("ConnectionDialog"));
    child<QRadioButton>(d, "simulatedChoice")->click();
    d.accept();
  });
  m_window->action(ui::MainWindow::Action::Connect)->trigger();
  ASSERT_TRUE(*connectAnswered);
  ASSERT_TRUE(
      QTest::qWaitFor([&] { return !m_controller->announcedSerial().isEmpty(); }, kTimeout_ms));
  EXPECT_TRUE(QTest::qWaitFor(
      [&] { return m_window->windowTitle().contains(QStringLiteral("SIMUL")); }, kTimeout_ms))
      << m_window->windowTitle().toStdString();
  m_window->showView(ui::MainWindow::View::Live);
  screenshot(*m_window, QStringLiteral("02c-live"));

  ASSERT_NO_FATAL_FAILURE(calibrate());
  {
    auto r = records();
    const auto device = r->ensureDevice(m_controller->announcedSerial());
    ASSERT_TRUE(device);
    EXPECT_TRUE(r->calibrationInUse(device.id));
  }
  ASSERT_NO_FATAL_FAILURE(registerMalleoli("05-registration"));
  ASSERT_NO_FATAL_FAILURE(capture(QStringLiteral("06-")));
  {
    // The samples the plan shows are the samples stored.
    auto r = records();
    const std::vector<storage::Trial> trials = r->trialsOfSession(stored.rightSession);
    ASSERT_EQ(trials.size(), 5u);
    for (const storage::Trial& t : trials) EXPECT_EQ(t.status, storage::TrialStatus::Complete);
    // The count the plan shows for each accepted trial is the count stored.
    std::vector<qint64> counts;
    for (const storage::TrialSummary& t : r->trialSummaries())
      if (t.trial.sessionId == stored.rightSession) counts.push_back(t.storedSamples);
    const auto& steps = m_window->captureView()->steps();
    ASSERT_EQ(counts.size(), steps.size());
    for (std::size_t i = 0; i < steps.size(); ++i) {
      EXPECT_GT(counts[i], 0);
      EXPECT_TRUE(steps[i].summary.startsWith(QString::number(counts[i]) + QLatin1Char(' ')))
          << "step " << i << ": the plan says '" << steps[i].summary.toStdString()
          << "', the database holds " << counts[i];
    }
  }

  stored.rightResult = analyse();
  ASSERT_GT(stored.rightResult, 0);
  m_window->showView(ui::MainWindow::View::Results);
  ASSERT_TRUE(m_window->resultsView()->result());
  EXPECT_EQ(m_window->resultsView()->result()->resultId, stored.rightResult);
  screenshot(*m_window, QStringLiteral("07-results"));

  // The report, exported as a PDF through the save dialog.
  m_window->action(ui::MainWindow::Action::Report)->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return m_window->reportView()->hasDocument(); }, kTimeout_ms));
  // The report in the user's language unless they choose another.
  EXPECT_EQ(m_window->reportView()->language(), spanish() ? QStringLiteral("es") : QString("en"));
  screenshot(*m_window, QStringLiteral("08-report"));
  const QString pdf = m_dir.filePath(QStringLiteral("right.pdf"));
  const auto exportAnswered = answerNextModal<QFileDialog>([&](QFileDialog& d) {
    d.selectFile(pdf);
    QMetaObject::invokeMethod(&d, "accept", Qt::QueuedConnection);
  });
  emit m_window->reportView()->exportRequested(QStringLiteral("pdf"),
                                               spanish() ? QStringLiteral("es") : QString("en"));
  ASSERT_TRUE(*exportAnswered);
  ASSERT_TRUE(QTest::qWaitFor([&] { return QFile::exists(pdf); }, kTimeout_ms));
  if (!QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty()) {
    QProcess p;
    p.start(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")});
    ASSERT_TRUE(p.waitForFinished(kTimeout_ms));
    const QString text = QString::fromUtf8(p.readAllStandardOutput());
    EXPECT_TRUE(text.contains(QStringLiteral("Ana Pérez Núñez"))) << text.left(600).toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("Dr. Marta Puig"))) << text.left(1500).toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("SIMUL")));
    EXPECT_TRUE(text.contains(m_controller->announcedSerial()));
  }

  // Close the application and start it again: the stored session opens with its result.
  ASSERT_NO_FATAL_FAILURE(start());
  // Nothing is connected yet: no claim about "this device"'s calibration.
  EXPECT_FALSE(m_window->context().calibrationFromOtherDevice);
  EXPECT_FALSE(m_window->notice()->text().contains(QStringLiteral("SIMULATED-1")))
      << m_window->notice()->text().toStdString();
  ui::PatientPanel* panel = m_window->patientPanel();
  panel->searchField()->setText(QStringLiteral("perez"));  // accents and case do not matter
  ASSERT_EQ(panel->visiblePatients(), 1);
  QTableView* patients = panel->patientsView();
  QTest::mouseClick(patients->viewport(), Qt::LeftButton, {},
                    patients->visualRect(patients->model()->index(0, 0)).center());
  QListView* sessions = panel->sessionsView();
  ASSERT_TRUE(QTest::qWaitFor([&] { return sessions->model()->rowCount() == 1; }, kTimeout_ms));
  qint64 reopened = 0;
  auto c = QObject::connect(m_controller.get(), &SessionController::resultShown, m_window.get(),
                            [&](qint64 id) { reopened = id; });
  QTest::mouseClick(sessions->viewport(), Qt::LeftButton, {},
                    sessions->visualRect(sessions->model()->index(0, 0)).center());
  ASSERT_TRUE(QTest::qWaitFor([&] { return reopened != 0; }, kTimeout_ms));
  QObject::disconnect(c);
  EXPECT_EQ(reopened, stored.rightResult);  // shown, not computed again
  ASSERT_TRUE(m_controller->workspace());
  EXPECT_EQ(m_controller->workspace()->session.id, stored.rightSession);
  EXPECT_EQ(m_window->resultsView()->result()->resultId, stored.rightResult);
  EXPECT_TRUE(m_window->action(ui::MainWindow::Action::Analyse)
                  ->text()
                  .contains(spanish() ? QStringLiteral("Volver") : QStringLiteral("Re-")))
      << m_window->action(ui::MainWindow::Action::Analyse)->text().toStdString();
  m_window->showView(ui::MainWindow::View::Results);
  screenshot(*m_window, QStringLiteral("09-reopened"));

  // The other side: a new session of the left ankle shows nothing of the right one.
  ASSERT_NO_FATAL_FAILURE(newSession(ui::Side::Left, nullptr));
  stored.leftSession = m_controller->workspace()->session.id;
  EXPECT_NE(stored.leftSession, stored.rightSession);
  EXPECT_EQ(m_controller->workspace()->session.side, storage::Side::Left);
  EXPECT_FALSE(m_window->resultsView()->result());
  EXPECT_EQ(m_window->captureView()->acceptedCount(), 0);
  EXPECT_FALSE(m_window->reportView()->hasDocument());
  EXPECT_TRUE(m_window->banner()->sideText().contains(spanish() ? QStringLiteral("IZQUIERD")
                                                                : QStringLiteral("LEFT")))
      << m_window->banner()->sideText().toStdString();
  screenshot(*m_window, QStringLiteral("10-left-session"));

  const auto reconnect = answerNextModal<QDialog>([&](QDialog& d) {
    child<QRadioButton>(d, "simulatedChoice")->click();
    d.accept();
  });
  m_window->action(ui::MainWindow::Action::Connect)->trigger();
  ASSERT_TRUE(*reconnect);
  ASSERT_TRUE(
      QTest::qWaitFor([&] { return !m_controller->announcedSerial().isEmpty(); }, kTimeout_ms));
  // The calibration stored before the restart is in use for this device again: no wizard.
  ASSERT_NO_FATAL_FAILURE(registerMalleoli(nullptr));
  ASSERT_NO_FATAL_FAILURE(capture(QString()));
  const qint64 leftResult = analyse();
  ASSERT_GT(leftResult, 0);
  EXPECT_NE(leftResult, stored.rightResult);
  m_window->showView(ui::MainWindow::View::Results);
  // Both ankles analysed: the left/right table is there, with the stored right result.
  QTableWidget* sides = m_window->resultsView()->comparisonTable();
  EXPECT_TRUE(sides->isVisibleTo(m_window->resultsView()));
  EXPECT_GT(sides->rowCount(), 0);
  // The clinical summary leads, with the symmetry index against the involved right ankle.
  EXPECT_EQ(m_window->resultsView()->clinicalTable()->rowCount(), 10);
  EXPECT_TRUE(m_window->resultsView()->symmetryText().contains(QStringLiteral("%")))
      << m_window->resultsView()->symmetryText().toStdString();
  screenshot(*m_window, QStringLiteral("11-left-results"));

  // The patient's progress: one visit of each ankle on the same day, left against right.
  ASSERT_NO_FATAL_FAILURE(trigger(ui::MainWindow::Action::ShowProgress));
  const ui::ProgressViewState& progress = m_window->progressView()->progress();
  EXPECT_EQ(progress.rightVisits, 1);
  EXPECT_EQ(progress.leftVisits, 1);
  EXPECT_TRUE(progress.changes.empty());  // one visit each: nothing to compare yet
  EXPECT_EQ(progress.symmetry.size(), 8u);
  screenshot(*m_window, QStringLiteral("12-progress"));

  auto r = records();
  EXPECT_EQ(r->resultsOfSession(stored.rightSession).size(), 1u);  // reopening stored nothing
  EXPECT_EQ(r->resultsOfSession(stored.leftSession).size(), 1u);
  const auto left = r->session(stored.leftSession);
  ASSERT_TRUE(left);
  EXPECT_TRUE(left->examinerId.has_value());
  EXPECT_TRUE(left->deviceId.has_value());
  EXPECT_TRUE(left->calibrationId.has_value());

  // The simulated device measured a left ankle for the left session: the mirror image of its
  // right one (with a little natural asymmetry), so the axes differ in the device frame and agree
  // once the left one is mirrored into the right-ankle convention.
  const storage::Result rightResult = r->resultsOfSession(stored.rightSession).back();
  const storage::Result leftStored = r->resultsOfSession(stored.leftSession).back();
  const double lineAngle_deg =
      std::acos(std::min(1.0, std::abs(rightResult.tc.direction.normalized().dot(
                                  leftStored.tc.direction.normalized())))) *
      180.0 / M_PI;
  EXPECT_GT(lineAngle_deg, 10.0) << "the left ankle was not mirrored";
  const analysis::ClinicalSummary rs =
      session::clinicalSummaryOf(rightResult, storage::Side::Right);
  const analysis::ClinicalSummary ls = session::clinicalSummaryOf(leftStored, storage::Side::Left);
  for (analysis::ClinicalQuantity q :
       {analysis::ClinicalQuantity::TcAboutX, analysis::ClinicalQuantity::TcAboutZ,
        analysis::ClinicalQuantity::StAboutY, analysis::ClinicalQuantity::StAboutZ}) {
    ASSERT_TRUE(rs[q].known() && ls[q].known()) << analysis::clinicalQuantityKey(q).toStdString();
    EXPECT_NEAR(ls[q].value_deg, rs[q].value_deg, 8.0)
        << analysis::clinicalQuantityKey(q).toStdString();
  }
}

}  // namespace
}  // namespace turmell::app
