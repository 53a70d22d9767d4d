#include <gtest/gtest.h>

#include <QChart>
#include <QCoreApplication>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QLineSeries>
#include <QLocale>
#include <QRegularExpression>
#include <QSet>
#include <QTest>
#include <QValueAxis>
#include <cmath>
#include <tuple>

#include "turmell/ui/LivePlots.h"
#include "turmell/ui/NumberFormat.h"

namespace turmell::ui {
namespace {

LiveSample sampleAt(double t) {
  LiveSample s;
  s.time_s = t;
  for (int i = 0; i < 7; ++i) s.lengths_mm[std::size_t(i)] = 100.0 + 10.0 * i + t;
  s.relativeAcceleration = 0.1;
  s.jerk = t > 5.0 ? 1.0 : 0.0;
  return s;
}

// The values an axis with dynamic ticks labels: the multiples of its interval from its anchor
// inside its range.
QList<double> tickValues(const QValueAxis& axis) {
  QList<double> out;
  const double step = axis.tickInterval();
  if (axis.tickType() != QValueAxis::TicksDynamic || !(step > 0.0)) return out;
  const double first =
      axis.tickAnchor() + std::ceil((axis.min() - axis.tickAnchor()) / step - 1e-9) * step;
  for (double v = first; v <= axis.max() + 1e-9 * step; v += step) out.append(v);
  return out;
}

bool isNiceStep(double step) {
  const double p = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double m = step / p;
  return std::abs(m - 1.0) < 1e-6 || std::abs(m - 2.0) < 1e-6 || std::abs(m - 5.0) < 1e-6;
}

bool isMultiple(double v, double step) {
  const double k = v / step;
  return std::abs(k - std::round(k)) < 1e-6;
}

QValueAxis* axisOf(QChart* chart, Qt::Orientation o) {
  const QList<QAbstractAxis*> axes = chart->axes(o);
  return axes.isEmpty() ? nullptr : qobject_cast<QValueAxis*>(axes.first());
}

// The wizards' and the results' vectors: components separated by ", ", or by "; " where the
// decimal separator is a comma (Spanish), so that "(1,5; -2,0; 3,5)" reads as three numbers.
TEST(FormatVector, SeparatesComponentsUnambiguouslyInEveryLocale) {
  const Eigen::Vector3d v(1.5, -2.0, 3.26);
  EXPECT_EQ(formatVector(v, 1, QLocale(QLocale::English)), "(1.5, -2.0, 3.3)");
  EXPECT_EQ(formatVector(v, 2, QLocale(QLocale::Spanish, QLocale::Spain)), "(1,50; -2,00; 3,26)");
  EXPECT_EQ(formatVector(Eigen::Vector3d(-0.01, 0.0, 0.04), 1, QLocale(QLocale::English)),
            "(0.0, 0.0, 0.0)");
}

TEST(NiceTickStep, IsOneTwoOrFiveTimesAPowerOfTen) {
  for (const double span : {33.0, 37.4, 10.0, 11.0, 0.07, 0.55, 2500.0, 7.3, 1.0}) {
    const double step = niceTickStep(span, 5);
    EXPECT_TRUE(isNiceStep(step)) << span << " -> " << step;
    EXPECT_LE(span / step, 5.0 + 1e-9) << span << " -> " << step;
    EXPECT_GT(span / step, 1.9) << span << " -> " << step;  // not needlessly coarse
  }
  EXPECT_DOUBLE_EQ(niceTickStep(10.0, 5), 2.0);
  EXPECT_DOUBLE_EQ(niceTickStep(37.0, 5), 10.0);
  EXPECT_EQ(tickDecimals(2.0), 0);
  EXPECT_EQ(tickDecimals(0.5), 1);
  EXPECT_EQ(tickDecimals(0.02), 2);
}

TEST(LivePlots, TicksSitAtRoundValuesForSeveralRanges) {
  // Lengths from 99 to 132 mm (seen: ticks at 99, 115, 132) and other spans; windows of 11 s
  // (seen: ticks at 1, 3, 6, 8, 11 s) and others.
  for (const auto& [base, spread, window] :
       {std::tuple{99.0, 33.0, 11.0}, std::tuple{412.0, 3.7, 10.0}, std::tuple{20.0, 240.0, 30.0},
        std::tuple{150.0, 0.4, 4.0}}) {
    LivePlots plots;
    plots.setWindow(window);
    for (int i = 0; i <= 600; ++i) {
      LiveSample s = sampleAt(7.3 + i * window / 600.0);
      for (int w = 0; w < 7; ++w) s.lengths_mm[std::size_t(w)] = base + spread * w / 6.0;
      plots.addSample(s);
    }
    plots.refresh();
    for (QChart* chart : {plots.lengthsChart(), plots.triggerChart()}) {
      for (const Qt::Orientation o : {Qt::Horizontal, Qt::Vertical}) {
        QValueAxis* axis = axisOf(chart, o);
        ASSERT_NE(axis, nullptr);
        const QList<double> ticks = tickValues(*axis);
        EXPECT_GE(ticks.size(), 2) << base << " " << o;
        EXPECT_LE(ticks.size(), 12) << base << " " << o;
        EXPECT_TRUE(isNiceStep(axis->tickInterval())) << axis->tickInterval();
        for (double v : ticks) EXPECT_TRUE(isMultiple(v, axis->tickInterval())) << v;
        // A label for every tick that differs from its neighbours, none a negative zero.
        QSet<QString> labels;
        for (double v : ticks) {
          const QString text = QString::asprintf(axis->labelFormat().toLatin1().constData(), v);
          EXPECT_FALSE(text.startsWith(QStringLiteral("-0")) && std::abs(v) < axis->tickInterval())
              << text.toStdString();
          labels.insert(text);
        }
        EXPECT_EQ(labels.size(), ticks.size()) << axis->labelFormat().toStdString();
      }
    }
    QValueAxis* lengths = axisOf(plots.lengthsChart(), Qt::Vertical);
    EXPECT_TRUE(isMultiple(lengths->min(), lengths->tickInterval()));
    EXPECT_TRUE(isMultiple(lengths->max(), lengths->tickInterval()));
    EXPECT_LE(lengths->min(), base);
    EXPECT_GE(lengths->max(), base + spread);
  }
}

// The tick labels Qt Charts draws, read from the chart's scene.
QStringList drawnLabels(QChart* chart) {
  QStringList out;
  for (QGraphicsItem* item : chart->scene()->items()) {
    if (auto* text = dynamic_cast<QGraphicsTextItem*>(item)) {
      if (text->isVisible()) out << text->toPlainText();
    }
  }
  return out;
}

TEST(LivePlots, SpanishTickLabelsUseADecimalComma) {
  const QLocale before;
  QLocale::setDefault(QLocale(QLocale::Spanish, QLocale::Spain));
  {
    LivePlots plots;
    plots.resize(900, 700);
    plots.setJerkThreshold(0.02);  // a trigger axis with decimals: 0,00 0,01 ...
    for (int i = 0; i <= 400; ++i) {
      LiveSample s = sampleAt(i / 200.0);
      s.relativeAcceleration = 0.01;
      s.jerk = 0.02 * (i % 2);
      plots.addSample(s);
    }
    plots.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&plots));
    plots.refresh();
    QCoreApplication::processEvents();
    EXPECT_TRUE(plots.triggerChart()->localizeNumbers());
    const QStringList labels = drawnLabels(plots.triggerChart());
    const QRegularExpression decimal(QStringLiteral("^\\d+[.,]\\d+$"));
    int withComma = 0;
    for (const QString& l : labels) {
      if (!decimal.match(l).hasMatch()) continue;
      EXPECT_FALSE(l.contains(QLatin1Char('.'))) << l.toStdString();
      if (l.contains(QLatin1Char(','))) ++withComma;
    }
    EXPECT_GE(withComma, 2) << labels.join(QStringLiteral(" | ")).toStdString();
  }
  QLocale::setDefault(before);
}

