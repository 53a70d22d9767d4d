#include <gtest/gtest.h>

#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QLocale>
#include <QMouseEvent>
#include <QRegularExpression>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>
#include <QToolButton>
#include <QValueAxis>
#include <cmath>
#include <cstdlib>
#include <ctime>

#include "turmell/ui/MainWindow.h"
#include "turmell/ui/ManifoldChart.h"
#include "turmell/ui/NumberFormat.h"
#include "turmell/ui/ResultsView.h"

namespace turmell::ui {
namespace {

AnalysisResult result(double dorsiflexion, bool stIdentifiable) {
  AnalysisResult r;
  r.method = QStringLiteral("poe");
  r.tc.direction = Eigen::Vector3d(0.1, 0.99, 0.1).normalized();
  r.tc.sagittalPoint_mm = Eigen::Vector3d(1.5, 0.0, -50.2);
  r.st.identifiable = stIdentifiable;
  r.rom.dorsiflexion_deg = dorsiflexion;
  r.rom.plantarflexion_deg = 30.0;
  r.rom.inversion_deg = 15.0;
  r.rom.eversion_deg = 10.0;
  return r;
}

TEST(ResultsView, ShowsBothAxesAndTheRom) {
  ResultsView view;
  EXPECT_FALSE(view.hasResult());
  AnalysisResult r = result(20.0, true);
  r.tc.plucker << r.tc.direction, Eigen::Vector3d(12.34, -4.5, 0.06);
  view.setResult(r);
  ASSERT_EQ(view.axesTable()->columnCount(), 2);  // TC, ST
  EXPECT_TRUE(view.axesTable()->item(1, 0)->text().contains(QStringLiteral("-50.2")));
  // The Plücker moment, mm to 0.1 (ω is the direction row).
  EXPECT_EQ(view.axesTable()->item(5, 0)->text(), QStringLiteral("(12.3, -4.5, 0.1)"));
  ASSERT_EQ(view.romTable()->rowCount(), 4);
  EXPECT_EQ(view.romTable()->item(0, 1)->text(), QStringLiteral("20.0"));
}

TEST(ResultsView, MarksAnUnidentifiableAxis) {
  ResultsView view;
  view.setResult(result(20.0, false));
  EXPECT_EQ(view.axesTable()->item(4, 0)->text(), QStringLiteral("yes"));
  EXPECT_TRUE(view.axesTable()->item(4, 1)->text().startsWith(QStringLiteral("NO")));
}

TEST(ResultsView, ComparesLeftAndRightOnlyWhenBothExist) {
  ResultsView view;
  view.setResult(result(20.0, true));
  view.setOtherSide(Side::Left, std::nullopt);
  EXPECT_EQ(view.comparisonTable()->rowCount(), 0);
  view.setOtherSide(Side::Left, result(14.0, true));
  ASSERT_GT(view.comparisonTable()->rowCount(), 0);
  EXPECT_EQ(view.comparisonTable()->item(0, 1)->text(), QStringLiteral("20.0"));  // left
  EXPECT_EQ(view.comparisonTable()->item(0, 2)->text(), QStringLiteral("14.0"));  // right
  EXPECT_EQ(view.comparisonTable()->item(0, 3)->text(), QStringLiteral("-6.0"));
}

TEST(ResultsView, AddsTheOtherMethodsAxesOnDemand) {
  ResultsView view;
  QSignalSpy spy(&view, &ResultsView::compareMethodRequested);
  view.setResult(result(20.0, true));
  AnalysisResult circles = result(20.0, true);
  circles.method = QStringLiteral("circles");
  EXPECT_FALSE(view.methodComparisonTable()->isVisibleTo(&view));
  view.setComparisonMethodResult(circles);
  EXPECT_EQ(view.axesTable()->columnCount(), 2);  // the shown result's TC and ST
  EXPECT_TRUE(view.methodComparisonTable()->isVisibleTo(&view));
}

// The row of the method comparison whose first cell is `name`; -1 if none.
int rowNamed(const QTableWidget& t, const QString& name) {
  for (int r = 0; r < t.rowCount(); ++r)
    if (t.item(r, 0) && t.item(r, 0)->text() == name) return r;
  return -1;
}

TEST(ResultsView, TheMethodComparisonHasADifferenceColumn) {
  ResultsView view;
  AnalysisResult poe = result(20.0, true);
  poe.tc.direction = Eigen::Vector3d(0.0, 1.0, 0.0);
  poe.tc.sagittalPoint_mm = Eigen::Vector3d(10.0, 0.0, -50.0);
  poe.rms_mm = 0.42;
  AnalysisResult circles = poe;
  circles.method = QStringLiteral("circles");
  // 3° off, and pointing the other way (an axis is a line: the angle is still 3°).
  circles.tc.direction =
      -Eigen::Vector3d(0.0, std::cos(3.0 * M_PI / 180.0), std::sin(3.0 * M_PI / 180.0));
  circles.tc.sagittalPoint_mm = Eigen::Vector3d(13.0, 0.0, -46.0);  // 5 mm away
  circles.rom.dorsiflexion_deg = 18.5;
  circles.rms_mm = 0.55;
  view.setResult(poe);
  view.setComparisonMethodResult(circles);
  const QTableWidget& t = *view.methodComparisonTable();
  ASSERT_EQ(t.columnCount(), 4);
  EXPECT_EQ(t.horizontalHeaderItem(1)->text(), QStringLiteral("two-axis PoE fit"));
  EXPECT_EQ(t.horizontalHeaderItem(2)->text(), QStringLiteral("circle method"));
  EXPECT_EQ(t.horizontalHeaderItem(3)->text(), QStringLiteral("Difference"));
  const int direction = rowNamed(t, QStringLiteral("TC direction"));
  ASSERT_GE(direction, 0);
  EXPECT_EQ(t.item(direction, 3)->text(), QStringLiteral("3.0°"));
  const int point = rowNamed(t, QStringLiteral("TC point (mm)"));
  ASSERT_GE(point, 0);
  EXPECT_EQ(t.item(point, 3)->text(), QStringLiteral("5.0 mm"));
  const int dorsiflexion = rowNamed(t, QStringLiteral("Dorsiflexion (°)"));
  ASSERT_GE(dorsiflexion, 0);
  EXPECT_EQ(t.item(dorsiflexion, 1)->text(), QStringLiteral("20.0"));
  EXPECT_EQ(t.item(dorsiflexion, 2)->text(), QStringLiteral("18.5"));
  EXPECT_EQ(t.item(dorsiflexion, 3)->text(), QStringLiteral("-1.5"));
  // Equal values differ by 0.0, not -0.0.
  const int eversion = rowNamed(t, QStringLiteral("Eversion (°)"));
  ASSERT_GE(eversion, 0);
  EXPECT_EQ(t.item(eversion, 3)->text(), QStringLiteral("0.0"));
  EXPECT_EQ(t.item(rowNamed(t, QStringLiteral("RMS residual (mm)")), 3)->text(),
            QStringLiteral("0.13"));

  view.setComparisonMethodResult(std::nullopt);
  EXPECT_FALSE(view.methodComparisonTable()->isVisibleTo(&view));
}

TEST(ResultsView, TheMethodComparisonFitsA1280PixelWindowWithTheDockOpen) {
  MainWindow window;
  window.resize(1280, 800);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  window.workspace()->setCurrentIndex(window.workspace()->indexOf(window.resultsView()));
  ResultsView& view = *window.resultsView();
  AnalysisResult poe = result(20.0, true);
  poe.tc.direction = Eigen::Vector3d(-0.123, 0.985, -0.118).normalized();
  poe.st.direction = Eigen::Vector3d(0.781, -0.412, 0.469).normalized();
  poe.tc.sagittalPoint_mm = Eigen::Vector3d(-112.4, 0.0, -153.9);
  poe.st.sagittalPoint_mm = Eigen::Vector3d(-128.7, 0.0, -171.2);
  poe.computedAt = QDateTime(QDate(2026, 4, 1), QTime(9, 0), Qt::UTC);
  poe.softwareVersion = QStringLiteral("0.9.0");
  poe.resultId = 7;
  AnalysisResult circles = poe;
  circles.method = QStringLiteral("circles");
  circles.tc.direction = Eigen::Vector3d(-0.131, 0.979, -0.152).normalized();
  view.setResult(poe);
  view.setHistory({{7, poe.computedAt, poe.softwareVersion, poe.method}}, 7);
  view.setComparisonMethodResult(circles);
  QCoreApplication::processEvents();
  QTest::qWait(50);

  EXPECT_LE(window.width(), 1280);
  EXPECT_LE(window.minimumSizeHint().width(), 1280);
  EXPECT_TRUE(window.findChild<QDockWidget*>()->isVisible());
  const QTableWidget& t = *view.methodComparisonTable();
  ASSERT_TRUE(t.isVisible());
  EXPECT_EQ(t.horizontalScrollBar()->maximum(), 0) << "the table scrolls sideways";
  int columns = 0;
  for (int c = 0; c < t.columnCount(); ++c) columns += t.columnWidth(c);
  EXPECT_LE(columns, t.viewport()->width());
  // Each column is at least as wide as its longest text: nothing is cut with "…".
  for (int r = 0; r < t.rowCount(); ++r)
    for (int c = 0; c < t.columnCount(); ++c)
      EXPECT_LE(t.fontMetrics().horizontalAdvance(t.item(r, c)->text()), t.columnWidth(c))
          << t.item(r, c)->text().toStdString();
  // The whole table is inside the window.
  const QRect inWindow(t.mapTo(&window, QPoint(0, 0)), t.size());
  EXPECT_LE(inWindow.right(), window.width());
  if (const char* path = std::getenv("TURMELL_SCREENSHOT_DIR")) {
    window.grab().save(QString::fromLocal8Bit(path) + QStringLiteral("/results-comparison.png"));
  }
}

TEST(ResultsView, NoNumberIsShownAsANegativeZero) {
  ResultsView view;
  AnalysisResult r = result(20.0, true);
  r.tc.direction = Eigen::Vector3d(-0.0001, 1.0, -0.0004);
  r.tc.sagittalPoint_mm = Eigen::Vector3d(-0.02, 0.0, -50.0);
  r.tc.plucker << r.tc.direction, Eigen::Vector3d(-0.01, -0.04, 3.0);
  r.rom.eversion_deg = -0.03;
  r.rom.ci95_deg[0] = -0.0;
  view.setResult(r);
  AnalysisResult other = r;
  other.method = QStringLiteral("circles");
  other.rom.eversion_deg = -0.01;
  view.setComparisonMethodResult(other);
  view.setOtherSide(Side::Left, r);
  const QRegularExpression negativeZero(QStringLiteral("-0(?:[.,]0+)?+(?!\\d)"));
  int cells = 0;
  for (const QTableWidget* t :
       {view.axesTable(), view.romTable(), view.comparisonTable(), view.methodComparisonTable()}) {
    for (int row = 0; row < t->rowCount(); ++row)
      for (int c = 0; c < t->columnCount(); ++c) {
        if (!t->item(row, c)) continue;
        ++cells;
        EXPECT_FALSE(negativeZero.match(t->item(row, c)->text()).hasMatch())
            << t->objectName().toStdString() << " " << t->item(row, c)->text().toStdString();
      }
  }
  EXPECT_GT(cells, 40);
  EXPECT_EQ(view.axesTable()->item(1, 0)->text(), QStringLiteral("(0.0, 0.0, -50.0)"));
}

TEST(NumberFormat, RoundsToZeroWithoutASign) {
  const QLocale en(QLocale::English, QLocale::UnitedStates);
  const QLocale es(QLocale::Spanish, QLocale::Spain);
  EXPECT_EQ(formatNumber(-0.004, 2, en), QStringLiteral("0.00"));
  EXPECT_EQ(formatNumber(-0.04, 1, en), QStringLiteral("0.0"));
  EXPECT_EQ(formatNumber(-0.0, 0, en), QStringLiteral("0"));
  EXPECT_EQ(formatNumber(-0.06, 1, en), QStringLiteral("-0.1"));
  EXPECT_EQ(formatNumber(-0.001, 1, es), QStringLiteral("0,0"));
  EXPECT_EQ(formatNumber(-1.25, 2, es), QStringLiteral("-1,25"));
  EXPECT_EQ(formatNumber(std::nan(""), 1, en), QStringLiteral("—"));
}

TEST(NumberFormat, DatesKeepTheirCentury) {
  const QLocale es(QLocale::Spanish, QLocale::Spain);
  const QLocale us(QLocale::English, QLocale::UnitedStates);
  EXPECT_EQ(formatDate(QDate(2026, 11, 8), es), QStringLiteral("8/11/2026"));
  EXPECT_EQ(formatDate(QDate(1926, 11, 8), es), QStringLiteral("8/11/1926"));
  EXPECT_EQ(formatDate(QDate(2026, 11, 8), us), QStringLiteral("11/8/2026"));
  EXPECT_TRUE(formatDate(QDate()).isEmpty());
  // Instants too: a session list or a report's "computed at" never reads "26" for the year.
  const QDateTime at(QDate(1999, 3, 7), QTime(8, 30), Qt::LocalTime);
  EXPECT_EQ(formatLocalDateTime(at, es), QStringLiteral("7/3/1999 8:30"));
  EXPECT_TRUE(formatLocalDateTime(at, us).startsWith(QStringLiteral("3/7/1999")))
      << formatLocalDateTime(at, us).toStdString();
  EXPECT_TRUE(formatLocalDateTime(QDateTime()).isEmpty());
}

// Runs with the process's time zone set to `tz` (POSIX TZ), then restores it.
class TimeZone {
 public:
  explicit TimeZone(const char* tz) : m_old(qgetenv("TZ")), m_had(qEnvironmentVariableIsSet("TZ")) {
    qputenv("TZ", tz);
    tzset();
  }
  ~TimeZone() {
    if (m_had)
      qputenv("TZ", m_old);
    else
      qunsetenv("TZ");
    tzset();
  }

