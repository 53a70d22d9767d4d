// The Progress view of the window and controller built as main.cpp builds them: over a database
// with known stored visits (tests/session/KnownVisits.h, numbers in tests/data/README.md "Known
// visits") it shows every visit of each side with its interval, rings exactly the changes that
// are beyond measurement error, lists the changes and the left/right days with the numbers the
// documented arithmetic gives, and shows nothing of a patient once another is chosen; and
// turmell --demo --visits (SessionController::runDemoVisits) ends on it with the demo's visits.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QFileDialog>
#include <QLabel>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextDocument>
#include <QTimer>
#include <cmath>
#include <memory>

#include "AnswerModal.h"
#include "KnownVisits.h"
#include "SessionController.h"
#include "turmell/device/DeviceProfile.h"
#include "turmell/storage/AuditLog.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Database.h"
#include "turmell/storage/DatabaseConfig.h"
#include "turmell/ui/AppSettings.h"
#include "turmell/ui/MainWindow.h"
#include "turmell/ui/NoticeBar.h"
#include "turmell/ui/NumberFormat.h"
#include "turmell/ui/PatientPanel.h"
#include "turmell/ui/ProgressView.h"
#include "turmell/ui/ReportView.h"

namespace turmell::app {
namespace {

constexpr int kDemoTimeout_ms = 300000;  // four fits under the sanitizers on a shared machine

// The documented change interval (docs/clinical.md): 1.96·√(σ_a² + σ_b² + 2 σ_rep²), each
// visit's σ = its half-width / 1.96, σ_rep 2.8° for the ROM.
double changeCi95(double ciA, double ciB, double rep) {
  const double a = ciA / 1.96, b = ciB / 1.96;
  return 1.96 * std::sqrt(a * a + b * b + 2.0 * rep * rep);
}

QString text(const QTableWidget* t, int row, int column) {
  const QTableWidgetItem* i = t->item(row, column);
  return i ? i->text() : QString();
}

// The row of `table` whose first columns are `cells` (prefix match on each), or −1.
int findRow(const QTableWidget* table, const QStringList& cells) {
  for (int r = 0; r < table->rowCount(); ++r) {
    bool all = true;
    for (int c = 0; c < cells.size() && all; ++c)
      all = text(table, r, c).startsWith(cells[static_cast<int>(c)]);
    if (all) return r;
  }
  return -1;
}

using test::answerNextModal;

QString pdfText(const QString& pdf) {
  QProcess p;
  p.start(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")});
  if (!p.waitForFinished(60000)) return {};
  return QString::fromUtf8(p.readAllStandardOutput());
}

// As the view writes a visit's day: the locale's short format with a four-digit year.
QString shortDate(int month) {
  const QDate day = QDateTime(QDate(2026, month, 10), QTime(10, 0), Qt::UTC).toLocalTime().date();
  const QString text = ui::formatDate(day);
  EXPECT_TRUE(text.contains(QStringLiteral("2026"))) << text.toStdString();
  return text;
}

class ProgressViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedKingdom));
    ASSERT_TRUE(m_dir.isValid());
    m_path = m_dir.filePath(QStringLiteral("progress.sqlite"));
    {
      auto db = storage::Database::open(storage::DatabaseConfig::sqlite(m_path));
      ASSERT_TRUE(db);
      storage::ClinicalRecords records(*db);
      m_known = test::writeKnownVisits(records);
    }
    m_window = std::make_unique<ui::MainWindow>();
    m_controller = std::make_unique<SessionController>(*m_window, ui::AppSettings{},
                                                       storage::DatabaseConfig::sqlite(m_path),
                                                       device::defaultDeviceProfile());
    QString message;
    ASSERT_TRUE(m_controller->openRecords(&message)) << message.toStdString();
    m_window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
  }

  ui::ProgressView* view() const { return m_window->progressView(); }
  QTableWidget* changes() const {
    return view()->findChild<QTableWidget*>(QStringLiteral("progressChanges"));
  }
  QTableWidget* symmetry() const {
    return view()->findChild<QTableWidget*>(QStringLiteral("progressSymmetry"));
  }

  QTemporaryDir m_dir;
  QString m_path;
  test::KnownVisits m_known;
  std::unique_ptr<ui::MainWindow> m_window;
  std::unique_ptr<SessionController> m_controller;
};

