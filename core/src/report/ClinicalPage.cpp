#include "ClinicalPage.h"

#include <cmath>

#include "ReportHtml.h"
#include "turmell/analysis/AnatomicalAngles.h"
#include "turmell/report/ReportDocument.h"

namespace turmell::report {
namespace {

using namespace html;
using analysis::ClinicalQuantity;

constexpr double kClinicalChartHeight_px = 96.0;
constexpr double kProgressChartHeight_px = 92.0;

QString image(const char* url, double height_px) {
  return QStringLiteral("<p style=\"margin: 0;\"><img src=\"%1\" width=\"%2\" height=\"%3\"></p>")
      .arg(QLatin1String(url))
      .arg(static_cast<int>(kBodyWidth_px))
      .arg(static_cast<int>(height_px));
}

QString flag(const ReportText& t, const std::optional<bool>& beyond) {
  if (!beyond) return QStringLiteral("—");
  if (*beyond)
    return QStringLiteral("<b style=\"color: %2;\">%1</b>")
        .arg(t(QT_TRANSLATE_NOOP("Report", "yes")), QLatin1String(kAlert));
  return t(QT_TRANSLATE_NOOP("Report", "no"));
}

QString changeCell(const ReportText& t, const analysis::VisitChange& c) {
  return valueCell(t, analysis::ClinicalValue{c.delta_deg, c.ci95_deg}, true);
}

QString lsiCell(const ReportText& t, const analysis::SymmetryRow& r) {
  if (!std::isfinite(r.lsi_percent)) return QStringLiteral("—");
  QString s = t.number(r.lsi_percent, 0) + QStringLiteral(" %");
  if (std::isfinite(r.lsiCi95_percent))
    s += QStringLiteral(" ± ") + t.number(r.lsiCi95_percent, 0) + QStringLiteral(" %");
  if (r.belowThreshold && *r.belowThreshold)
    s += QStringLiteral(" <b style=\"color: %2;\">&lt; %1 %</b>")
             .arg(t.number(analysis::kLsiThreshold_percent, 0), QLatin1String(kAlert));
  return s;
}

QString dateOf(const ReportText& t, const session::ProgressVisit& v) {
  return t.date(v.date.toLocalTime().date());
}

}  // namespace

std::optional<double> publishedMeanOf(ClinicalQuantity q) {
  for (const analysis::PublishedAngle& a : analysis::publishedAxisAngles())
    if (analysis::clinicalQuantityKey(q) == QLatin1String(a.key)) return a.mean_deg;
  return std::nullopt;
}

double romReferenceOf(ClinicalQuantity q) {
  const RomReference r = romReference();
  switch (q) {
    case ClinicalQuantity::Dorsiflexion:
      return r.dorsiflexion_deg;
    case ClinicalQuantity::Plantarflexion:
      return r.plantarflexion_deg;
    case ClinicalQuantity::Inversion:
      return r.inversion_deg;
    default:
      break;
  }
  return r.eversion_deg;
}

analysis::ClinicalSummary clinicalSummaryOf(const ReportData& d) {
  return session::clinicalSummaryOf(*d.result, d.session.side);
}

QSize clinicalChartSize() {
  return {static_cast<int>(3 * kBodyWidth_px), static_cast<int>(3 * kClinicalChartHeight_px)};
}

QSize progressChartSize() {
  return {static_cast<int>(3 * kBodyWidth_px), static_cast<int>(3 * kProgressChartHeight_px)};
}

QString clinicalSummarySection(const ReportText& t, const ReportData& d) {
  const analysis::ClinicalSummary s = clinicalSummaryOf(d);
  std::vector<analysis::SymmetryRow> symmetry;
  QString otherHeader;
  if (d.otherSide) {
    const analysis::ClinicalSummary o =
        session::clinicalSummaryOf(d.otherSide->result, d.otherSide->session.side);
    analysis::SymmetryOptions options;
    if (d.patient.involvedSide) options.involved = session::ankleSide(*d.patient.involvedSide);
    const bool left = d.session.side == storage::Side::Left;
    symmetry = analysis::compareSides(left ? s : o, left ? o : s, options);
    // The other side's date only when it was not measured on the same day.
    otherHeader = sideName(t, d.otherSide->session.side);
    const QDate otherDay = d.otherSide->session.startedAt.toLocalTime().date();
    if (otherDay != d.session.startedAt.toLocalTime().date())
      otherHeader += QStringLiteral(" (%1)").arg(t.date(otherDay));
  }
  QString h = heading(t(QT_TRANSLATE_NOOP("Report", "Clinical summary")));
  h += image(kClinicalUrl, kClinicalChartHeight_px);
  h += QStringLiteral("<div style=\"font-size: 7.5pt;\">");
  QStringList header{QString(), t(QT_TRANSLATE_NOOP("Report", "Measured ± 95 %")),
                     t(QT_TRANSLATE_NOOP("Report", "Reference"))};
  QString widths = QStringLiteral("40,22,38");
  if (!symmetry.empty()) {
    header << otherHeader << t(QT_TRANSLATE_NOOP("Report", "Left − right"))
           << t(QT_TRANSLATE_NOOP("Report", "Symmetry index³"));
    widths = QStringLiteral("30,13,11,14,12,20");
  }
  const int columns = static_cast<int>(header.size());
  h += tableStart(header, widths);
  for (std::size_t i = 0; i < analysis::kClinicalQuantities.size(); ++i) {
    const ClinicalQuantity q = analysis::kClinicalQuantities[i];
    if (i == 0)
      h += groupRow(t(QT_TRANSLATE_NOOP("Report", "Range of motion (clinical sense)")), columns);
    if (i == 4)
      h +=
          groupRow(t(QT_TRANSLATE_NOOP(
                       "Report",
                       "Axis angles (device frame, right-ankle convention: left ankles mirrored)")),
                   columns);
    QString reference;
    if (analysis::isRangeOfMotion(q)) {
      reference = deg(t, romReferenceOf(q), 0) + QStringLiteral(" (AAOS)¹");
    } else {
      reference = deg(t, publishedMeanOf(q), 0) + QStringLiteral(" ") +
                  t(QT_TRANSLATE_NOOP("Report", "(mean)²"));
    }
    QStringList cells{quantityName(t, q), QStringLiteral("<b>%1</b>").arg(valueCell(t, s[q])),
                      reference};
    if (!symmetry.empty()) {
      const analysis::SymmetryRow& r = symmetry[i];
      const bool thisLeft = d.session.side == storage::Side::Left;
      cells << valueCell(t, thisLeft ? r.right : r.left) << valueCell(t, r.difference, true)
            << lsiCell(t, r);
    }
    h += row(cells);
  }
  h += QStringLiteral("</table></div>");
  return h;
}

QString progressSection(const ReportText& t, const session::PatientProgress& p, std::size_t upTo) {
  QString h = heading(t(QT_TRANSLATE_NOOP("Report", "Progress over visits")));
  h += image(kProgressRomUrl, kProgressChartHeight_px);
  h += QStringLiteral("<div style=\"font-size: 7.5pt;\">") +
       changeTable(t, p, static_cast<int>(upTo), true) + QStringLiteral("</div>");
  h += repeatabilityNote(t, false);
  return h;
}

QString changeTable(const ReportText& t, const session::PatientProgress& p, int to, bool romOnly) {
  const auto at = [&](int i) -> const session::ProgressVisit& {
    return p.visits[static_cast<std::size_t>(i)];
  };
  const bool sinceFirst = to >= 2;
  QStringList header{
      QString(),
      t(QT_TRANSLATE_NOOP("Report", "Since %1 (previous visit)")).arg(dateOf(t, at(to - 1))),
      t(QT_TRANSLATE_NOOP("Report", "Beyond error"))};
  if (sinceFirst)
    header << t(QT_TRANSLATE_NOOP("Report", "Since %1 (first visit)")).arg(dateOf(t, at(0)))
           << t(QT_TRANSLATE_NOOP("Report", "Beyond error"));
  const QString widths =
      romOnly ? (sinceFirst ? QStringLiteral("20,25,15,25,15") : QStringLiteral("30,40,30"))
              : (sinceFirst ? QStringLiteral("32,20,14,20,14") : QStringLiteral("40,35,25"));
  QString h = tableStart(header, widths);
  for (const ClinicalQuantity q : analysis::kClinicalQuantities) {
    if (romOnly && !analysis::isRangeOfMotion(q)) continue;
    const analysis::VisitChange* previous = nullptr;
    const analysis::VisitChange* first = nullptr;
    for (const analysis::VisitChange& c : p.changes) {
      if (c.to != to || c.quantity != q) continue;
      if (c.from == to - 1) previous = &c;
      if (c.from == 0 && to >= 2) first = &c;
    }
    if (!previous && !first) continue;
    QStringList cells{quantityName(t, q), previous ? changeCell(t, *previous) : QStringLiteral("—"),
                      previous ? flag(t, previous->beyondError) : QStringLiteral("—")};
    if (sinceFirst)
      cells << (first ? changeCell(t, *first) : QStringLiteral("—"))
            << (first ? flag(t, first->beyondError) : QStringLiteral("—"));
    h += row(cells);
  }
  return h + QStringLiteral("</table>");
}

QString repeatabilityNote(const ReportText& t, bool withAngles) {
  return note(
      t(QT_TRANSLATE_NOOP(
            "Report",
            "Beyond error: the change is beyond measurement error, its 95 % interval excluding "
            "zero once a between-visit repeatability σ of %1° is added for each range-of-motion "
            "value. This repeatability is borrowed from goniometry (largest standard error of "
            "measurement of weight-bearing dorsiflexion in Konor et al. 2012, Int J Sports Phys "
            "Ther 7(3):279–287): the Turmell-Meter has no test-retest study of its own yet."))
          .arg(t.number(analysis::kDefaultRomRepeatability_deg, 1)) +
      (withAngles ? QLatin1Char(' ') +
                        t(QT_TRANSLATE_NOOP("Report",
                                            "The axis angles' changes are not flagged (—): no "
                                            "repeatability is known for them."))
                  : QString()));
}

QString symmetryTable(const ReportText& t, const std::vector<analysis::SymmetryRow>& rows) {
  QString h = tableStart(
      {QString(), t(QT_TRANSLATE_NOOP("Report", "Left")), t(QT_TRANSLATE_NOOP("Report", "Right")),
       t(QT_TRANSLATE_NOOP("Report", "Left − right")),
       t(QT_TRANSLATE_NOOP("Report", "Symmetry index³"))},
      QStringLiteral("28,16,16,16,24"));
  for (const analysis::SymmetryRow& r : rows)
    h += row({quantityName(t, r.quantity), valueCell(t, r.left), valueCell(t, r.right),
              valueCell(t, r.difference, true), lsiCell(t, r)});
  return h + QStringLiteral("</table>");
}

QString clinicalReferences(const ReportText& t, bool symmetry) {
  QStringList lines;
  lines << t(QT_TRANSLATE_NOOP(
      "Report",
      "¹ AAOS normal values (1965), as in Norkin and White, Measurement of Joint Motion (F. A. "
      "Davis); the AAOS inversion and eversion are the whole foot's."));
  lines << t(QT_TRANSLATE_NOOP("Report",
                               "² Mean of Isman and Inman 1969 (Bull Prosthet Res 11:97–129), "
                               "as the Turmell-Meter paper uses it; no spread published."));
  if (symmetry)
    lines << t(QT_TRANSLATE_NOOP(
        "Report",
        "³ Limb symmetry index, involved / uninvolved × 100 %; 90 % is the return-to-sport "
        "threshold after ACL reconstruction for strength and hop tests (Hamrin Senorski et al., "
        "Br J Sports Med 2025), not validated for ankle range of motion."));
  return note(lines.join(QLatin1Char(' ')));
}

}  // namespace turmell::report
