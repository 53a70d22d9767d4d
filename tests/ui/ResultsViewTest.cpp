#include <gtest/gtest.h>

#include <QMouseEvent>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <QValueAxis>
#include <cmath>

#include "turmell/ui/ManifoldChart.h"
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
  view.setComparisonMethodResult(circles);
  EXPECT_EQ(view.axesTable()->columnCount(), 4);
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