TEST_F(ProgressViewTest, ShowsEveryVisitOfBothSidesWithTheChangesBeyondError) {
  ASSERT_TRUE(m_controller->openSession(m_known.left3));
  m_window->action(ui::MainWindow::Action::ShowProgress)->trigger();
  EXPECT_EQ(m_window->currentView(), ui::MainWindow::View::Progress);

  const ui::ProgressViewState& s = view()->progress();
  EXPECT_EQ(s.patientId, m_known.patientId);
  EXPECT_TRUE(s.error.isEmpty()) << s.error.toStdString();
  EXPECT_EQ(s.leftVisits, 3);
  EXPECT_EQ(s.rightVisits, 2);
  EXPECT_EQ(s.involved, ui::Side::Left);
  ASSERT_EQ(view()->charts().size(), 8u);

  // Dorsiflexion: the left visits 10, 14 (the February session's newest result), 23; right 20,
  // 21; every ROM value with its stored ±1.96°.
  const ui::ProgressChart* df = view()->charts()[0];
  ASSERT_EQ(df->series().key, QStringLiteral("dorsiflexion_deg"));
  ASSERT_EQ(df->series().left.size(), 3u);
  ASSERT_EQ(df->series().right.size(), 2u);
  const double leftDf[] = {10.0, 14.0, 23.0};
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_TRUE(df->series().left[i].value_deg);
    EXPECT_DOUBLE_EQ(*df->series().left[i].value_deg, leftDf[i]);
    EXPECT_NEAR(df->series().left[i].ci95_deg.value_or(0.0), 1.96, 1e-9);
  }
  EXPECT_EQ(df->series().left[1].sessionId, m_known.left2);
  EXPECT_DOUBLE_EQ(df->series().right[1].value_deg.value_or(0.0), 21.0);
  // The rings: 10 → 14 (Δ 4) is within the 8.2° interval, 14 → 23 (Δ 9) beyond it.
  const double ci = changeCi95(1.96, 1.96, 2.8);
  ASSERT_GT(9.0, ci);
  ASSERT_LT(4.0, ci);
  EXPECT_FALSE(df->series().left[0].beyondPrevious.has_value());
  EXPECT_EQ(df->series().left[1].beyondPrevious, std::optional<bool>(false));
  EXPECT_EQ(df->series().left[2].beyondPrevious, std::optional<bool>(true));
  EXPECT_EQ(df->series().right[1].beyondPrevious, std::optional<bool>(false));  // 20 → 21

  // Drawn where they are: later visits to the right, larger values higher, the intervals and
  // the normal value (20°) inside the axis.
  const auto p0 = df->pointOf(ui::Side::Left, 0), p1 = df->pointOf(ui::Side::Left, 1),
             p2 = df->pointOf(ui::Side::Left, 2);
  ASSERT_TRUE(p0 && p1 && p2);
  EXPECT_LT(p0->x(), p1->x());
  EXPECT_LT(p1->x(), p2->x());
  EXPECT_GT(p0->y(), p1->y());
  EXPECT_GT(p1->y(), p2->y());
  EXPECT_LE(df->yMin(), 10.0 - 1.96);
  EXPECT_GE(df->yMax(), 23.0 + 1.96);
  ASSERT_TRUE(df->series().reference_deg);
  EXPECT_GE(*df->series().reference_deg, df->yMin());
  EXPECT_LE(*df->series().reference_deg, df->yMax());
  // Right and left visits of the same day sit side by side, not on top of each other.
  const auto r0 = df->pointOf(ui::Side::Right, 0);
  ASSERT_TRUE(r0);
  EXPECT_NE(r0->x(), p0->x());

  // The changes of the involved (left) side, with their intervals and verdicts.
  ASSERT_EQ(view()->chosenSide(), ui::Side::Left);
  QTableWidget* t = changes();
  ASSERT_TRUE(t);
  const QString jan = shortDate(1), feb = shortDate(2), mar = shortDate(3);
  const int d12 = findRow(t, {QStringLiteral("Dorsiflexion"), jan, feb});
  const int d23 = findRow(t, {QStringLiteral("Dorsiflexion"), feb, mar});
  const int d13 =
      findRow(t, {QStringLiteral("Dorsiflexion"), QStringLiteral("%1 (first)").arg(jan), mar});
  ASSERT_GE(d12, 0);
  ASSERT_GE(d23, 0);
  ASSERT_GE(d13, 0);
  EXPECT_EQ(text(t, d12, 3), QStringLiteral("+4.0"));
  EXPECT_EQ(text(t, d12, 4), QString::number(ci, 'f', 1));
  EXPECT_EQ(text(t, d12, 5), QStringLiteral("no"));
  EXPECT_EQ(text(t, d23, 3), QStringLiteral("+9.0"));
  EXPECT_EQ(text(t, d23, 5), QStringLiteral("yes"));
  EXPECT_EQ(text(t, d13, 3), QStringLiteral("+13.0"));
  EXPECT_EQ(text(t, d13, 5), QStringLiteral("yes"));
  // The February result has no direction covariance: its angles have no interval, and a
  // change to or from it is not judged.
  const int tc12 = findRow(t, {QStringLiteral("TC axis to the shank axis"), jan, feb});
  ASSERT_GE(tc12, 0);
  EXPECT_EQ(text(t, tc12, 5), QStringLiteral("not known (no interval)"));
  const auto* note = view()->findChild<QLabel*>(QStringLiteral("progressRepeatability"));
  ASSERT_TRUE(note);
  EXPECT_TRUE(note->text().contains(QStringLiteral("2.8°")));
  EXPECT_TRUE(note->text().contains(QStringLiteral("test-retest")));

  // The right side's changes on choosing it: only January → March.
  view()->setChosenSide(ui::Side::Right);
  const int r13 = findRow(t, {QStringLiteral("Dorsiflexion"), jan, mar});
  ASSERT_GE(r13, 0);
  EXPECT_EQ(text(t, r13, 3), QStringLiteral("+1.0"));
  EXPECT_EQ(text(t, r13, 5), QStringLiteral("no"));
  EXPECT_EQ(findRow(t, {QStringLiteral("Dorsiflexion"), feb}), -1);

  // Left against right on the two days both were measured, eight quantities each.
  QTableWidget* sym = symmetry();
  ASSERT_TRUE(sym);
  const QString janDay = ui::formatDate(QDate(2026, 1, 10));
  EXPECT_EQ(sym->rowCount(), 16);
  const int j = findRow(sym, {janDay, QStringLiteral("Dorsiflexion")});
  ASSERT_GE(j, 0);
  EXPECT_EQ(text(sym, j, 2), QStringLiteral("10.0"));
  EXPECT_EQ(text(sym, j, 3), QStringLiteral("20.0"));
  EXPECT_EQ(text(sym, j, 4), QStringLiteral("-10.0 ± %1").arg(std::sqrt(2.0) * 1.96, 0, 'f', 1));
  // LSI 10 / 20 × 100 = 50 % ± 50·√((1.96/10)² + (1.96/20)²) = 11 %.
  const double lsiCi = 50.0 * std::hypot(1.96 / 10.0, 1.96 / 20.0);
  EXPECT_EQ(text(sym, j, 5), QStringLiteral("50 ± %1").arg(std::lround(lsiCi)));
}

