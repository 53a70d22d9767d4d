#include "ClinicalBarDelegate.h"

#include <QPainter>
#include <algorithm>
#include <cmath>

namespace turmell::ui {
namespace {

constexpr double kAngleHalfSpan_deg = 20.0;

double number(const QModelIndex& index, int role) {
  const QVariant v = index.data(role);
  return v.isValid() ? v.toDouble() : std::nan("");
}

}  // namespace

std::pair<double, double> ClinicalBarDelegate::scale(bool rangeOfMotion, double value_deg,
                                                     double ci95_deg, double reference_deg) {
  const double ci = std::isfinite(ci95_deg) ? ci95_deg : 0.0;
  if (rangeOfMotion) {
    // From 0 to a little beyond the larger of the value and the normal value.
    double hi = 0.0;
    if (std::isfinite(value_deg)) hi = std::max(hi, value_deg + ci);
    if (std::isfinite(reference_deg)) hi = std::max(hi, reference_deg);
    return {0.0, std::max(10.0, 1.15 * hi)};
  }
  double mid = std::isfinite(reference_deg) ? reference_deg : value_deg;
  if (!std::isfinite(mid)) mid = 0.0;
  double half = kAngleHalfSpan_deg;
  if (std::isfinite(value_deg)) half = std::max(half, std::abs(value_deg - mid) + ci + 2.0);
  return {mid - half, mid + half};
}

void ClinicalBarDelegate::paint(QPainter* painter, const QStyleOptionViewItem& option,
                                const QModelIndex& index) const {
  QStyledItemDelegate::paint(painter, option, index);
  const QVariant romFlag = index.data(RangeOfMotionRole);
  if (!romFlag.isValid()) return;  // a heading row
  const bool rom = romFlag.toBool();
  const double value = number(index, ValueRole);
  const double ci = number(index, Ci95Role);
  const double reference = number(index, ReferenceRole);
  const auto [lo, hi] = scale(rom, value, ci, reference);
  const QRectF r = QRectF(option.rect).adjusted(6, 5, -6, -5);
  auto x = [&](double v) { return r.left() + (v - lo) / (hi - lo) * r.width(); };
  const double mid = r.center().y();

  painter->save();
  painter->setRenderHint(QPainter::Antialiasing);
  const QColor ink = option.palette.color(QPalette::Text);
  QColor faint = ink;
  faint.setAlpha(60);
  painter->setPen(QPen(faint, 1));
  painter->drawLine(QPointF(r.left(), mid), QPointF(r.right(), mid));
  const QColor accent(0x1f, 0x4e, 0x79);
  if (rom && std::isfinite(value)) {
    QColor fill = accent;
    fill.setAlpha(150);
    painter->setPen(Qt::NoPen);
    painter->setBrush(fill);
    painter->drawRect(QRectF(QPointF(x(0.0), mid - 4), QPointF(x(value), mid + 4)));
  }
  if (std::isfinite(reference)) {
    painter->setPen(QPen(QColor(0x2e, 0x7d, 0x32), 2));
    painter->drawLine(QPointF(x(reference), r.top()), QPointF(x(reference), r.bottom()));
  }
  if (std::isfinite(value)) {
    painter->setPen(QPen(ink, 1.3));
    if (std::isfinite(ci) && ci > 0.0) {
      const double a = x(value - ci);
      const double b = x(value + ci);
      painter->drawLine(QPointF(a, mid), QPointF(b, mid));
      painter->drawLine(QPointF(a, mid - 3), QPointF(a, mid + 3));
      painter->drawLine(QPointF(b, mid - 3), QPointF(b, mid + 3));
    }
    if (!rom) {
      painter->setBrush(accent);
      painter->setPen(Qt::NoPen);
      painter->drawEllipse(QPointF(x(value), mid), 3.5, 3.5);
    }
  }
  painter->restore();
}

QSize ClinicalBarDelegate::sizeHint(const QStyleOptionViewItem& option,
                                    const QModelIndex& index) const {
  QSize s = QStyledItemDelegate::sizeHint(option, index);
  s.setWidth(std::max(s.width(), 140));
  return s;
}

}  // namespace turmell::ui