 private:
  QByteArray m_old;
  bool m_had;
};

TEST(ResultsView, ShowsWhenAResultWasComputedInLocalTime) {
  const TimeZone madridSummer("CEST-2");  // UTC+2
  ResultsView view;
  AnalysisResult r = result(20.0, true);
  r.resultId = 3;
  r.softwareVersion = QStringLiteral("0.9.0");
  r.computedAt = QDateTime(QDate(2026, 4, 1), QTime(9, 5), Qt::UTC);
  view.setResult(r);
  view.setHistory({{3, r.computedAt, r.softwareVersion, r.method}}, 3);
  const QString local = QLocale().toString(QTime(11, 5), QLocale::ShortFormat);
  EXPECT_TRUE(view.provenanceText().contains(local)) << view.provenanceText().toStdString();
  EXPECT_FALSE(view.provenanceText().contains(QStringLiteral("9:05")));
  EXPECT_TRUE(view.historyList()->itemText(0).contains(local));
  EXPECT_EQ(formatLocalDateTime(r.computedAt, QLocale(QLocale::Spanish, QLocale::Spain)),
            QStringLiteral("1/4/2026 11:05"));
}

TEST(ResultsView, ExplainsTheGeodesicInClinicalWords) {
  ResultsView view;
  view.setResult(result(20.0, true));
  EXPECT_TRUE(view.geodesicExplanation().isEmpty());
  view.chart()->pick(QPointF(12.2, -3.6));
  view.chart()->pick(QPointF(-8.0, 6.4));
  view.chart()->setGeodesic({QPointF(12.2, -3.6), QPointF(-8.0, 6.4)}, 12.24);
  const QString text = view.geodesicExplanation();
  EXPECT_TRUE(text.contains(QStringLiteral("12.2 mm"))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("12° dorsiflexion, 4° eversion"))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("8° plantarflexion, 6° inversion")))
      << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("platform"))) << text.toStdString();
  view.chart()->clearPicks();
  EXPECT_TRUE(view.geodesicExplanation().isEmpty());
}

