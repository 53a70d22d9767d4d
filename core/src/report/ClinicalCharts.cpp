#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "ChartStyle.h"
#include "ClinicalPage.h"
#include "ReportHtml.h"
#include "turmell/analysis/AnatomicalAngles.h"
#include "turmell/report/ReportCharts.h"
#include "turmell/report/ReportDocument.h"

namespace turmell::report {
namespace {

using namespace chart;
using analysis::ClinicalQuantity;
using analysis::ClinicalValue;

const QColor kValue(0x2c, 0x6e, 0xb5);
const QColor kFlag(0xb0, 0x3a, 0x2e);

// Value ± interval as low and high ends (the value alone when there is no interval).
std::pair<double, double> extent(const ClinicalValue& v) {
  const double ci = v.hasInterval() ? v.ci95_deg : 0.0;
  return {v.value_deg - ci, v.value_deg + ci};
}

// A horizontal axis at the bottom of `plot` from lo to hi (degrees) with grid lines.
void horizontalAxis(QPainter& p, const ReportText& t, const QRectF& plot, double lo, double hi,
                    double unit) {
  p.setFont(font(10 * unit));
  const QFontMetricsF fm(p.font());
  const double step = niceStep(hi - lo, 6);
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9; v += step) {
    const double x = plot.left() + (v - lo) / (hi - lo) * plot.width();
    const bool zero = std::abs(v) < 1e-9;
    p.setPen(QPen(zero ? kNeutral : kGrid, (zero ? 1.2 : 0.8) * unit));
    p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    p.setPen(kInk);
    const QString label = t.number(v, 0);
    p.drawText(QPointF(x - fm.horizontalAdvance(label) / 2, plot.bottom() + fm.ascent() + 3 * unit),
               label);
  }
}

void errorBarH(QPainter& p, double x0, double x1, double y, double cap) {
  p.drawLine(QPointF(x0, y), QPointF(x1, y));
  p.drawLine(QPointF(x0, y - cap), QPointF(x0, y + cap));
  p.drawLine(QPointF(x1, y - cap), QPointF(x1, y + cap));
}

void diamond(QPainter& p, QPointF c, double r) {
  QPainterPath d;
  d.moveTo(c + QPointF(0, -r));
  d.lineTo(c + QPointF(r, 0));
  d.lineTo(c + QPointF(0, r));
  d.lineTo(c + QPointF(-r, 0));
  d.closeSubpath();
  p.drawPath(d);
}

// One half of the summary chart: a row per quantity with its label, the value (a bar from 0 for
// the ROM, a dot for the angles) with its interval, and the reference (a tick or a diamond).
void summaryPanel(QPainter& p, const ReportText& t, const analysis::ClinicalSummary& s,
                  std::span<const ClinicalQuantity> quantities, bool bars, const QRectF& area,
                  const QString& title, double unit) {
  p.setFont(font(11 * unit, true));
  p.setPen(kInk);
  p.drawText(QRectF(area.left(), area.top(), area.width(), 16 * unit), Qt::AlignLeft, title);
  const QRectF plot(area.left() + 118 * unit, area.top() + 20 * unit, area.width() - 128 * unit,
                    area.height() - 40 * unit);
  double lo = bars ? 0.0 : 1e9, hi = bars ? 0.0 : -1e9;
  for (const ClinicalQuantity q : quantities) {
    const double ref = bars ? romReferenceOf(q) : publishedMeanOf(q).value_or(std::nan(""));
    lo = std::min(lo, ref);
    hi = std::max(hi, ref);
    if (!s[q].known()) continue;
    const auto [a, b] = extent(s[q]);
    lo = std::min(lo, a);
    hi = std::max(hi, b);
  }
  const double margin = std::max(3.0, 0.08 * (hi - lo));
  if (!bars) lo -= margin;
  hi += margin;
  horizontalAxis(p, t, plot, lo, hi, unit);
  auto x = [&](double v) { return plot.left() + (v - lo) / (hi - lo) * plot.width(); };
  const double rowHeight = plot.height() / static_cast<double>(quantities.size());
  for (std::size_t i = 0; i < quantities.size(); ++i) {
    const ClinicalQuantity q = quantities[i];
    const double y = plot.top() + (static_cast<double>(i) + 0.5) * rowHeight;
    p.setFont(font(10.5 * unit));
    p.setPen(kInk);
    p.drawText(QRectF(area.left(), y - rowHeight / 2, 112 * unit, rowHeight),
               Qt::AlignRight | Qt::AlignVCenter, html::quantityShortName(t, q));
    const ClinicalValue& v = s[q];
    if (v.known()) {
      const auto [a, b] = extent(v);
      QColor fill = kValue;
      if (bars) {
        fill.setAlpha(90);
        p.setPen(QPen(kValue, 1.0 * unit));
        p.setBrush(fill);
        p.drawRect(QRectF(QPointF(x(0.0), y - 8 * unit), QPointF(x(v.value_deg), y + 8 * unit)));
        p.setBrush(Qt::NoBrush);
      }
      p.setPen(QPen(kInk, 1.6 * unit));
      if (v.hasInterval()) errorBarH(p, x(a), x(b), y, 5 * unit);
      if (!bars) {
        p.setPen(Qt::NoPen);
        p.setBrush(kValue);
        p.drawEllipse(QPointF(x(v.value_deg), y), 4.5 * unit, 4.5 * unit);
        p.setBrush(Qt::NoBrush);
      }
    } else {
      p.setPen(kNeutral);
      p.drawText(QRectF(plot.left() + 4 * unit, y - rowHeight / 2, plot.width(), rowHeight),
                 Qt::AlignLeft | Qt::AlignVCenter, QStringLiteral("—"));
    }
    const double ref = bars ? romReferenceOf(q) : publishedMeanOf(q).value_or(std::nan(""));
    p.setPen(QPen(kTc, 2.0 * unit));
    if (bars) {
      p.drawLine(QPointF(x(ref), y - 12 * unit), QPointF(x(ref), y + 12 * unit));
    } else {
      p.setBrush(Qt::white);
      diamond(p, QPointF(x(ref), y), 6 * unit);
      p.setBrush(Qt::NoBrush);
    }
  }
}

}  // namespace

