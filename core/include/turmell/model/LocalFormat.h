#pragma once

#include <QDate>
#include <QDateTime>
#include <QLocale>
#include <QString>

// Dates and instants as the user reads them: the locale's short format, but always with a
// four-digit year (the Spanish short format's "26" could be any century on a patient's record),
// and stored instants (UTC) in the user's local time. Shared by the item models and the GUI
// (ui/NumberFormat.h).
namespace turmell::model {

// The locale's short date (or date and time) format with "yy" made "yyyy".
inline QString withFourDigitYear(QString format) {
  if (!format.contains(QLatin1String("yyyy")))
    format.replace(QLatin1String("yy"), QLatin1String("yyyy"));
  return format;
}

// "12/04/1988" (es), "4/12/1988" (en_US); empty for an invalid date.
inline QString localDate(const QDate& day, const QLocale& locale = QLocale()) {
  if (!day.isValid()) return {};
  return locale.toString(day, withFourDigitYear(locale.dateFormat(QLocale::ShortFormat)));
}

// A stored instant in local time: "21/12/2026 9:05" (es); empty for an invalid one.
inline QString localDateTime(const QDateTime& when, const QLocale& locale = QLocale()) {
  if (!when.isValid()) return {};
  return locale.toString(when.toLocalTime(),
                         withFourDigitYear(locale.dateTimeFormat(QLocale::ShortFormat)));
}

}  // namespace turmell::model