TEST(LivePlots, KeepsOnlyTheRollingWindow) {
  LivePlots plots;
  plots.setWindow(4.0);
  for (int i = 0; i <= 2000; ++i) plots.addSample(sampleAt(i / 200.0));  // 10 s at 200 Hz
  // Samples from 6 s to 10 s remain.
  EXPECT_NEAR(plots.bufferedSamples(), 4 * 200 + 1, 1);
  plots.refresh();
  auto* first = qobject_cast<QLineSeries*>(plots.lengthsChart()->series().first());
  ASSERT_NE(first, nullptr);
  EXPECT_LE(first->count(), LivePlots::kMaxPointsPerSeries + 1);
  EXPECT_GE(first->at(0).x(), 6.0 - 1e-9);
}

TEST(LivePlots, DrawsOneSeriesPerWire) {
  LivePlots plots;
  plots.setWireIds({QStringLiteral("l1M1"), QStringLiteral("l2M1"), QStringLiteral("l3M1"),
                    QStringLiteral("l1M2"), QStringLiteral("l2M2"), QStringLiteral("l1M3"),
                    QStringLiteral("l2M3")});
  EXPECT_EQ(plots.lengthsChart()->series().size(), 7);
  EXPECT_EQ(plots.lengthsChart()->series().first()->name(), QStringLiteral("l1M1"));
}

TEST(LivePlots, ForgetsTrialMarksThatLeftTheWindow) {
  LivePlots plots;
  plots.setWindow(2.0);
  plots.addTrialMark(0.5, true);
  plots.addTrialMark(1.5, false);
  EXPECT_EQ(plots.trialMarks(), 2);
  plots.addSample(sampleAt(3.0));
  EXPECT_EQ(plots.trialMarks(), 1);
}

TEST(LivePlots, TriggerAxisLabelsStayDistinctForAQuietFoot) {
  // A foot at rest: accelerations and jerks of a few hundredths; the threshold set low.
  for (const double scale : {0.02, 0.3, 5.0}) {
    LivePlots plots;
    plots.setJerkThreshold(scale);
    for (int i = 0; i <= 400; ++i) {
      LiveSample s = sampleAt(i / 200.0);
      s.relativeAcceleration = 0.5 * scale;
      s.jerk = scale * (i % 2);
      plots.addSample(s);
    }
    plots.refresh();
    const QList<QAbstractAxis*> axes = plots.triggerChart()->axes(Qt::Vertical);
    ASSERT_FALSE(axes.isEmpty());
    auto* y = qobject_cast<QValueAxis*>(axes.first());
    ASSERT_NE(y, nullptr);
    QSet<QString> labels;
    const QList<double> ticks = tickValues(*y);
    ASSERT_GE(ticks.size(), 2) << "scale " << scale;
    for (double v : ticks)
      labels.insert(QString::asprintf(y->labelFormat().toLatin1().constData(), v));
    EXPECT_EQ(labels.size(), ticks.size())
        << "scale " << scale << ", format " << y->labelFormat().toStdString();
  }
}

}  // namespace
}  // namespace turmell::ui