QImage renderClinicalChart(const analysis::ClinicalSummary& summary, const ReportText& t,
                           QSize size) {
  QImage image = blank(size);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  p.setRenderHint(QPainter::TextAntialiasing);
  const double unit = size.width() / 960.0;
  const double legend = 20 * unit;
  const double h = size.height() - legend;
  const std::span<const ClinicalQuantity> all(analysis::kClinicalQuantities);
  summaryPanel(p, t, summary, all.first<4>(), true, QRectF(0, 0, 470 * unit, h),
               t(QT_TRANSLATE_NOOP("Report", "Range of motion (°)")), unit);
  summaryPanel(p, t, summary, all.last<4>(), false, QRectF(490 * unit, 0, 470 * unit, h),
               t(QT_TRANSLATE_NOOP("Report", "Axis angles (°)")), unit);
  // Legend.
  p.setFont(font(10 * unit));
  const QFontMetricsF fm(p.font());
  double x = 118 * unit;
  const double y = size.height() - legend / 2;
  p.setPen(QPen(kInk, 1.6 * unit));
  errorBarH(p, x, x + 22 * unit, y, 5 * unit);
  p.setPen(kInk);
  QString label = t(QT_TRANSLATE_NOOP("Report", "measured, 95 % interval"));
  p.drawText(QPointF(x + 28 * unit, y + fm.ascent() / 2 - fm.descent() / 2), label);
  x += 28 * unit + fm.horizontalAdvance(label) + 20 * unit;
  p.setPen(QPen(kTc, 2.0 * unit));
  p.drawLine(QPointF(x + 11 * unit, y - 7 * unit), QPointF(x + 11 * unit, y + 7 * unit));
  p.setPen(kInk);
  label = t(QT_TRANSLATE_NOOP("Report", "AAOS normal value"));
  p.drawText(QPointF(x + 28 * unit, y + fm.ascent() / 2 - fm.descent() / 2), label);
  x += 28 * unit + fm.horizontalAdvance(label) + 20 * unit;
  p.setPen(QPen(kTc, 2.0 * unit));
  p.setBrush(Qt::white);
  diamond(p, QPointF(x + 11 * unit, y), 6 * unit);
  p.setBrush(Qt::NoBrush);
  p.setPen(kInk);
  p.drawText(QPointF(x + 28 * unit, y + fm.ascent() / 2 - fm.descent() / 2),
             t(QT_TRANSLATE_NOOP("Report", "published mean (no spread published)")));
  return image;
}

