// What is on screen belongs to the session shown: the window and its controller built as main.cpp
// builds them (Turmell::gui_app) over a database holding a right and a left session of one
// patient (each a whole simulated session through the real data path) and an empty left session.
// Switching right → left → empty → right leaves no view (results tables, chart, geodesic, PM
// surface, history, left/right table, capture plan, report preview, banner, the 3D view's
// markers and axes) with the other session's data. Models and view state, not pixels.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <memory>

#include "SessionController.h"
#include "turmell/device/DeviceProfile.h"
#include "turmell/session/DemoSession.h"
#include "turmell/session/SessionWorkspace.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Database.h"
#include "turmell/storage/DatabaseConfig.h"
#include "turmell/ui/AppSettings.h"
#include "turmell/ui/CaptureView.h"
#include "turmell/ui/LiveView.h"
#include "turmell/ui/MainWindow.h"
#include "turmell/ui/ManifoldChart.h"
#include "turmell/ui/ManifoldSurfaceView.h"
#include "turmell/ui/NoticeBar.h"
#include "turmell/ui/PatientPanel.h"
#include "turmell/ui/PlatformView.h"
#include "turmell/ui/ReportView.h"
#include "turmell/ui/ResultsView.h"
#include "turmell/ui/StatusBanner.h"

namespace turmell::app {
namespace {

constexpr int kTimeout_ms = 120000;  // shared 2-core machine, sanitizers

struct StoredSession {
  qint64 id = 0;
  storage::Result result;
  storage::Registration registration;
};

class SessionSwitchTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    s_dir = new QTemporaryDir();
    s_path = s_dir->filePath(QStringLiteral("switch.sqlite"));
    auto db = storage::Database::open(storage::DatabaseConfig::sqlite(s_path));
    ASSERT_TRUE(db);
    storage::ClinicalRecords records(*db);
    for (const auto& [side, seed] :
         {std::pair{storage::Side::Right, 3u}, std::pair{storage::Side::Left, 4u}}) {
      session::DemoOptions o;
      o.patientName = QStringLiteral("Ana Pérez");
      o.side = side;
      o.seed = seed;
      const session::DemoOutcome out = session::runDemoSession(records, o);
      ASSERT_TRUE(out.ok()) << out.error.toStdString();
      StoredSession s;
      s.id = out.sessionId;
      s.result = *records.result(out.resultId);
      s.registration = records.registrationsOfSession(out.sessionId).back();
      (side == storage::Side::Right ? s_right : s_left) = s;
      s_patient = out.patientId;
    }
    storage::Session empty;
    empty.patientId = s_patient;
    empty.side = storage::Side::Left;
    empty.startedAt = QDateTime::currentDateTimeUtc();
    const storage::WriteResult w = records.addSession(empty);
    ASSERT_TRUE(w) << w.error.toStdString();
    s_empty = w.id;
  }
  static void TearDownTestSuite() { delete s_dir; }

  void SetUp() override {
    ASSERT_TRUE(s_dir && s_right.id && s_left.id && s_empty);
    m_window = std::make_unique<ui::MainWindow>();
    m_controller = std::make_unique<SessionController>(*m_window, ui::AppSettings{},
                                                       storage::DatabaseConfig::sqlite(s_path),
                                                       device::defaultDeviceProfile());
    QString message;
    ASSERT_TRUE(m_controller->openRecords(&message)) << message.toStdString();
    m_window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
  }

  // Opens `id` and waits until its stored result (if any) is shown whole.
  void open(qint64 id, std::optional<qint64> resultId) {
    qint64 shown = 0;
    auto c = QObject::connect(m_controller.get(), &SessionController::resultShown, m_window.get(),
                              [&](qint64 r) { shown = r; });
    ASSERT_TRUE(m_controller->openSession(id)) << m_window->notice()->text().toStdString();
    if (resultId) {
      ASSERT_TRUE(QTest::qWaitFor([&] { return shown == *resultId; }, kTimeout_ms));
      ASSERT_TRUE(
          QTest::qWaitFor([&] { return m_window->reportView()->hasDocument(); }, kTimeout_ms));
    }
    QObject::disconnect(c);
    // The 3D view's state arrives from the link thread.
    QTest::qWait(200);
  }

