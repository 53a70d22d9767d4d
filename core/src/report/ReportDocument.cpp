#include "turmell/report/ReportDocument.h"

#include <QAbstractTextDocumentLayout>
#include <QFont>
#include <QTextCursor>
#include <QTextDocument>
#include <QUrl>
#include <cmath>

#include "ClinicalPage.h"
#include "ReportHtml.h"
#include "ReportSections.h"
#include "turmell/report/ReportCharts.h"

namespace turmell::report {
namespace {

using namespace html;

constexpr double kFigureAspect = 0.7;  // height / width of the two pictures

QString sexName(const ReportText& t, storage::Sex s) {
  switch (s) {
    case storage::Sex::Female:
      return t(QT_TRANSLATE_NOOP("Report", "female"));
    case storage::Sex::Male:
      return t(QT_TRANSLATE_NOOP("Report", "male"));
    case storage::Sex::Other:
      return t(QT_TRANSLATE_NOOP("Report", "other"));
    case storage::Sex::Unknown:
      break;
  }
  return t(QT_TRANSLATE_NOOP("Report", "not recorded"));
}

QString methodName(const ReportText& t, const QString& method) {
  if (method == QLatin1String("poe"))
    return t(QT_TRANSLATE_NOOP("Report", "two-axis product-of-exponentials fit of all samples"));
  if (method == QLatin1String("circles"))
    return t(QT_TRANSLATE_NOOP("Report", "circle fits of the vertex trajectories"));
  return esc(method);
}

Eigen::Matrix<double, 6, 1> pluckerOf(const storage::AxisResult& a) {
  if (a.plucker) return *a.plucker;
  const Eigen::Vector3d d = a.direction.normalized();
  Eigen::Matrix<double, 6, 1> v;
  v << d, a.point_mm.cross(d);
  return v;
}

QString identifiability(const ReportText& t, const storage::AxisResult& a) {
  if (!a.identifiable) return t(QT_TRANSLATE_NOOP("Report", "not assessed"));
  if (*a.identifiable)
    return QStringLiteral("<b>%1</b>").arg(t(QT_TRANSLATE_NOOP("Report", "identifiable")));
  QString s = QStringLiteral("<b style=\"color: #b03a2e;\">%1</b>")
                  .arg(t(QT_TRANSLATE_NOOP("Report", "not identifiable")));
  if (!a.reason.isEmpty()) s += QStringLiteral(": ") + esc(a.reason);
  return s;
}

QString axesSection(const ReportText& t, const storage::Result& r) {
  QString h = heading(t(QT_TRANSLATE_NOOP("Report", "Joint axes")));
  h += tableStart({QString(), t(QT_TRANSLATE_NOOP("Report", "Talocrural axis (TC)")),
                   t(QT_TRANSLATE_NOOP("Report", "Subtalar axis (ST)"))},
                  QStringLiteral("32,34,34"));
  const auto pT = pluckerOf(r.tc), pS = pluckerOf(r.st);
  const Eigen::Vector3d dT = r.tc.direction, dS = r.st.direction;
  h += row({t(QT_TRANSLATE_NOOP("Report", "Direction ω (x, y, z)")),
            t.vector(dT.x(), dT.y(), dT.z(), 3), t.vector(dS.x(), dS.y(), dS.z(), 3)});
  auto point = [&](const storage::AxisResult& a) {
    QString s = t.vector(a.point_mm.x(), a.point_mm.y(), a.point_mm.z(), 1) + QStringLiteral(" mm");
    if (a.sagittalPointValid && !*a.sagittalPointValid)
      s += QStringLiteral(" (%1)").arg(
          t(QT_TRANSLATE_NOOP("Report", "axis nearly parallel to the sagittal plane")));
    return s;
  };
  h += row(
      {t(QT_TRANSLATE_NOOP("Report", "Sagittal point, plane y = 0")), point(r.tc), point(r.st)});
  h += row({t(QT_TRANSLATE_NOOP("Report", "Plücker moment m = p × ω")),
            t.vector(pT[3], pT[4], pT[5], 1) + QStringLiteral(" mm"),
            t.vector(pS[3], pS[4], pS[5], 1) + QStringLiteral(" mm")});
  h += row({t(QT_TRANSLATE_NOOP("Report", "95 % confidence, direction")),
            pm(deg(t, r.tc.directionCi95_deg)), pm(deg(t, r.st.directionCi95_deg))});
  h += row({t(QT_TRANSLATE_NOOP("Report", "95 % confidence, sagittal point")),
            pm(mm(t, r.tc.pointCi95_mm)), pm(mm(t, r.st.pointCi95_mm))});
  h += row({t(QT_TRANSLATE_NOOP("Report", "Motion about the axis (span)")), deg(t, r.tc.range_deg),
            deg(t, r.st.range_deg)});
  h += row({t(QT_TRANSLATE_NOOP("Report", "Identifiability")), identifiability(t, r.tc),
            identifiability(t, r.st)});
  h += QStringLiteral("</table>");
  h += QStringLiteral("<p style=\"font-size: 7.5pt; color: %2; margin-top: 3px;\">%1</p>")
           .arg(t(QT_TRANSLATE_NOOP(
                    "Report",
                    "Device base frame, millimetres: z up from the base plate, y = 0 the "
                    "sagittal plane. The Plücker coordinates of each axis are (ω : m). The "
                    "confidence is the half-angle of the cone around ω and the radius of the disc "
                    "around the sagittal point holding the true values with 95 % probability.")),
                QLatin1String(kLabel));
  return h;
}

QString figuresSection(const ReportText& t) {
  const double w = (kBodyWidth_px - 16) / 2;
  const double hgt = w * kFigureAspect;
  // A figure is never parted from its caption.
  QString h = heading(t(QT_TRANSLATE_NOOP("Report", "Movement chart and device view")));
  h += QStringLiteral(
           "<table width=\"100%\" cellspacing=\"0\" cellpadding=\"2\"><tr>"
           "<td width=\"50%\" align=\"center\"><img src=\"%1\" width=\"%3\" height=\"%4\"></td>"
           "<td width=\"50%\" align=\"center\"><img src=\"%2\" width=\"%3\" height=\"%4\"></td>"
           "</tr><tr>"
           "<td style=\"font-size: 7.5pt; color: %7;\">%5</td>"
           "<td style=\"font-size: 7.5pt; color: %7;\">%6</td></tr></table>")
           .arg(QLatin1String(kManifoldUrl), QLatin1String(kSnapshotUrl))
           .arg(static_cast<int>(w))
           .arg(static_cast<int>(hgt))
           .arg(t(QT_TRANSLATE_NOOP(
                    "Report",
                    "Manifold chart (θ1, θ2): the region the analysed samples visited, each "
                    "trial's trajectory, and the stored range of motion (dashed).")),
                t(QT_TRANSLATE_NOOP(
                    "Report",
                    "Device and ankle model, orthographic view: wire exits of modules A, B and "
                    "C, the platform at the neutral pose, the TC and ST axes and the vertex "
                    "trajectories.")),
                QLatin1String(kLabel));
  return h;
}

QString comparisonSection(const ReportText& t, const ReportData& d) {
  const storage::Result& r = *d.result;
  const OtherSide& o = *d.otherSide;
  QString h = heading(t(QT_TRANSLATE_NOOP("Report", "Left and right, stored values")));
  const QString thisSide = sideName(t, d.session.side);
  const QString otherSide =
      sideName(t, o.session.side) + QStringLiteral(" (%1 %2, %3)")
                                        .arg(t(QT_TRANSLATE_NOOP("Report", "session")))
                                        .arg(o.session.id)
                                        .arg(t.date(o.session.startedAt.toLocalTime().date()));
  h += tableStart({QString(), thisSide, otherSide, t(QT_TRANSLATE_NOOP("Report", "Difference"))},
                  QStringLiteral("28,24,30,18"));
  auto rom = [&](const char* name, std::optional<double> a, std::optional<double> b) {
    const QString diff = a && b ? t.number(*a - *b, 1) + QStringLiteral("°") : QStringLiteral("—");
    h += row({t(name), deg(t, a), deg(t, b), diff});
  };
  rom(QT_TRANSLATE_NOOP("Report", "Dorsiflexion"), r.dorsiflexion_deg, o.result.dorsiflexion_deg);
  rom(QT_TRANSLATE_NOOP("Report", "Plantarflexion"), r.plantarflexion_deg,
      o.result.plantarflexion_deg);
  rom(QT_TRANSLATE_NOOP("Report", "Inversion"), r.inversion_deg, o.result.inversion_deg);
  rom(QT_TRANSLATE_NOOP("Report", "Eversion"), r.eversion_deg, o.result.eversion_deg);
  auto dir = [&](const char* name, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    h += row({t(name), t.vector(a.x(), a.y(), a.z(), 3), t.vector(b.x(), b.y(), b.z(), 3),
              QStringLiteral("—")});
  };
  dir(QT_TRANSLATE_NOOP("Report", "TC direction"), r.tc.direction, o.result.tc.direction);
  dir(QT_TRANSLATE_NOOP("Report", "ST direction"), r.st.direction, o.result.st.direction);
  h += QStringLiteral("</table>");
  h += note(t(QT_TRANSLATE_NOOP(
      "Report",
      "Both fits' stored numbers, not mirrored: device base frame, the range of motion in the "
      "senses of the fitted axes. Page 1 compares the sides in the clinical convention.")));
  return h;
}

QString notesSection(const ReportText& t, const ReportData& d) {
  QStringList notes;
  if (!d.session.notes.trimmed().isEmpty()) notes << esc(d.session.notes.trimmed());
  int n = 0;
  for (const TrialReport& tr : d.trials) {
    ++n;
    if (tr.trial.notes.trimmed().isEmpty()) continue;
    notes << QStringLiteral("%1 %2 (%3): %4")
                 .arg(t(QT_TRANSLATE_NOOP("Report", "Trial")))
                 .arg(n)
                 .arg(kindName(t, tr.trial.kind), esc(tr.trial.notes.trimmed()));
  }
  QString h = heading(t(QT_TRANSLATE_NOOP("Report", "Notes")));
  if (notes.isEmpty())
    return h + QStringLiteral("<p>%1</p>").arg(t(QT_TRANSLATE_NOOP("Report", "No notes.")));
  return h + QStringLiteral("<p>%1</p>").arg(notes.join(QStringLiteral("<br>")));
}

QString methodSection(const ReportText& t, const ReportData& d) {
  QString h = heading(t(QT_TRANSLATE_NOOP("Report", "Method and software")));
  QStringList lines;
  if (d.result) {
    const storage::Result& r = *d.result;
    QString m =
        t(QT_TRANSLATE_NOOP("Report", "Axes and range of motion: %1")).arg(methodName(t, r.method));
    if (r.neutralSamples && r.flexionSamples && r.inversionSamples)
      m += QStringLiteral(", ") +
           t(QT_TRANSLATE_NOOP("Report", "%1 neutral, %2 flexion and %3 inversion poses"))
               .arg(*r.neutralSamples)
               .arg(*r.flexionSamples)
               .arg(*r.inversionSamples);
    lines << m + QLatin1Char('.');
    QStringList fit;
    if (r.rms_mm)
      fit << t(QT_TRANSLATE_NOOP("Report", "RMS residual %1 mm")).arg(t.number(*r.rms_mm, 2));
    if (r.sigma_mm)
      fit << t(QT_TRANSLATE_NOOP("Report", "noise σ %1 mm per coordinate"))
                 .arg(t.number(*r.sigma_mm, 2));
    if (r.solver) {
      fit << (r.solver->converged
                  ? t(QT_TRANSLATE_NOOP("Report", "solver converged in %1 iterations"))
                        .arg(r.solver->iterations)
                  : t(QT_TRANSLATE_NOOP("Report", "solver did not converge (%1 iterations)"))
                        .arg(r.solver->iterations));
      if (r.solver->startsTried > 0)
        fit << t(QT_TRANSLATE_NOOP("Report", "best of %1 deterministic starts"))
                   .arg(r.solver->startsTried);
    }
    if (!fit.isEmpty()) {
      QString sentence = fit.join(QStringLiteral(", ")) + QLatin1Char('.');
      sentence[0] = sentence[0].toUpper();
      lines << sentence;
    }
    lines << t(QT_TRANSLATE_NOOP("Report",
                                 "The 95 % confidences follow from the covariance of the fit. An "
                                 "axis is identifiable when the motion about it spans enough "
                                 "range and both confidences are within their limits."));
    lines << t(QT_TRANSLATE_NOOP("Report", "Result %1, computed %2 by Turmell %3."))
                 .arg(r.id)
                 .arg(t.dateTime(r.computedAt), esc(r.softwareVersion));
    lines << t(QT_TRANSLATE_NOOP("Report",
                                 "The numbers are the stored result of the session; 'turmell-cli "
                                 "fit' of the session's exported poses reproduces them."));
  }
  lines << t(QT_TRANSLATE_NOOP("Report", "Report written %1 by Turmell %2."))
               .arg(t.dateTime(d.generatedAt), esc(d.softwareVersion));
  return h + QStringLiteral("<p style=\"font-size: 8pt;\">%1</p>")
                 .arg(lines.join(QStringLiteral("<br>")));
}

}  // namespace

RomReference romReference() { return RomReference{20.0, 50.0, 35.0, 15.0}; }

ReportContent buildReport(const ReportData& d, const ReportOptions& options) {
  const ReportText t(options.language);
  ReportContent c;
  c.language = options.language;
  c.logo = options.logo;
  c.title = t(QT_TRANSLATE_NOOP("Report", "Ankle axis report")) + QStringLiteral(" — ") +
            d.patient.name + QStringLiteral(" (") + d.patient.identifier + QStringLiteral("), ") +
            sideName(t, d.session.side);
  c.footer =
      QStringLiteral("%1 · %2 (%3) · %4 %5 · %6")
          .arg(t(QT_TRANSLATE_NOOP("Report", "Turmell-Meter ankle axis report")), d.patient.name,
               d.patient.identifier, t(QT_TRANSLATE_NOOP("Report", "session")))
          .arg(d.session.id)
          .arg(t.dateTime(d.generatedAt));
  // A report of the simulated device says so in its title.
  const QString simulated =
      t(QT_TRANSLATE_NOOP("Report", "SIMULATED DEVICE — not a patient measurement"));
  if (d.simulated) {
    c.title += QStringLiteral(" — ") + simulated;
    c.pageMark = simulated;
  }

  QString h = QStringLiteral("<html><body style=\"font-size: 8.5pt; color: #222b33;\">");

  h +=
      documentHeader(options, t(QT_TRANSLATE_NOOP("Report", "Ankle axis report")),
                     t(QT_TRANSLATE_NOOP(
                         "Report", "Talocrural and subtalar axes measured with the Turmell-Meter")),
                     t(QT_TRANSLATE_NOOP("Report", "Session date")),
                     t.date(d.session.startedAt.toLocalTime().date()));

  // Patient and session.
  h += heading(t(QT_TRANSLATE_NOOP("Report", "Patient and session")));
  const storage::Patient& p = d.patient;
  QString body;
  if (p.height_mm) body += t.number(*p.height_mm / 10.0, 0) + QStringLiteral(" cm");
  if (p.weight_kg)
    body += (body.isEmpty() ? QString() : QStringLiteral(", ")) + t.number(*p.weight_kg, 1) +
            QStringLiteral(" kg");
  if (body.isEmpty()) body = QStringLiteral("—");
  QString calibration = t(QT_TRANSLATE_NOOP("Report", "none — captured without a calibration"));
  if (d.calibratedAt) {
    calibration = t.dateTime(*d.calibratedAt);
    const qint64 days = d.calibratedAt->daysTo(d.session.startedAt);
    if (days >= 0)
      calibration += QStringLiteral(" (") +
                     t(QT_TRANSLATE_NOOP("Report", "%1 days before the session")).arg(days) +
                     QLatin1Char(')');
  }
  auto value = [](const QString& s) {
    return s.isEmpty() ? QStringLiteral("—") : s.toHtmlEscaped();
  };
  h += tableStart({}, {});
  auto pair = [&](const char* l1, const QString& v1, const char* l2, const QString& v2) {
    h += QStringLiteral(
             "<tr><td width=\"17%\" style=\"color: %5;\">%1</td><td width=\"31%\">%2</td>"
             "<td width=\"15%\" style=\"color: %5;\">%3</td><td width=\"37%\">%4</td></tr>")
             .arg(t(l1), v1, t(l2), v2, QLatin1String(kLabel));
  };
  pair(QT_TRANSLATE_NOOP("Report", "Patient"), QStringLiteral("<b>%1</b>").arg(value(p.name)),
       QT_TRANSLATE_NOOP("Report", "Session"),
       QStringLiteral("%1, %2").arg(d.session.id).arg(t.dateTime(d.session.startedAt)));
  pair(QT_TRANSLATE_NOOP("Report", "Record number"), value(p.identifier),
       QT_TRANSLATE_NOOP("Report", "Side"),
       QStringLiteral("<b>%1</b>").arg(sideName(t, d.session.side)));
  // The malleoli registration: without it the axes have no anatomical start and the report
  // says so (issue 15: capture without a registration is confirmed by the examiner).
  const QString registration =
      d.registration ? t(QT_TRANSLATE_NOOP("Report", "malleoli marked %1"))
                           .arg(t.dateTime(d.registration->registeredAt))
                     : t(QT_TRANSLATE_NOOP("Report", "none — captured without a registration"));
  const QString involved = p.involvedSide ? sideName(t, *p.involvedSide)
                                          : t(QT_TRANSLATE_NOOP("Report", "not recorded"));
  pair(QT_TRANSLATE_NOOP("Report", "Date of birth"), t.date(p.birthDate),
       QT_TRANSLATE_NOOP("Report", "Involved side"), involved);
  pair(QT_TRANSLATE_NOOP("Report", "Sex"), sexName(t, p.sex),
       QT_TRANSLATE_NOOP("Report", "Examiner"), value(d.examiner));
  pair(QT_TRANSLATE_NOOP("Report", "Height, weight"), body, QT_TRANSLATE_NOOP("Report", "Device"),
       value(d.deviceSerial));
  if (!p.diagnosis.isEmpty())
    h += QStringLiteral(
             "<tr><td width=\"17%\" style=\"color: %3;\">%1</td><td colspan=\"3\">%2</td></tr>")
             .arg(t(QT_TRANSLATE_NOOP("Report", "Diagnosis")), value(p.diagnosis),
                  QLatin1String(kLabel));
  h += QStringLiteral("</table>");

  // Page 1: the clinical summary (and the progress when earlier visits exist); then the
  // technical pages.
  if (!d.result) {
    h += heading(t(QT_TRANSLATE_NOOP("Report", "Clinical summary")));
    h += QStringLiteral("<p><b>%1</b></p>")
             .arg(t(QT_TRANSLATE_NOOP("Report",
                                      "No stored result: the session has not been analysed.")));
  } else {
    h += clinicalSummarySection(t, d);
    if (d.progress) h += progressSection(t, *d.progress, d.progress->visits.size() - 1);
    h += clinicalReferences(t, d.otherSide.has_value());
  }
  h += pageBreak();
  h += QStringLiteral("<p style=\"font-size: 14pt; color: %2; margin: 0;\"><b>%1</b></p>")
           .arg(esc(t(QT_TRANSLATE_NOOP("Report", "Technical details"))), QLatin1String(kAccent));
  h += tableStart({}, {});
  pair(QT_TRANSLATE_NOOP("Report", "Calibration"), calibration,
       QT_TRANSLATE_NOOP("Report", "Registration"), registration);
  h += QStringLiteral("</table>");
  if (d.result) {
    h += axesSection(t, *d.result);
    h += note(sections::imuCheckLine(t, d));
    h += note(t(QT_TRANSLATE_NOOP(
        "Report",
        "Dorsiflexion and plantarflexion are the extremes of the rotation θ1 about "
        "the TC axis, inversion and eversion those of θ2 about the ST axis, from the "
        "neutral pose of the session. ¹ Normal values of the American Academy of "
        "Orthopaedic Surgeons (Joint Motion: Method of Measuring and Recording, "
        "AAOS, 1965), as given in C. C. Norkin and D. J. White, Measurement of Joint "
        "Motion: A Guide to Goniometry (F. A. Davis). The AAOS inversion and "
        "eversion values are those of the whole foot (subtalar and midtarsal "
        "joints); compare them with the subtalar rotation measured here with "
        "care.")));
  }
  h += figuresSection(t);
  if (d.result && d.otherSide) h += comparisonSection(t, d);
  h += sections::trialsSection(t, d);
  h += notesSection(t, d);
  h += methodSection(t, d);
  h += QStringLiteral("</body></html>");
  c.html = h;

  // The pictures, at three times their size in the document for print.
  const QSize size(static_cast<int>(3 * (kBodyWidth_px - 16) / 2),
                   static_cast<int>(3 * (kBodyWidth_px - 16) / 2 * kFigureAspect));
  c.manifold = renderManifoldChart(d, t, size);
  c.snapshot = options.snapshot.isNull() ? renderSnapshot(d, t, size) : options.snapshot;
  if (d.result) c.clinical = renderClinicalChart(clinicalSummaryOf(d), t, clinicalChartSize());
  if (d.progress)
    c.progressRom = renderProgressChart(
        *d.progress, std::span(analysis::kClinicalQuantities).first<4>(), t, progressChartSize());
  return c;
}

QTextDocument* makeDocument(const ReportContent& content, QObject* parent) {
  auto* doc = new QTextDocument(parent);
  QFont base(QStringLiteral("DejaVu Sans"));
  base.setPointSizeF(8.5);
  doc->setDefaultFont(base);
  doc->setDocumentMargin(0);
  if (!content.logo.isNull())
    doc->addResource(QTextDocument::ImageResource, QUrl(QLatin1String(kLogoUrl)), content.logo);
  for (const auto& [url, image] :
       {std::pair{kManifoldUrl, &content.manifold}, std::pair{kSnapshotUrl, &content.snapshot},
        std::pair{kClinicalUrl, &content.clinical},
        std::pair{kProgressRomUrl, &content.progressRom},
        std::pair{kProgressAnglesUrl, &content.progressAngles}})
    if (!image->isNull())
      doc->addResource(QTextDocument::ImageResource, QUrl(QLatin1String(url)), *image);
  doc->setHtml(content.html);
  // After setHtml, which sets the title from the HTML's (none) and so cleared an earlier one.
  doc->setMetaInformation(QTextDocument::DocumentTitle, content.title);
  // Any letter spacing turns ligatures off: "fi" stays two letters, so the PDF's text is
  // searchable and copyable as written ("identifiable", not "identi\ufb01able").
  QTextCharFormat spacing;
  spacing.setFontLetterSpacingType(QFont::AbsoluteSpacing);
  spacing.setFontLetterSpacing(1.0 / 64);  // the smallest step of QFixed
  QTextCursor all(doc);
  all.select(QTextCursor::Document);
  all.mergeCharFormat(spacing);
  doc->setTextWidth(kBodyWidth_px);
  return doc;
}

}  // namespace turmell::report
