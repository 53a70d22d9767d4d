#include "ReportHtml.h"

#include <algorithm>
#include <cmath>

namespace turmell::report::html {

QString esc(const QString& s) { return s.toHtmlEscaped(); }

QString heading(const QString& text) {
  return QStringLiteral(
             "<h2 style=\"font-size: 11pt; color: %2; margin-top: 14px; margin-bottom: 5px;\">"
             "%1</h2>")
      .arg(esc(text), QLatin1String(kAccent));
}

QString note(const QString& text) {
  return QStringLiteral("<p style=\"font-size: 7.5pt; color: %2; margin-top: 3px;\">%1</p>")
      .arg(text, QLatin1String(kLabel));
}

QString tableStart(const QStringList& header, const QString& widths) {
  QString h = QStringLiteral(
      "<table width=\"100%\" cellspacing=\"0\" cellpadding=\"3\" style=\"border-collapse: "
      "collapse; border-color: #c8d3dd; border-style: solid; border-width: 0.5px;\">");
  if (!header.isEmpty()) {
    h += QStringLiteral("<thead><tr style=\"background-color: #e8eef4;\">");
    const QStringList w = widths.split(QLatin1Char(','), Qt::SkipEmptyParts);
    for (int i = 0; i < header.size(); ++i)
      h += QStringLiteral("<th align=\"left\"%2 style=\"font-size: 8pt; color: %3;\">%1</th>")
               .arg(esc(header[i]),
                    i < w.size() ? QStringLiteral(" width=\"%1%\"").arg(w[i]) : QString(),
                    QLatin1String(kAccent));
    h += QStringLiteral("</tr></thead>");
  }
  return h;
}

QString row(const QStringList& cells, bool firstIsLabel) {
  QString h = QStringLiteral("<tr>");
  for (int i = 0; i < cells.size(); ++i) {
    if (i == 0 && firstIsLabel)
      h += QStringLiteral("<td style=\"color: %2;\">%1</td>").arg(cells[i], QLatin1String(kLabel));
    else
      h += QStringLiteral("<td>%1</td>").arg(cells[i]);
  }
  return h + QStringLiteral("</tr>");
}

QString groupRow(const QString& title, int columns) {
  return QStringLiteral(
             "<tr><td colspan=\"%2\" style=\"color: %3; font-size: 8pt;\"><b>%1</b></td></tr>")
      .arg(esc(title))
      .arg(columns)
      .arg(QLatin1String(kAccent));
}

QString pageBreak() {
  return QStringLiteral("<p style=\"page-break-before: always; margin: 0;\"></p>");
}

QString deg(const ReportText& t, std::optional<double> v, int decimals) {
  return v && std::isfinite(*v) ? t.number(*v, decimals) + QStringLiteral("°")
                                : QStringLiteral("—");
}

QString mm(const ReportText& t, std::optional<double> v, int decimals) {
  return v && std::isfinite(*v) ? t.number(*v, decimals) + QStringLiteral(" mm")
                                : QStringLiteral("—");
}

QString pm(const QString& s) { return s == QLatin1String("—") ? s : QStringLiteral("± ") + s; }

QString valueCell(const ReportText& t, const analysis::ClinicalValue& v, bool signedValue) {
  if (!v.known()) return QStringLiteral("—");
  QString value = deg(t, v.value_deg);
  if (signedValue && t.number(v.value_deg, 1) != t.number(0.0, 1) && v.value_deg > 0)
    value.prepend(QLatin1Char('+'));
  return value + QLatin1Char(' ') + pm(deg(t, v.ci95_deg));
}

QString sideName(const ReportText& t, storage::Side s) {
  return s == storage::Side::Left ? t(QT_TRANSLATE_NOOP("Report", "left ankle"))
                                  : t(QT_TRANSLATE_NOOP("Report", "right ankle"));
}

QString kindName(const ReportText& t, storage::TrialKind k) {
  switch (k) {
    case storage::TrialKind::Flexion:
      return t(QT_TRANSLATE_NOOP("Report", "flexion"));
    case storage::TrialKind::Inversion:
      return t(QT_TRANSLATE_NOOP("Report", "inversion"));
    case storage::TrialKind::Neutral:
      break;
  }
  return t(QT_TRANSLATE_NOOP("Report", "neutral"));
}

QString quantityName(const ReportText& t, analysis::ClinicalQuantity q) {
  using analysis::ClinicalQuantity;
  switch (q) {
    case ClinicalQuantity::Dorsiflexion:
      return t(QT_TRANSLATE_NOOP("Report", "Dorsiflexion"));
    case ClinicalQuantity::Plantarflexion:
      return t(QT_TRANSLATE_NOOP("Report", "Plantarflexion"));
    case ClinicalQuantity::Inversion:
      return t(QT_TRANSLATE_NOOP("Report", "Inversion"));
    case ClinicalQuantity::Eversion:
      return t(QT_TRANSLATE_NOOP("Report", "Eversion"));
    case ClinicalQuantity::TcAboutX:
      return t(QT_TRANSLATE_NOOP("Report", "TC axis angle to the shank axis"));
    case ClinicalQuantity::TcAboutZ:
      return t(QT_TRANSLATE_NOOP("Report", "TC axis transverse-plane deviation"));
    case ClinicalQuantity::StAboutY:
      return t(QT_TRANSLATE_NOOP("Report", "ST axis inclination above the transverse plane"));
    case ClinicalQuantity::StAboutZ:
      break;
  }
  return t(QT_TRANSLATE_NOOP("Report", "ST axis medial deviation"));
}

QString quantityShortName(const ReportText& t, analysis::ClinicalQuantity q) {
  using analysis::ClinicalQuantity;
  switch (q) {
    case ClinicalQuantity::TcAboutX:
      return t(QT_TRANSLATE_NOOP("Report", "TC to shank"));
    case ClinicalQuantity::TcAboutZ:
      return t(QT_TRANSLATE_NOOP("Report", "TC deviation"));
    case ClinicalQuantity::StAboutY:
      return t(QT_TRANSLATE_NOOP("Report", "ST inclination"));
    case ClinicalQuantity::StAboutZ:
      return t(QT_TRANSLATE_NOOP("Report", "ST medial deviation"));
    default:
      break;
  }
  return quantityName(t, q);
}

QString documentHeader(const ReportOptions& options, const QString& title, const QString& subtitle,
                       const QString& dateLabel, const QString& date) {
  QString h = QStringLiteral(
      "<table width=\"100%\" cellspacing=\"0\" cellpadding=\"0\" style=\"border-collapse: "
      "collapse;\"><tr>");
  if (!options.logo.isNull()) {
    const double height = 46.0;
    const double width = height * options.logo.width() / std::max(1, options.logo.height());
    h += QStringLiteral(
             "<td width=\"%2\" valign=\"middle\"><img src=\"%1\" width=\"%2\" height=\"%3\"></td>"
             "<td width=\"10\"></td>")
             .arg(QLatin1String(kLogoUrl))
             .arg(static_cast<int>(width))
             .arg(static_cast<int>(height));
  }
  h += QStringLiteral("<td valign=\"middle\">");
  if (!options.clinicName.isEmpty())
    h += QStringLiteral("<p style=\"font-size: 10pt; color: %2; margin: 0;\"><b>%1</b></p>")
             .arg(esc(options.clinicName), QLatin1String(kLabel));
  h += QStringLiteral("<p style=\"font-size: 16pt; color: %2; margin: 0;\"><b>%1</b></p>")
           .arg(esc(title), QLatin1String(kAccent));
  h += QStringLiteral("<p style=\"font-size: 8pt; color: %2; margin: 0;\">%1</p></td>")
           .arg(esc(subtitle), QLatin1String(kLabel));
  h += QStringLiteral(
           "<td align=\"right\" valign=\"middle\" style=\"font-size: 8pt; color: %3;\">%1<br>"
           "<b style=\"font-size: 10pt; color: #222b33;\">%2</b></td></tr></table>")
           .arg(esc(dateLabel), date, QLatin1String(kLabel));
  h += QStringLiteral(
           "<table width=\"100%\" cellspacing=\"0\" cellpadding=\"0\"><tr><td "
           "style=\"background-color: %1; font-size: 2pt;\">&nbsp;</td></tr></table>")
           .arg(QLatin1String(kAccent));
  return h;
}

}  // namespace turmell::report::html