  // Every view shows `s` and nothing of any other session.
  void expectShows(const StoredSession& s, ui::Side side) {
    const auto w = m_controller->workspace();
    ASSERT_TRUE(w);
    EXPECT_EQ(w->session.id, s.id);
    EXPECT_EQ(m_window->context().side, side);
    EXPECT_EQ(m_window->banner()->sideText(), ui::StatusBanner::sideName(side));

    ui::ResultsView* results = m_window->resultsView();
    ASSERT_TRUE(results->result().has_value());
    EXPECT_EQ(results->result()->resultId, s.result.id);
    EXPECT_EQ(results->result()->tc.direction, s.result.tc.direction);
    EXPECT_EQ(results->result()->st.sagittalPoint_mm, s.result.st.point_mm);
    EXPECT_EQ(results->result()->rom.dorsiflexion_deg, *s.result.dorsiflexion_deg);
    EXPECT_FALSE(results->provenanceText().isEmpty());
    EXPECT_TRUE(results->provenanceText().contains(s.result.softwareVersion));
    ASSERT_EQ(results->historyList()->count(), 1);
    EXPECT_EQ(results->historyList()->itemData(0).toLongLong(), s.result.id);
    // The other ankle's result is the comparison, never the shown one.
    EXPECT_TRUE(results->showsOtherSide());
    EXPECT_GT(results->chart()->data().romOutline_deg.size(), 0);
    EXPECT_GE(results->chart()->data().trajectories.size(), 2u);  // flexion and inversion
    EXPECT_TRUE(results->chart()->picks().isEmpty());
    EXPECT_FALSE(results->chart()->geodesicLength_mm().has_value());
    EXPECT_GT(results->surface()->triangleCount(), 0);
    EXPECT_EQ(m_window->action(ui::MainWindow::Action::Analyse)->text(),
              QStringLiteral("Re-&analyse"));

    const ui::CaptureView* capture = m_window->captureView();
    EXPECT_EQ(capture->steps().size(), 5u);
    EXPECT_EQ(capture->acceptedCount(), 5);
    EXPECT_EQ(capture->currentStep(), -1);

    const QString report = m_window->reportView()->previewText();
    EXPECT_TRUE(report.contains(side == ui::Side::Left ? QStringLiteral("left ankle")
                                                       : QStringLiteral("right ankle")))
        << report.left(600).toStdString();
    EXPECT_TRUE(report.contains(QStringLiteral("%1, ").arg(s.id)))
        << report.left(600).toStdString();

    const ui::PlatformViewState& view = m_window->liveView()->platformView()->state();
    ASSERT_TRUE(view.mmp_base_mm && view.tcAxis);
    EXPECT_EQ(*view.mmp_base_mm, s.registration.mmp_mm);
    EXPECT_EQ(view.tcAxis->direction, s.result.tc.direction.normalized());
  }

  void expectShowsNothingOfAnotherSession() {
    const auto w = m_controller->workspace();
    ASSERT_TRUE(w);
    EXPECT_EQ(w->session.id, s_empty);
    EXPECT_EQ(m_window->context().side, ui::Side::Left);
    EXPECT_EQ(m_window->captureView()->steps().size(), 5u);
    expectNoResultOnScreen();
  }

  void expectNoResultOnScreen() {
    ui::ResultsView* results = m_window->resultsView();
    EXPECT_FALSE(results->hasResult());
    EXPECT_TRUE(results->provenanceText().isEmpty());
    EXPECT_EQ(results->historyList()->count(), 0);
    EXPECT_FALSE(results->showsOtherSide());
    EXPECT_EQ(results->axesTable()->rowCount(), 0);
    EXPECT_EQ(results->romTable()->rowCount(), 0);
    EXPECT_TRUE(results->chart()->data().romOutline_deg.isEmpty());
    EXPECT_TRUE(results->chart()->data().trajectories.empty());
    EXPECT_FALSE(results->chart()->geodesicLength_mm().has_value());
    EXPECT_EQ(results->surface()->triangleCount(), 0);
    EXPECT_EQ(results->surface()->trajectorySegmentCount(), 0);
    EXPECT_EQ(m_window->action(ui::MainWindow::Action::Analyse)->text(),
              QStringLiteral("&Analyse"));
    EXPECT_EQ(m_window->captureView()->acceptedCount(), 0);
    EXPECT_FALSE(m_window->reportView()->hasDocument());
    const ui::PlatformViewState& view = m_window->liveView()->platformView()->state();
    EXPECT_FALSE(view.mmp_base_mm.has_value());
    EXPECT_FALSE(view.mlp_base_mm.has_value());
    EXPECT_FALSE(view.tcAxis.has_value());
    EXPECT_FALSE(view.stAxis.has_value());
  }