TEST(ManifoldChart, TwoClicksRequestTheGeodesic) {
  ManifoldChart chart;
  chart.resize(600, 450);
  ManifoldChartData data;
  data.romOutline_deg = {{-30, -10}, {20, -10}, {20, 15}, {-30, 15}};
  chart.setData(data);
  chart.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&chart));
  QSignalSpy spy(&chart, &ManifoldChart::geodesicRequested);

  const QPointF a = chart.chart()->mapToPosition(QPointF(-10, 0));
  const QPointF b = chart.chart()->mapToPosition(QPointF(10, 5));
  QTest::mouseClick(chart.viewport(), Qt::LeftButton, {}, a.toPoint());
  EXPECT_EQ(spy.count(), 0);
  QTest::mouseClick(chart.viewport(), Qt::LeftButton, {}, b.toPoint());
  ASSERT_EQ(spy.count(), 1);
  const QPointF from = spy.at(0).at(0).toPointF(), to = spy.at(0).at(1).toPointF();
  EXPECT_NEAR(from.x(), -10, 0.5);
  EXPECT_NEAR(from.y(), 0, 0.5);
  EXPECT_NEAR(to.x(), 10, 0.5);
  EXPECT_NEAR(to.y(), 5, 0.5);

  chart.setGeodesic({from, to}, 42.0);
  ASSERT_TRUE(chart.geodesicLength_mm().has_value());
  EXPECT_TRUE(chart.chart()->title().contains(QStringLiteral("42.0")));
  chart.pick(QPointF(0, 0));  // a third click starts a new pair
  EXPECT_EQ(chart.picks().size(), 1);
  EXPECT_FALSE(chart.geodesicLength_mm().has_value());
}