TEST_F(ProgressViewTest, AnotherPatientLeavesNothingOfTheFirstOnScreen) {
  ASSERT_TRUE(m_controller->openSession(m_known.left3));
  ASSERT_EQ(view()->progress().leftVisits, 3);
  QTableView* patients = m_window->patientPanel()->patientsView();
  int row = -1;
  for (int r = 0; r < patients->model()->rowCount(); ++r)
    for (int c = 0; c < patients->model()->columnCount(); ++c)
      if (patients->model()->index(r, c).data().toString() == QLatin1String("KV-2")) row = r;
  ASSERT_GE(row, 0);
  patients->selectionModel()->setCurrentIndex(
      patients->model()->index(row, 0),
      QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return view()->progress().patientId == m_known.emptyPatientId; }, 5000));
  const ui::ProgressViewState& s = view()->progress();
  EXPECT_EQ(s.leftVisits + s.rightVisits, 0);
  EXPECT_TRUE(s.changes.empty());
  EXPECT_TRUE(s.symmetry.empty());
  for (const ui::ProgressChart* c : view()->charts()) {
    EXPECT_TRUE(c->series().left.empty());
    EXPECT_TRUE(c->series().right.empty());
  }
  EXPECT_EQ(changes()->rowCount(), 0);
  EXPECT_EQ(symmetry()->rowCount(), 0);
  const auto* summary = view()->findChild<QLabel*>(QStringLiteral("progressSummary"));
  ASSERT_TRUE(summary);
  EXPECT_TRUE(summary->text().contains(QStringLiteral("No analysed session")));
  EXPECT_FALSE(view()->findChild<QWidget*>(QStringLiteral("exportProgressReport"))->isEnabled());
}

