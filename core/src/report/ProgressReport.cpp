#include "turmell/report/ProgressReport.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <set>

#include "AuditedExport.h"
#include "ClinicalPage.h"
#include "ReportHtml.h"
#include "ReportLog.h"
#include "turmell/Version.h"
#include "turmell/report/ReportCharts.h"
#include "turmell/session/DeviceCalibration.h"

namespace turmell::report {
namespace {

using namespace html;
using analysis::ClinicalQuantity;

QString dateOf(const ReportText& t, const QDateTime& d) { return t.date(d.toLocalTime().date()); }

// The visits of `p` with the quantities `qs` (a table of date, session and values).
QString visitsTable(const ReportText& t, const session::PatientProgress& p,
                    std::span<const ClinicalQuantity> qs) {
  QStringList header{t(QT_TRANSLATE_NOOP("Report", "Date")),
                     t(QT_TRANSLATE_NOOP("Report", "Session"))};
  for (const ClinicalQuantity q : qs) header << quantityShortName(t, q);
  QString h = tableStart(header, QStringLiteral("14,10,19,19,19,19"));
  for (const session::ProgressVisit& v : p.visits) {
    QStringList cells{dateOf(t, v.date), QString::number(v.sessionId)};
    for (const ClinicalQuantity q : qs) cells << valueCell(t, v.clinical[q]);
    h += row(cells, false);
  }
  return h + QStringLiteral("</table>");
}

QString subheading(const QString& text) {
  return QStringLiteral(
             "<p style=\"font-size: 9pt; margin-top: 8px; margin-bottom: 3px;\"><b>%1</b></p>")
      .arg(esc(text));
}

QString chart(const char* url, double height_px) {
  return QStringLiteral("<p style=\"margin: 0;\"><img src=\"%1\" width=\"%2\" height=\"%3\"></p>")
      .arg(QLatin1String(url))
      .arg(static_cast<int>(kBodyWidth_px))
      .arg(static_cast<int>(height_px));
}

}  // namespace

std::optional<ProgressReportData> loadProgressReportData(
    storage::ClinicalRecords& records, qint64 patientId, storage::Side side, QString* error,
    const analysis::Repeatability& repeatability) {
  auto fail = [&](const QString& message) -> std::optional<ProgressReportData> {
    if (error) *error = message;
    qCWarning(lcReport) << message;
    return std::nullopt;
  };
  session::ProgressOptions options;
  options.side = side;
  options.repeatability = repeatability;
  ProgressReportData d;
  d.progress = session::patientProgress(records, patientId, options);
  if (!d.progress.ok()) return fail(d.progress.error);
  d.patient = d.progress.patient;
  d.side = d.progress.side;
  d.softwareVersion = QString::fromLatin1(kVersion);
  d.generatedAt = QDateTime::currentDateTimeUtc();
  std::set<qint64> devices;
  for (const session::ProgressVisit& v : d.progress.visits)
    if (const auto s = records.session(v.sessionId); s && s->deviceId) devices.insert(*s->deviceId);
  for (const storage::Device& dev : records.devices())
    if (devices.count(dev.id) && session::isSimulatedSerial(dev.serial)) d.simulated = true;
  return d;
}

ReportContent buildProgressReport(const ProgressReportData& d, const ReportOptions& options) {
  const ReportText t(options.language);
  const session::PatientProgress& p = d.progress;
  ReportContent c;
  c.language = options.language;
  c.logo = options.logo;
  const QString name = t(QT_TRANSLATE_NOOP("Report", "Progress report"));
  c.title = name + QStringLiteral(" — ") + d.patient.name + QStringLiteral(" (") +
            d.patient.identifier + QStringLiteral("), ") + sideName(t, d.side);
  c.footer =
      QStringLiteral("%1 · %2 (%3) · %4 · %5")
          .arg(t(QT_TRANSLATE_NOOP("Report", "Turmell-Meter progress report")), d.patient.name,
               d.patient.identifier, sideName(t, d.side), t.dateTime(d.generatedAt));
  if (d.simulated) {
    const QString simulated =
        t(QT_TRANSLATE_NOOP("Report", "SIMULATED DEVICE — not a patient measurement"));
    c.title += QStringLiteral(" — ") + simulated;
    c.pageMark = simulated;
  }
  const QString period = p.visits.empty()
                             ? QStringLiteral("—")
                             : dateOf(t, p.visits.front().date) + QStringLiteral(" – ") +
                                   dateOf(t, p.visits.back().date);

  QString h = QStringLiteral("<html><body style=\"font-size: 8.5pt; color: #222b33;\">");
  h += documentHeader(options, name,
                      t(QT_TRANSLATE_NOOP("Report",
                                          "Range of motion and axis angles of one ankle over "
                                          "visits, measured with the Turmell-Meter")),
                      t(QT_TRANSLATE_NOOP("Report", "Visits")), period);

  h += heading(t(QT_TRANSLATE_NOOP("Report", "Patient")));
  h += tableStart({}, {});
  const QString involved = d.patient.involvedSide ? sideName(t, *d.patient.involvedSide)
                                                  : t(QT_TRANSLATE_NOOP("Report", "not recorded"));
  auto pair = [&](const QString& l1, const QString& v1, const QString& l2, const QString& v2) {
    h += QStringLiteral(
             "<tr><td width=\"17%\" style=\"color: %5;\">%1</td><td width=\"33%\">%2</td>"
             "<td width=\"17%\" style=\"color: %5;\">%3</td><td width=\"33%\">%4</td></tr>")
             .arg(l1, v1, l2, v2, QLatin1String(kLabel));
  };
  pair(t(QT_TRANSLATE_NOOP("Report", "Patient")),
       QStringLiteral("<b>%1</b>").arg(esc(d.patient.name)), t(QT_TRANSLATE_NOOP("Report", "Side")),
       QStringLiteral("<b>%1</b>").arg(sideName(t, d.side)));
  pair(t(QT_TRANSLATE_NOOP("Report", "Record number")), esc(d.patient.identifier),
       t(QT_TRANSLATE_NOOP("Report", "Involved side")), involved);
  pair(t(QT_TRANSLATE_NOOP("Report", "Date of birth")), t.date(d.patient.birthDate),
       t(QT_TRANSLATE_NOOP("Report", "Visits")), QString::number(p.visits.size()));
  if (!d.patient.diagnosis.isEmpty())
    h += QStringLiteral(
             "<tr><td width=\"17%\" style=\"color: %3;\">%1</td><td colspan=\"3\">%2</td></tr>")
             .arg(t(QT_TRANSLATE_NOOP("Report", "Diagnosis")), esc(d.patient.diagnosis),
                  QLatin1String(kLabel));
  h += QStringLiteral("</table>");

  const std::span<const ClinicalQuantity> all(analysis::kClinicalQuantities);
  h += heading(t(QT_TRANSLATE_NOOP("Report", "Range of motion over visits")));
  h += chart(kProgressRomUrl, progressChartSize().height() / 3.0);
  h += visitsTable(t, p, all.first<4>());
  h += heading(t(QT_TRANSLATE_NOOP("Report", "Axis angles over visits")));
  h += chart(kProgressAnglesUrl, progressChartSize().height() / 3.0);
  h += visitsTable(t, p, all.last<4>());
  h += note(t(QT_TRANSLATE_NOOP(
      "Report",
      "Degrees, each value with its 95 % interval. Range of motion in the clinical sense of the "
      "ankle; axis angles in the device frame in the right-ankle convention (left ankles "
      "mirrored): TC to shank, the TC axis angle to the shank axis; TC deviation, its "
      "transverse-plane deviation; ST inclination, the ST axis inclination above the transverse "
      "plane; ST medial deviation.")));

  h += heading(t(QT_TRANSLATE_NOOP("Report", "Changes between visits")));
  if (p.visits.size() < 2)
    h += QStringLiteral("<p>%1</p>")
             .arg(t(QT_TRANSLATE_NOOP("Report", "One visit only: no change to show.")));
  for (std::size_t i = 1; i < p.visits.size(); ++i) {
    h += subheading(t(QT_TRANSLATE_NOOP("Report", "Visit %1, %2 (session %3)"))
                        .arg(i + 1)
                        .arg(dateOf(t, p.visits[i].date))
                        .arg(p.visits[i].sessionId));
    h += changeTable(t, p, static_cast<int>(i));
  }
  if (p.visits.size() >= 2) h += repeatabilityNote(t, true);

  h += heading(t(QT_TRANSLATE_NOOP("Report", "Left and right")));
  if (p.symmetry.empty())
    h += QStringLiteral("<p>%1</p>")
             .arg(t(QT_TRANSLATE_NOOP("Report", "No day with a result of each ankle.")));
  for (const session::SymmetryVisit& s : p.symmetry) {
    h += subheading(t(QT_TRANSLATE_NOOP("Report", "%1 (sessions %2 left, %3 right)"))
                        .arg(t.date(s.date))
                        .arg(s.leftSessionId)
                        .arg(s.rightSessionId));
    h += symmetryTable(t, s.rows);
  }

  h += heading(t(QT_TRANSLATE_NOOP("Report", "References")));
  h += clinicalReferences(t, true);
  h += note(t(QT_TRANSLATE_NOOP("Report", "Report written %1 by Turmell %2."))
                .arg(t.dateTime(d.generatedAt), esc(d.softwareVersion)));
  h += QStringLiteral("</body></html>");
  c.html = h;
  c.progressRom = renderProgressChart(p, all.first<4>(), t, progressChartSize());
  c.progressAngles = renderProgressChart(p, all.last<4>(), t, progressChartSize());
  return c;
}

ExportOutcome exportProgressReport(storage::Database& db, const ProgressReportData& data,
                                   const ReportOptions& options, const QString& path) {
  ExportOutcome out;
  const QByteArray bytes = reportPdf(buildProgressReport(data, options), &out.pages);
  if (bytes.isEmpty()) {
    out.message = QStringLiteral("cannot render the PDF progress report");
    return out;
  }
  out.bytes = bytes.size();
  out.sha256 = sha256(bytes);
  QJsonArray sessions;
  for (const session::ProgressVisit& v : data.progress.visits) sessions.append(v.sessionId);
  const QJsonObject v{{QStringLiteral("event"), QStringLiteral("progress report exported")},
                      {QStringLiteral("format"), formatName(ExportFormat::Pdf)},
                      {QStringLiteral("language"), languageCode(options.language)},
                      {QStringLiteral("side"), storage::toString(data.side)},
                      {QStringLiteral("sessions"), sessions},
                      {QStringLiteral("file"), QFileInfo(path).absoluteFilePath()},
                      {QStringLiteral("bytes"), out.bytes},
                      {QStringLiteral("sha256"), out.sha256},
                      {QStringLiteral("pages"), out.pages},
                      {QStringLiteral("software_version"), QLatin1String(kVersion)}};
  const storage::AuditEvent event{db.actor(), QStringLiteral("patients"), data.patient.id,
                                  QStringLiteral("EXPORT"), v};
  if (auto error = writeAudited(db, event, path, bytes)) {
    out.message = *error;
    qCWarning(lcReport) << *error;
    return out;
  }
  qCInfo(lcReport) << "progress report exported:" << path;
  out.ok = true;
  return out;
}

}  // namespace turmell::report