TEST(ManifoldChart, TicksFallOnWholeMultiplesOfFiveDegreesFromZero) {
  ManifoldChart chart;
  ManifoldChartData data;
  data.romOutline_deg = {{-21, -14}, {21, -14}, {21, 16}, {-21, 16}};
  chart.setData(data);
  for (QAbstractAxis* a : chart.chart()->axes()) {
    auto* axis = qobject_cast<QValueAxis*>(a);
    ASSERT_NE(axis, nullptr);
    EXPECT_EQ(axis->tickType(), QValueAxis::TicksDynamic);
    EXPECT_DOUBLE_EQ(axis->tickAnchor(), 0.0);
    EXPECT_EQ(std::fmod(axis->tickInterval(), 5.0), 0.0) << axis->tickInterval();
    EXPECT_LE(axis->min(), -14.0);
    EXPECT_GE(axis->max(), 16.0);
  }
}

}  // namespace
}  // namespace turmell::ui

namespace turmell::ui {
namespace {

// The manifold chart's ticks in Spanish as in English: whole degrees at multiples of 5° or 10°
// from 0 (no "−13", no decimal comma or point), the range rounded out to them.
TEST(ManifoldChart, TicksAreWholeDegreesAtFivesOrTensInSpanishToo) {
  const QLocale before;
  QLocale::setDefault(QLocale(QLocale::Spanish, QLocale::Spain));
  ManifoldChart chart;
  ManifoldChartData data;
  data.romOutline_deg = {{-17.3, -13.2}, {21.6, -13.2}, {21.6, 12.9}, {-17.3, 12.9}};
  chart.setData(data);
  const QList<QAbstractAxis*> axes = chart.chart()->axes();
  ASSERT_EQ(axes.size(), 2);
  for (QAbstractAxis* a : axes) {
    auto* axis = qobject_cast<QValueAxis*>(a);
    ASSERT_NE(axis, nullptr);
    EXPECT_EQ(axis->tickType(), QValueAxis::TicksDynamic);
    EXPECT_EQ(axis->tickAnchor(), 0.0);
    EXPECT_TRUE(axis->tickInterval() == 5.0 || axis->tickInterval() == 10.0)
        << axis->tickInterval();
    EXPECT_EQ(std::fmod(axis->min(), 5.0), 0.0) << axis->min();
    EXPECT_EQ(std::fmod(axis->max(), 5.0), 0.0) << axis->max();
    EXPECT_LE(axis->min(), -13.2);
    EXPECT_GE(axis->max(), 12.9);
    EXPECT_EQ(axis->labelFormat(), QStringLiteral("%.0f"));
  }
  QLocale::setDefault(before);
}

}  // namespace
}  // namespace turmell::ui