// The progress report of a side, from the Progress view's button (through the save dialog) and
// from the Report view's "Report of: progress": every visit of that side, audited.
TEST_F(ProgressViewTest, ThePrintedProgressReportHoldsEveryVisitOfTheSide) {
  ASSERT_TRUE(m_controller->openSession(m_known.left3));
  const QString pdf = m_dir.filePath(QStringLiteral("left-progress.pdf"));
  QString suggested;
  const auto answered = answerNextModal<QFileDialog>([&](QFileDialog& d) {
    suggested = d.selectedFiles().value(0);
    d.selectFile(pdf);
    QMetaObject::invokeMethod(&d, "accept", Qt::QueuedConnection);
  });
  ASSERT_EQ(view()->chosenSide(), ui::Side::Left);
  emit view()->progressReportRequested(ui::Side::Left);
  ASSERT_TRUE(*answered);
  EXPECT_TRUE(suggested.endsWith(QStringLiteral("KV-1-left-progress.pdf")))
      << suggested.toStdString();
  ASSERT_TRUE(QFile::exists(pdf)) << m_window->notice()->text().toStdString();
  {
    auto db = storage::Database::open(storage::DatabaseConfig::sqlite(m_path));
    ASSERT_TRUE(db);
    bool audited = false;
    for (const storage::AuditEntry& e : storage::auditEntries(*db, QStringLiteral("patients")))
      audited = audited || (e.rowId == m_known.patientId &&
                            e.newValues.contains(QStringLiteral("progress report exported")));
    EXPECT_TRUE(audited);
  }
  if (!QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty()) {
    const QString t = pdfText(pdf);
    EXPECT_TRUE(t.contains(QStringLiteral("Known Visits"))) << t.left(800).toStdString();
    for (const char* df : {"10.0", "14.0", "23.0"})
      EXPECT_TRUE(t.contains(QString::fromLatin1(df))) << df;
  }

  // The Report view: the progress of the open session's side, previewed; no CSV for it.
  ui::ReportView* report = m_window->reportView();
  report->setContents(QStringLiteral("progress"));
  ASSERT_EQ(report->contents(), QStringLiteral("progress"));
  ASSERT_TRUE(QTest::qWaitFor(
      [&] {
        return report->hasDocument() &&
               report->previewText().contains(QStringLiteral("Progress report"));
      },
      60000))
      << report->previewText().left(400).toStdString() << "\n"
      << m_window->notice()->text().toStdString();
  for (const char* df : {"10.0", "14.0", "23.0"})
    EXPECT_TRUE(report->previewText().contains(QString::fromLatin1(df))) << df;
  auto* csv = report->findChild<QWidget*>(QStringLiteral("exportCsv"));
  ASSERT_TRUE(csv);
  EXPECT_FALSE(csv->isEnabled());
  const QString progressTitle = report->previewTitle();
  EXPECT_TRUE(progressTitle.contains(QStringLiteral("Progress"))) << progressTitle.toStdString();
  // Back to the session's report, and its CSV.
  report->setContents(QStringLiteral("session"));
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return report->hasDocument() && report->previewTitle() != progressTitle; }, 60000));
  EXPECT_TRUE(report->previewTitle().contains(QStringLiteral("Ankle axis report")))
      << report->previewTitle().toStdString();
  EXPECT_TRUE(csv->isEnabled());
}

