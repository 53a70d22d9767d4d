#pragma once

#include <Eigen/Core>
#include <QDateTime>
#include <QLocale>
#include <QString>
#include <cmath>

#include "turmell/model/LocalFormat.h"

// How the views write numbers, dates and chart ticks for the user (header-only).
namespace turmell::ui {

// `value` with `decimals` places in the locale's notation (decimal comma in Spanish), never
// as a negative zero: a value that rounds to zero is written "0.0", not "-0.0". Not finite: "—".
inline QString formatNumber(double value, int decimals, const QLocale& locale = QLocale()) {
  if (!std::isfinite(value)) return QStringLiteral("—");
  const QString text = locale.toString(value, 'f', decimals);
  const QString zero = locale.toString(0.0, 'f', decimals);
  const QString minus = locale.negativeSign();
  if (text.startsWith(minus) && text.mid(minus.size()) == zero) return zero;
  return text;
}

// A vector "(x, y, z)" with `decimals` places. With a decimal comma (Spanish) "(1,5, 2,0, 3,5)"
// would be ambiguous: the components are then separated by "; ".
inline QString formatVector(const Eigen::Vector3d& v, int decimals,
                            const QLocale& locale = QLocale()) {
  const QString sep =
      locale.decimalPoint() == QLatin1String(",") ? QStringLiteral("; ") : QStringLiteral(", ");
  return QStringLiteral("(%1%4%2%4%3)")
      .arg(formatNumber(v.x(), decimals, locale), formatNumber(v.y(), decimals, locale),
           formatNumber(v.z(), decimals, locale), sep);
}

// A stored instant (UTC or any time spec) in the user's local time, in the locale's short
// format; empty for an invalid date.
inline QString formatLocalDateTime(const QDateTime& when, const QLocale& locale = QLocale()) {
  return model::localDateTime(when, locale);
}

// A day in the locale's short format with a four-digit year (the Spanish short format's "26"
// could be any century on a patient's record); empty for an invalid date.
inline QString formatDate(const QDate& day, const QLocale& locale = QLocale()) {
  return model::localDate(day, locale);
}

// The tick spacing of an axis spanning `span` with about `targetTicks` intervals: 1, 2 or 5
// times a power of ten, the smallest such step that needs at most `targetTicks` intervals.
inline double niceTickStep(double span, int targetTicks) {
  if (!(span > 0.0) || !std::isfinite(span) || targetTicks < 1) return 1.0;
  const double raw = span / targetTicks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw * (1.0 - 1e-9)) return m * p;
  }
  return 10.0 * p;
}

// The decimals a tick label needs so that labels `step` apart differ (0 for steps ≥ 1).
inline int tickDecimals(double step) {
  if (!(step > 0.0) || step >= 1.0) return 0;
  return static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
}

}  // namespace turmell::ui