namespace turmell::ui {
namespace {

ClinicalView sampleClinical(Side side) {
  ClinicalView c;
  c.side = side;
  c.frame = QStringLiteral("device");
  const struct {
    const char* key;
    bool rom;
    double value, ci, reference;
  } lines[] = {
      {"dorsiflexion_deg", true, 15.0, 0.4, 20.0}, {"plantarflexion_deg", true, 40.0, 0.3, 50.0},
      {"inversion_deg", true, 30.0, 0.3, 35.0},    {"eversion_deg", true, 12.0, 0.2, 15.0},
      {"tc_about_x_deg", false, 82.1, 1.1, 80.0},  {"tc_about_z_deg", false, -4.3, 2.0, -6.0},
      {"st_about_y_deg", false, 40.2, 1.5, 41.0},  {"st_about_z_deg", false, 22.0, 2.5, 23.0}};
  for (const auto& l : lines) {
    ClinicalLine line;
    line.key = QString::fromLatin1(l.key);
    line.rangeOfMotion = l.rom;
    line.value_deg = l.value;
    line.ci95_deg = l.ci;
    line.reference_deg = l.reference;
    line.referenceSource = l.rom ? QStringLiteral("AAOS") : QStringLiteral("Isman & Inman 1969");
    c.lines.push_back(line);
  }
  return c;
}

// The Results view leads with what a clinician reads: ROM against its normal value and the four
// axis angles against the published means, with their intervals; the device-frame vectors are
// folded away under "Technical details"; the LSI appears with both sides and an involved side.
TEST(ResultsView, LeadsWithTheClinicalSummaryAndFoldsTheVectorsAway) {
  ResultsView view;
  view.resize(800, 900);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  AnalysisResult r = result(15.0, true);
  r.clinical = sampleClinical(Side::Left);
  view.setResult(r);
  QTableWidget* t = view.clinicalTable();
  ASSERT_TRUE(t->isVisible());
  ASSERT_EQ(t->rowCount(), 10);  // two headings, four ROM values, four angles
  EXPECT_EQ(t->item(0, 0)->text(), QStringLiteral("Range of motion"));
  EXPECT_EQ(t->item(1, 0)->text().trimmed(), QStringLiteral("Dorsiflexion"));
  EXPECT_EQ(t->item(1, 1)->text(), QStringLiteral("15.0"));
  EXPECT_EQ(t->item(1, 2)->text(), QStringLiteral("0.4"));
  EXPECT_EQ(t->item(1, 3)->text(), QStringLiteral("20° (75 %)"));
  EXPECT_EQ(t->item(5, 0)->text(), QStringLiteral("Axis angles"));
  EXPECT_EQ(t->item(6, 0)->text().trimmed(), QStringLiteral("TC axis to the shank axis"));
  EXPECT_EQ(t->item(6, 1)->text(), QStringLiteral("82.1"));
  EXPECT_EQ(t->item(6, 3)->text(), QStringLiteral("80°"));
  EXPECT_EQ(t->item(7, 1)->text(), QStringLiteral("-4.3"));
  EXPECT_EQ(t->item(6, 3)->toolTip(), QStringLiteral("Isman & Inman 1969"));
  const QString sources = view.findChild<QLabel*>(QStringLiteral("clinicalSources"))->text();
  EXPECT_TRUE(sources.contains(QStringLiteral("AAOS"))) << sources.toStdString();
  EXPECT_TRUE(sources.contains(QStringLiteral("Isman & Inman 1969"))) << sources.toStdString();
  // Each value against its reference in the last column (ClinicalBarDelegate's roles), every
  // column within the table's width.
  ASSERT_EQ(t->columnCount(), 5);
  EXPECT_FALSE(t->horizontalScrollBar()->isVisible());
  int columns = 0;
  for (int c = 0; c < t->columnCount(); ++c) columns += t->columnWidth(c);
  EXPECT_LE(columns, t->viewport()->width());
  EXPECT_DOUBLE_EQ(t->item(1, 4)->data(Qt::UserRole + 40).toDouble(), 15.0);        // value
  EXPECT_DOUBLE_EQ(t->item(1, 4)->data(Qt::UserRole + 42).toDouble(), 20.0);        // reference
  EXPECT_TRUE(t->item(1, 4)->data(Qt::UserRole + 43).toBool());                     // a ROM value
  EXPECT_FALSE(t->item(6, 4)->data(Qt::UserRole + 43).toBool());                    // an angle
  EXPECT_FALSE(t->item(0, 4) && t->item(0, 4)->data(Qt::UserRole + 43).isValid());  // heading
  // The vectors are there, folded away, and open on demand.
  EXPECT_FALSE(view.technicalDetailsShown());
  EXPECT_FALSE(view.axesTable()->isVisible());
  EXPECT_FALSE(view.romTable()->isVisible());  // the ROM as fitted; the clinical one is above
  EXPECT_EQ(view.axesTable()->columnCount(), 2);
  view.findChild<QToolButton*>(QStringLiteral("technicalDetails"))->click();
  EXPECT_TRUE(view.technicalDetailsShown());
  EXPECT_TRUE(view.axesTable()->isVisible());
  EXPECT_TRUE(view.symmetryText().isEmpty());

  // Both sides measured, the right one involved: the LSI, flagged below 90 %.
  r.clinical->involved = Side::Right;
  r.clinical->symmetry = {{QStringLiteral("dorsiflexion_deg"), 75.0, 4.0, true},
                          {QStringLiteral("inversion_deg"), 96.0, std::nullopt, false}};
  view.setResult(r);
  const QString lsi = view.symmetryText();
  EXPECT_TRUE(lsi.contains(QStringLiteral("dorsiflexion 75 % ± 4"))) << lsi.toStdString();
  EXPECT_TRUE(lsi.contains(QStringLiteral("inversion 96 %"))) << lsi.toStdString();
  EXPECT_TRUE(lsi.contains(QStringLiteral("90 %"))) << lsi.toStdString();
  EXPECT_TRUE(lsi.contains(QStringLiteral("c62828")));  // the one below the threshold in red

  // Left against right as a clinician compares them: the clinical values of both sides (the
  // left mirrored), not the device-frame vectors.
  AnalysisResult right = result(20.0, true);
  right.clinical = sampleClinical(Side::Right);
  right.clinical->lines[4].value_deg = 80.1;  // TC to the shank axis
  view.setOtherSide(Side::Left, right);
  ASSERT_TRUE(view.showsOtherSide());
  QTableWidget* sides = view.comparisonTable();
  ASSERT_EQ(sides->rowCount(), 8);
  EXPECT_TRUE(sides->item(4, 0)->text().startsWith(QStringLiteral("TC axis to the shank axis")));
  EXPECT_EQ(sides->item(4, 1)->text(), QStringLiteral("82.1"));  // left
  EXPECT_EQ(sides->item(4, 2)->text(), QStringLiteral("80.1"));  // right
  EXPECT_EQ(sides->item(4, 3)->text(), QStringLiteral("-2.0"));  // right − left

  // A comparison or an old result without the clinical view: no clinical table.
  view.setResult(result(15.0, true));
  EXPECT_FALSE(view.clinicalTable()->isVisible());
  view.clear();
  EXPECT_EQ(view.clinicalTable()->rowCount(), 0);
}

}  // namespace
}  // namespace turmell::ui
