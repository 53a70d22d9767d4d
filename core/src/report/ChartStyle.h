#pragma once

#include <QColor>
#include <QFont>
#include <QImage>
#include <QPainter>
#include <QString>
#include <algorithm>
#include <cmath>

// The colours, fonts and small drawing helpers every report chart shares. Sizes are in chart
// units: `unit` pixels each, so that a chart drawn for a 480-unit width scales to any image.
namespace turmell::report::chart {

inline const QColor kInk(0x22, 0x2b, 0x33);
inline const QColor kGrid(0xdd, 0xe2, 0xe6);
inline const QColor kFlexion(0xd9, 0x6c, 0x06);
inline const QColor kInversion(0x1b, 0x8a, 0x5a);
inline const QColor kNeutral(0x7a, 0x86, 0x90);
inline const QColor kRegion(0x2c, 0x6e, 0xb5);
inline const QColor kTc(0xc0, 0x2b, 0x2b);
inline const QColor kSt(0x2c, 0x4f, 0xb5);

inline QImage blank(QSize size) {
  QImage image(size, QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::white);
  return image;
}

inline QFont font(double pixelSize, bool bold = false) {
  QFont f(QStringLiteral("DejaVu Sans"));
  f.setPixelSize(std::max(1, static_cast<int>(std::lround(pixelSize))));
  f.setBold(bold);
  return f;
}

inline void noData(QPainter& p, const QRectF& r, const QString& message, double unit) {
  p.setPen(kNeutral);
  p.setFont(font(14 * unit));
  p.drawText(r, Qt::AlignCenter | Qt::TextWordWrap, message);
}

// A tick step of 1, 2 or 5 × 10^k giving about `target` intervals over `span`.
inline double niceStep(double span, int target) {
  const double raw = span / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * magnitude) return m * magnitude;
  return 10.0 * magnitude;
}

// A legend entry: a short line in `colour` and its label; returns the entry's width.
inline double legendEntry(QPainter& p, QPointF at, const QColor& colour, const QString& label,
                          double unit, Qt::PenStyle style = Qt::SolidLine, bool filled = false) {
  if (filled) {
    p.setPen(QPen(colour, 1.5 * unit));
    QColor fill = colour;
    fill.setAlpha(50);
    p.setBrush(fill);
    p.drawRect(QRectF(at.x(), at.y() - 5 * unit, 22 * unit, 10 * unit));
    p.setBrush(Qt::NoBrush);
  } else {
    p.setPen(QPen(colour, 2.5 * unit, style));
    p.drawLine(at, at + QPointF(22 * unit, 0));
  }
  p.setPen(kInk);
  const QFontMetricsF fm(p.font());
  p.drawText(at + QPointF(28 * unit, fm.ascent() / 2 - fm.descent() / 2), label);
  return 28 * unit + fm.horizontalAdvance(label) + 16 * unit;
}

}  // namespace turmell::report::chart