// The repeatability is the settings' (Settings dialog): without one, the 4° change from January
// to February is beyond the visits' own 2.8° interval.
TEST_F(ProgressViewTest, TheRepeatabilityComesFromTheSettings) {
  ui::AppSettings settings;
  settings.romRepeatability_deg = 0.0;
  m_controller.reset();
  m_controller = std::make_unique<SessionController>(
      *m_window, settings, storage::DatabaseConfig::sqlite(m_path), device::defaultDeviceProfile());
  QString message;
  ASSERT_TRUE(m_controller->openRecords(&message)) << message.toStdString();
  ASSERT_TRUE(m_controller->openSession(m_known.left3));
  const ui::ProgressSeries& df = view()->charts()[0]->series();
  ASSERT_EQ(df.left.size(), 3u);
  EXPECT_EQ(df.left[1].beyondPrevious, std::optional<bool>(true));
  const int d12 = findRow(changes(), {QStringLiteral("Dorsiflexion"), shortDate(1), shortDate(2)});
  ASSERT_GE(d12, 0);
  EXPECT_EQ(text(changes(), d12, 4), QString::number(changeCi95(1.96, 1.96, 0.0), 'f', 1));
  EXPECT_EQ(text(changes(), d12, 5), QStringLiteral("yes"));
  const auto* note = view()->findChild<QLabel*>(QStringLiteral("progressRepeatability"));
  EXPECT_TRUE(note->text().contains(QStringLiteral("no between-visit repeatability")))
      << note->text().toStdString();
}

// turmell --demo --visits N: a demo patient measured over visits of both ankles, ending on the
// Progress view with the involved side's newest session open.
TEST(DemoVisits, EndOnTheProgressViewWithTheDemosVisits) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  ui::MainWindow window;
  SessionController controller(
      window, ui::AppSettings{},
      storage::DatabaseConfig::sqlite(dir.filePath(QStringLiteral("demo.sqlite"))),
      device::defaultDeviceProfile());
  QString message;
  ASSERT_TRUE(controller.openRecords(&message)) << message.toStdString();
  window.show();
  QSignalSpy finished(&controller, &SessionController::demoFinished);
  controller.runDemoVisits(2);
  ASSERT_TRUE(finished.wait(kDemoTimeout_ms) || !finished.isEmpty());
  ASSERT_EQ(finished.size(), 1);
  EXPECT_TRUE(finished.at(0).at(0).toBool()) << window.notice()->text().toStdString();
  EXPECT_EQ(window.currentView(), ui::MainWindow::View::Progress);
  const ui::ProgressViewState& s = window.progressView()->progress();
  EXPECT_EQ(s.rightVisits, 2);
  EXPECT_EQ(s.leftVisits, 2);
  EXPECT_EQ(s.involved, ui::Side::Left);
  ASSERT_TRUE(controller.workspace());
  EXPECT_EQ(controller.workspace()->session.side, storage::Side::Left);
  // The involved side catches up: its dorsiflexion grows from the first visit to the second.
  const ui::ProgressSeries& df = window.progressView()->charts()[0]->series();
  ASSERT_EQ(df.left.size(), 2u);
  ASSERT_TRUE(df.left[0].value_deg && df.left[1].value_deg);
  EXPECT_GT(*df.left[1].value_deg, *df.left[0].value_deg + 3.0);
  EXPECT_EQ(s.symmetry.size(), 16u);  // two days, eight quantities
  // Every ROM value has its interval (the first left visit's plantarflexion once had none: the
  // final solve's extreme sample was not the one its covariance had been asked for).
  for (std::size_t q = 0; q < 4; ++q) {
    const ui::ProgressSeries& series = window.progressView()->charts()[q]->series();
    for (const auto* points : {&series.left, &series.right})
      for (const ui::ProgressPoint& p : *points)
        EXPECT_TRUE(p.ci95_deg.has_value())
            << series.key.toStdString() << " session " << p.sessionId;
  }
}

}  // namespace
}  // namespace turmell::app