  static QTemporaryDir* s_dir;
  static QString s_path;
  static qint64 s_patient;
  static StoredSession s_right;
  static StoredSession s_left;
  static qint64 s_empty;
  std::unique_ptr<ui::MainWindow> m_window;
  std::unique_ptr<SessionController> m_controller;
};

QTemporaryDir* SessionSwitchTest::s_dir = nullptr;
QString SessionSwitchTest::s_path;
qint64 SessionSwitchTest::s_patient = 0;
StoredSession SessionSwitchTest::s_right;
StoredSession SessionSwitchTest::s_left;
qint64 SessionSwitchTest::s_empty = 0;

TEST_F(SessionSwitchTest, RightThenLeftThenEmptyThenRightShowsOnlyTheSessionOnScreen) {
  open(s_right.id, s_right.result.id);
  expectShows(s_right, ui::Side::Right);
  // A geodesic picked on the right session's chart.
  m_window->resultsView()->chart()->pick(QPointF(5, 0));
  m_window->resultsView()->chart()->pick(QPointF(-5, 3));

  open(s_left.id, s_left.result.id);
  expectShows(s_left, ui::Side::Left);

  open(s_empty, std::nullopt);
  QTest::qWait(1000);  // whatever was on its way for the left session arrives now, or never
  expectShowsNothingOfAnotherSession();

  open(s_right.id, s_right.result.id);
  expectShows(s_right, ui::Side::Right);
}

TEST_F(SessionSwitchTest, WorkStartedForASessionIsDroppedWhenAnotherIsOpened) {
  // The right session's stored result, chart, surface and report preview are being prepared on
  // workers when the empty session is opened: none of it may land in the empty one's views.
  ASSERT_TRUE(m_controller->openSession(s_right.id));
  open(s_empty, std::nullopt);
  QTest::qWait(5000);
  expectShowsNothingOfAnotherSession();
}

TEST_F(SessionSwitchTest, ChoosingThePatientAgainLeavesNoSessionOnScreen) {
  open(s_right.id, s_right.result.id);
  const QModelIndex patientRow = m_window->patientPanel()->patientsView()->model()->index(0, 0);
  ASSERT_TRUE(patientRow.isValid());
  emit m_window->patientPanel()->patientSelected(patientRow);
  QTest::qWait(1000);
  EXPECT_FALSE(m_controller->workspace());
  EXPECT_EQ(m_window->context().side, ui::Side::Unknown);
  EXPECT_FALSE(m_window->context().patientName.isEmpty());
  EXPECT_FALSE(m_window->action(ui::MainWindow::Action::Capture)->isEnabled());
  expectNoResultOnScreen();
}

TEST_F(SessionSwitchTest, OpeningAStoredSessionShowsItsResultAtOnceAndStoresNothing) {
  open(s_left.id, s_left.result.id);
  expectShows(s_left, ui::Side::Left);
  auto db = storage::Database::open(storage::DatabaseConfig::sqlite(s_path));
  ASSERT_TRUE(db);
  storage::ClinicalRecords records(*db);
  EXPECT_EQ(records.resultsOfSession(s_left.id).size(), 1u);  // shown, not analysed again
}

TEST_F(SessionSwitchTest, AnalysingASessionWithoutAcceptedTrialsSaysSoAndStoresNothing) {
  // The worker reads the session on its own connection, finds no accepted poses and says so:
  // the notice comes back to the GUI thread, nothing is fitted, nothing stored.
  open(s_empty, std::nullopt);
  m_window->action(ui::MainWindow::Action::Analyse)->trigger();
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return m_window->notice()->text().contains(QStringLiteral("No accepted trials")); },
      kTimeout_ms))
      << m_window->notice()->text().toStdString();
  QTest::qWait(200);
  expectShowsNothingOfAnotherSession();
  auto db = storage::Database::open(storage::DatabaseConfig::sqlite(s_path));
  ASSERT_TRUE(db);
  storage::ClinicalRecords records(*db);
  EXPECT_TRUE(records.resultsOfSession(s_empty).empty());
}

}  // namespace
}  // namespace turmell::app