QImage renderProgressChart(const session::PatientProgress& progress,
                           std::span<const ClinicalQuantity> quantities, const ReportText& t,
                           QSize size) {
  QImage image = blank(size);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  p.setRenderHint(QPainter::TextAntialiasing);
  const double unit = size.width() / 960.0;
  const double legend = 20 * unit;
  if (progress.visits.empty() || quantities.empty()) {
    noData(p, QRectF(QPointF(0, 0), QSizeF(size)),
           t(QT_TRANSLATE_NOOP("Report", "No stored results on this side.")), unit);
    return image;
  }
  const int n = static_cast<int>(quantities.size());
  const int columns = std::min(n, 4);
  const int rows = (n + columns - 1) / columns;
  const double panelW = size.width() / static_cast<double>(columns);
  const double panelH = (size.height() - legend) / rows;
  const QDateTime first = progress.visits.front().date;
  const double span_days = std::max(1.0, first.secsTo(progress.visits.back().date) / 86400.0);

  for (int k = 0; k < n; ++k) {
    const ClinicalQuantity q = quantities[static_cast<std::size_t>(k)];
    const QRectF panel((k % columns) * panelW, (k / columns) * panelH, panelW, panelH);
    p.setFont(font(11 * unit, true));
    p.setPen(kInk);
    p.drawText(QRectF(panel.left() + 44 * unit, panel.top(), panel.width() - 50 * unit, 16 * unit),
               Qt::AlignLeft, html::quantityShortName(t, q));
    const QRectF plot(panel.left() + 44 * unit, panel.top() + 20 * unit, panel.width() - 58 * unit,
                      panel.height() - 44 * unit);
    double lo = 1e9, hi = -1e9;
    for (const session::ProgressVisit& v : progress.visits) {
      if (!v.clinical[q].known()) continue;
      const auto [a, b] = extent(v.clinical[q]);
      lo = std::min(lo, a);
      hi = std::max(hi, b);
    }
    if (lo > hi) {
      noData(p, plot, QStringLiteral("—"), unit);
      continue;
    }
    const double margin = std::max(1.5, 0.12 * (hi - lo));
    lo -= margin;
    hi += margin;
    const bool single = progress.visits.size() == 1;
    auto xOf = [&](const QDateTime& d) {
      const double f = single ? 0.5 : 0.06 + 0.88 * first.secsTo(d) / 86400.0 / span_days;
      return plot.left() + f * plot.width();
    };
    auto yOf = [&](double v) { return plot.bottom() - (v - lo) / (hi - lo) * plot.height(); };
    // Grid: values on the left, the first and last dates below.
    p.setFont(font(10 * unit));
    const QFontMetricsF fm(p.font());
    const double step = niceStep(hi - lo, 4);
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9; v += step) {
      p.setPen(QPen(kGrid, 0.8 * unit));
      p.drawLine(QPointF(plot.left(), yOf(v)), QPointF(plot.right(), yOf(v)));
      p.setPen(kInk);
      const QString label = t.number(v, step < 1.0 ? 1 : 0);
      p.drawText(QPointF(plot.left() - fm.horizontalAdvance(label) - 4 * unit,
                         yOf(v) + fm.ascent() / 2 - fm.descent() / 2),
                 label);
    }
    p.setPen(QPen(kNeutral, 1.0 * unit));
    p.drawLine(plot.bottomLeft(), plot.bottomRight());
    for (const session::ProgressVisit& v : progress.visits)
      p.drawLine(QPointF(xOf(v.date), plot.bottom()),
                 QPointF(xOf(v.date), plot.bottom() + 3 * unit));
    p.setPen(kInk);
    const QString d0 = t.date(progress.visits.front().date.toLocalTime().date());
    p.drawText(QPointF(xOf(progress.visits.front().date) - fm.horizontalAdvance(d0) / 2,
                       plot.bottom() + fm.ascent() + 5 * unit),
               d0);
    if (!single) {
      const QString d1 = t.date(progress.visits.back().date.toLocalTime().date());
      p.drawText(QPointF(std::min(xOf(progress.visits.back().date) - fm.horizontalAdvance(d1) / 2,
                                  panel.right() - fm.horizontalAdvance(d1) - 2 * unit),
                         plot.bottom() + fm.ascent() + 5 * unit),
                 d1);
    }
    // The series: a line through the values, each with its interval bar; a ring where the change
    // since the previous visit is beyond measurement error.
    QPainterPath line;
    bool started = false;
    for (const session::ProgressVisit& v : progress.visits) {
      if (!v.clinical[q].known()) continue;
      const QPointF at(xOf(v.date), yOf(v.clinical[q].value_deg));
      started ? line.lineTo(at) : line.moveTo(at);
      started = true;
    }
    p.setPen(QPen(kValue, 1.4 * unit));
    p.drawPath(line);
    for (std::size_t i = 0; i < progress.visits.size(); ++i) {
      const session::ProgressVisit& v = progress.visits[i];
      const ClinicalValue& c = v.clinical[q];
      if (!c.known()) continue;
      const double x = xOf(v.date);
      if (c.hasInterval()) {
        const auto [a, b] = extent(c);
        p.setPen(QPen(kInk, 1.4 * unit));
        p.drawLine(QPointF(x, yOf(a)), QPointF(x, yOf(b)));
        p.drawLine(QPointF(x - 4 * unit, yOf(a)), QPointF(x + 4 * unit, yOf(a)));
        p.drawLine(QPointF(x - 4 * unit, yOf(b)), QPointF(x + 4 * unit, yOf(b)));
      }
      p.setPen(Qt::NoPen);
      p.setBrush(kValue);
      p.drawEllipse(QPointF(x, yOf(c.value_deg)), 4 * unit, 4 * unit);
      p.setBrush(Qt::NoBrush);
      const bool flagged =
          std::any_of(progress.changes.begin(), progress.changes.end(), [&](const auto& ch) {
            return ch.quantity == q && ch.to == static_cast<int>(i) &&
                   ch.from == static_cast<int>(i) - 1 && ch.beyondError && *ch.beyondError;
          });
      if (flagged) {
        p.setPen(QPen(kFlag, 2.0 * unit));
        p.drawEllipse(QPointF(x, yOf(c.value_deg)), 8 * unit, 8 * unit);
      }
    }
  }
  // Legend.
  p.setFont(font(10 * unit));
  const QFontMetricsF fm(p.font());
  const double y = size.height() - legend / 2;
  double x = 44 * unit;
  p.setPen(Qt::NoPen);
  p.setBrush(kValue);
  p.drawEllipse(QPointF(x + 8 * unit, y), 4 * unit, 4 * unit);
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(kInk, 1.4 * unit));
  p.drawLine(QPointF(x + 8 * unit, y - 7 * unit), QPointF(x + 8 * unit, y + 7 * unit));
  p.setPen(kInk);
  QString label = t(QT_TRANSLATE_NOOP("Report", "value at each visit, 95 % interval"));
  p.drawText(QPointF(x + 22 * unit, y + fm.ascent() / 2 - fm.descent() / 2), label);
  x += 22 * unit + fm.horizontalAdvance(label) + 24 * unit;
  p.setPen(QPen(kFlag, 2.0 * unit));
  p.drawEllipse(QPointF(x + 8 * unit, y), 7 * unit, 7 * unit);
  p.setPen(kInk);
  p.drawText(
      QPointF(x + 22 * unit, y + fm.ascent() / 2 - fm.descent() / 2),
      t(QT_TRANSLATE_NOOP("Report", "change since the previous visit beyond measurement error")));
  return image;
}

}  // namespace turmell::report
