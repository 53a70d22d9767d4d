#include "turmell/report/ReportExport.h"

#include <QAbstractTextDocumentLayout>
#include <QBuffer>
#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QJsonObject>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QTextDocument>
#include <cmath>
#include <memory>

#include "AuditedExport.h"
#include "ReportLog.h"
#include "turmell/Version.h"
#include "turmell/io/Csv.h"
#include "turmell/io/SafeFile.h"
#include "turmell/storage/AuditLog.h"

namespace turmell::report {
namespace {

// ---- CSV ----------------------------------------------------------------------------------

QString num(double v) { return std::isfinite(v) ? QString::number(v, 'g', 17) : QString(); }
QString num(const std::optional<double>& v) { return v ? num(*v) : QString(); }
QString num(const std::optional<qint64>& v) { return v ? QString::number(*v) : QString(); }
QString boolean(const std::optional<bool>& v) {
  return v ? (*v ? QStringLiteral("true") : QStringLiteral("false")) : QString();
}
QString iso(const QDateTime& t) {
  return t.isValid() ? t.toUTC().toString(QStringLiteral("yyyy-MM-ddTHH:mm:ss.zzzZ")) : QString();
}

void appendRow(QByteArray& out, const QStringList& cells) { out += io::csvRecord(cells, "\r\n"); }

// ---- PDF ----------------------------------------------------------------------------------

bool appendEvent(QSqlDatabase& db, const storage::AuditEvent& event, QString* error) {
  QString why;
  if (!storage::appendAuditEvent(db, event, &why)) {
    if (error) *error = QStringLiteral("cannot record the export in the audit log: %1").arg(why);
    return false;
  }
  return true;
}

}  // namespace

// Paints the document page by page with the footer, in document units scaled to the device.
int paintReport(const ReportContent& content, QPagedPaintDevice& writer) {
  const ReportText t(content.language);
  // Lay the document out at 96 units per inch, whatever the writer's resolution.
  QImage layoutDevice(1, 1, QImage::Format_RGB32);
  layoutDevice.setDotsPerMeterX(qRound(96.0 / 0.0254));
  layoutDevice.setDotsPerMeterY(qRound(96.0 / 0.0254));
  std::unique_ptr<QTextDocument> doc(makeDocument(content));
  doc->documentLayout()->setPaintDevice(&layoutDevice);
  doc->setPageSize(QSizeF(kBodyWidth_px, kBodyHeight_px));
  const int pages = doc->pageCount();

  QPainter p;
  if (!p.begin(&writer)) return 0;
  const double scale = writer.logicalDpiX() / 96.0;
  QFont footerFont(QStringLiteral("DejaVu Sans"));
  footerFont.setPixelSize(9);
  footerFont.setLetterSpacing(QFont::AbsoluteSpacing, 1.0 / 64);  // no ligatures (see makeDocument)
  for (int i = 0; i < pages; ++i) {
    if (i > 0) writer.newPage();
    p.save();
    p.scale(scale, scale);
    p.save();
    p.translate(kMarginSide_px, kMarginTop_px - i * kBodyHeight_px);
    QAbstractTextDocumentLayout::PaintContext ctx;
    ctx.clip = QRectF(0, i * kBodyHeight_px, kBodyWidth_px, kBodyHeight_px);
    p.setClipRect(ctx.clip);
    doc->documentLayout()->draw(&p, ctx);
    p.restore();

    // Footer: a rule, the report line on the left, "page n of m" on the right.
    const double y = kPageHeight_px - kMarginBottom_px + 18;
    p.setPen(QPen(QColor(0x9f, 0xb3, 0xc8), 0.6));
    p.drawLine(QPointF(kMarginSide_px, y), QPointF(kPageWidth_px - kMarginSide_px, y));
    p.setFont(footerFont);
    p.setPen(QColor(0x55, 0x60, 0x6a));
    const QRectF line(kMarginSide_px, y + 4, kBodyWidth_px, 14);
    p.drawText(line, Qt::AlignLeft | Qt::AlignTop, content.footer);
    p.drawText(line, Qt::AlignRight | Qt::AlignTop,
               t(QT_TRANSLATE_NOOP("Report", "page %1 of %2")).arg(i + 1).arg(pages));
    if (!content.pageMark.isEmpty()) {
      QFont mark = footerFont;
      mark.setBold(true);
      p.setFont(mark);
      p.setPen(QColor(0xc6, 0x28, 0x28));
      p.drawText(QRectF(kMarginSide_px, kMarginTop_px - 22, kBodyWidth_px, 14),
                 Qt::AlignRight | Qt::AlignTop, content.pageMark);
    }
    p.restore();
  }
  p.end();
  return pages;
}

QString sha256(const QByteArray& bytes) {
  return QString::fromLatin1(QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex());
}

std::optional<QString> writeAudited(storage::Database& db, const storage::AuditEvent& event,
                                    const QString& path, const QByteArray& bytes) {
  QString error;
  const bool ok = db.write(
      [&](QSqlDatabase& c, QString* e) {
        if (!appendEvent(c, event, e)) return false;
        if (auto problem = saveFile(path, bytes)) {
          *e = *problem;
          return false;
        }
        return true;
      },
      &error);
  if (!ok) return error;
  return std::nullopt;
}

QString formatName(ExportFormat format) {
  switch (format) {
    case ExportFormat::Pdf:
      return QStringLiteral("pdf");
    case ExportFormat::ResultsCsv:
      return QStringLiteral("csv");
    case ExportFormat::SamplesCsv:
      break;
  }
  return QStringLiteral("samples-csv");
}

QByteArray reportPdf(const ReportContent& content, int* pages) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  int n = 0;
  {
    QPdfWriter writer(&buffer);
    writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                     QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter));
    writer.setResolution(300);
    writer.setTitle(content.title);
    writer.setCreator(QStringLiteral("Turmell %1").arg(QLatin1String(kVersion)));
    n = paintReport(content, writer);
  }
  buffer.close();
  if (pages) *pages = n;
  if (n == 0) bytes.clear();
  return bytes;
}

QStringList resultsCsvColumns() {
  return {QStringLiteral("session_id"),
          QStringLiteral("patient_identifier"),
          QStringLiteral("patient_name"),
          QStringLiteral("side"),
          QStringLiteral("session_started_at"),
          QStringLiteral("result_id"),
          QStringLiteral("computed_at"),
          QStringLiteral("method"),
          QStringLiteral("software_version"),
          QStringLiteral("frame"),
          QStringLiteral("axis"),
          QStringLiteral("dir_x"),
          QStringLiteral("dir_y"),
          QStringLiteral("dir_z"),
          QStringLiteral("point_x_mm"),
          QStringLiteral("point_y_mm"),
          QStringLiteral("point_z_mm"),
          QStringLiteral("moment_x_mm"),
          QStringLiteral("moment_y_mm"),
          QStringLiteral("moment_z_mm"),
          QStringLiteral("direction_ci95_deg"),
          QStringLiteral("point_ci95_mm"),
          QStringLiteral("range_deg"),
          QStringLiteral("identifiable"),
          QStringLiteral("reason"),
          QStringLiteral("motion_positive"),
          QStringLiteral("rom_positive_deg"),
          QStringLiteral("rom_positive_ci95_deg"),
          QStringLiteral("motion_negative"),
          QStringLiteral("rom_negative_deg"),
          QStringLiteral("rom_negative_ci95_deg"),
          QStringLiteral("rms_mm"),
          QStringLiteral("sigma_mm"),
          QStringLiteral("examiner"),
          QStringLiteral("device_serial"),
          QStringLiteral("simulated"),
          QStringLiteral("calibration_id"),
          QStringLiteral("registration_id"),
          QStringLiteral("imu_excluded_samples"),
          QStringLiteral("imu_faults"),
          QStringLiteral("imu_repaired_samples")};
}

namespace {

// The samples the result's fit left out by the IMU check, empty when the result has no check.
QString imuExcluded(const ReportData& d) {
  if (!d.imuCheckRecorded) return {};
  int n = 0;
  for (const TrialReport& t : d.trials)
    if (t.imuCheck) n += t.imuCheck->excludedSamples;
  return QString::number(n);
}

// The samples the result's fit used with their pose re-solved without a named wire, empty when
// the result has no check.
QString imuRepaired(const ReportData& d) {
  if (!d.imuCheckRecorded) return {};
  int n = 0;
  for (const TrialReport& t : d.trials)
    if (t.imuCheck) n += t.imuCheck->repairedSamples;
  return QString::number(n);
}

// "trial_id:kind[:sensor]" per fault the result's IMU check named, space-separated.
QString imuFaults(const ReportData& d) {
  QStringList out;
  for (const TrialReport& t : d.trials) {
    if (!t.imuCheck) continue;
    for (const session::StoredFault& f : t.imuCheck->faults) {
      QString w = QStringLiteral("%1:%2")
                      .arg(t.trial.id)
                      .arg(QString::fromLatin1(device::faultKindWord(f.fault.kind)));
      if (!f.sensorId.isEmpty()) w += QLatin1Char(':') + f.sensorId;
      out << w;
    }
  }
  return out.join(QLatin1Char(' '));
}

}  // namespace

QByteArray resultsCsv(const std::vector<ReportData>& sessions) {
  // For spreadsheets: UTF-8 with a byte-order mark, so that names keep their accents.
  QByteArray out = io::kUtf8Bom;
  appendRow(out, resultsCsvColumns());
  for (const ReportData& d : sessions) {
    if (!d.result) continue;
    const storage::Result& r = *d.result;
    for (int axis = 0; axis < 2; ++axis) {
      const storage::AxisResult& a = axis == 0 ? r.tc : r.st;
      const Eigen::Vector3d dir = a.direction;
      const Eigen::Vector3d moment =
          a.plucker ? Eigen::Vector3d(a.plucker->tail<3>()) : a.point_mm.cross(dir.normalized());
      const bool tc = axis == 0;
      appendRow(out, {QString::number(d.session.id),
                      io::safeText(d.patient.identifier),
                      io::safeText(d.patient.name),
                      storage::toString(d.session.side),
                      iso(d.session.startedAt),
                      QString::number(r.id),
                      iso(r.computedAt),
                      r.method,
                      r.softwareVersion,
                      r.frame,
                      tc ? QStringLiteral("tc") : QStringLiteral("st"),
                      num(dir.x()),
                      num(dir.y()),
                      num(dir.z()),
                      num(a.point_mm.x()),
                      num(a.point_mm.y()),
                      num(a.point_mm.z()),
                      num(moment.x()),
                      num(moment.y()),
                      num(moment.z()),
                      num(a.directionCi95_deg),
                      num(a.pointCi95_mm),
                      num(a.range_deg),
                      boolean(a.identifiable),
                      a.reason,
                      tc ? QStringLiteral("dorsiflexion") : QStringLiteral("inversion"),
                      num(tc ? r.dorsiflexion_deg : r.inversion_deg),
                      num(tc ? r.dorsiflexionCi95_deg : r.inversionCi95_deg),
                      tc ? QStringLiteral("plantarflexion") : QStringLiteral("eversion"),
                      num(tc ? r.plantarflexion_deg : r.eversion_deg),
                      num(tc ? r.plantarflexionCi95_deg : r.eversionCi95_deg),
                      num(r.rms_mm),
                      num(r.sigma_mm),
                      d.examiner,
                      d.deviceSerial,
                      d.simulated ? QStringLiteral("1") : QStringLiteral("0"),
                      d.calibrationId ? QString::number(*d.calibrationId) : QString(),
                      d.registration ? QString::number(d.registration->id) : QString(),
                      imuExcluded(d),
                      imuFaults(d),
                      imuRepaired(d)});
    }
  }
  return out;
}

QStringList samplesCsvColumns() {
  return {
      QStringLiteral("session_id"),  QStringLiteral("trial_id"),     QStringLiteral("trial_number"),
      QStringLiteral("trial_kind"),  QStringLiteral("trial_status"), QStringLiteral("sample"),
      QStringLiteral("device_seq"),  QStringLiteral("host_time_ms"), QStringLiteral("frame"),
      QStringLiteral("pose_status"), QStringLiteral("A_x_mm"),       QStringLiteral("A_y_mm"),
      QStringLiteral("A_z_mm"),      QStringLiteral("B_x_mm"),       QStringLiteral("B_y_mm"),
      QStringLiteral("B_z_mm"),      QStringLiteral("C_x_mm"),       QStringLiteral("C_y_mm"),
      QStringLiteral("C_z_mm"),      QStringLiteral("pose_rms_mm"),  QStringLiteral("theta1_deg"),
      QStringLiteral("theta2_deg"),  QStringLiteral("theta_source")};
}

QByteArray samplesCsv(const ReportData& d) {
  QByteArray out = io::kUtf8Bom;
  appendRow(out, samplesCsvColumns());
  int number = 0;
  for (const TrialReport& t : d.trials) {
    ++number;
    for (std::size_t i = 0; i < t.poses.size(); ++i) {
      const storage::PoseRecord& p = t.poses[i];
      const Eigen::Vector2d theta =
          i < t.theta_deg.size() ? t.theta_deg[i] : Eigen::Vector2d(NAN, NAN);
      const bool solved = theta.allFinite();
      QStringList cells{QString::number(d.session.id),
                        QString::number(t.trial.id),
                        QString::number(number),
                        storage::toString(t.trial.kind),
                        storage::toString(t.trial.status),
                        QString::number(i),
                        num(p.deviceSequence),
                        QString::number(p.hostTime_ms),
                        p.frame,
                        storage::toString(p.status)};
      for (const Eigen::Vector3d* v : {&p.A_mm, &p.B_mm, &p.C_mm})
        for (int k = 0; k < 3; ++k) cells << num((*v)[k]);
      cells << num(p.rms_mm) << (solved ? num(theta.x()) : QString())
            << (solved ? num(theta.y()) : QString())
            << (solved ? QStringLiteral("ik_stored_axes") : QString());
      appendRow(out, cells);
    }
  }
  return out;
}

std::optional<QString> saveFile(const QString& path, const QByteArray& bytes) {
  return io::writeFileAtomically(path, bytes);
}

namespace {

storage::AuditEvent exportEvent(const QString& who, const ReportData& data, ExportFormat format,
                                Language language, const QString& path, const QByteArray& bytes,
                                int pages) {
  QJsonObject v{{QStringLiteral("event"), QStringLiteral("report exported")},
                {QStringLiteral("format"), formatName(format)},
                {QStringLiteral("language"), languageCode(language)},
                {QStringLiteral("file"), QFileInfo(path).absoluteFilePath()},
                {QStringLiteral("bytes"), static_cast<qint64>(bytes.size())},
                {QStringLiteral("sha256"), sha256(bytes)},
                {QStringLiteral("software_version"), QLatin1String(kVersion)}};
  if (data.result) v.insert(QStringLiteral("result_id"), data.result->id);
  if (format == ExportFormat::Pdf) v.insert(QStringLiteral("pages"), pages);
  return {who, QStringLiteral("sessions"), data.session.id, QStringLiteral("EXPORT"), v};
}

}  // namespace

std::optional<QString> recordExport(storage::Database& db, const ReportData& data,
                                    ExportFormat format, Language language, const QString& path,
                                    const QByteArray& bytes, int pages) {
  QString error;
  const QString who = db.actor();
  if (!db.write(
          [&](QSqlDatabase& c, QString* e) {
            return appendEvent(c, exportEvent(who, data, format, language, path, bytes, pages), e);
          },
          &error))
    return error;
  return std::nullopt;
}

ExportOutcome exportReport(storage::Database& db, const ReportData& data,
                           const ReportOptions& options, ExportFormat format, const QString& path) {
  ExportOutcome out;
  QByteArray bytes;
  switch (format) {
    case ExportFormat::Pdf:
      bytes = reportPdf(buildReport(data, options), &out.pages);
      if (bytes.isEmpty()) {
        out.message = QStringLiteral("cannot render the PDF report");
        return out;
      }
      break;
    case ExportFormat::ResultsCsv:
      bytes = resultsCsv({data});
      break;
    case ExportFormat::SamplesCsv:
      bytes = samplesCsv(data);
      break;
  }
  out.bytes = bytes.size();
  out.sha256 = sha256(bytes);
  if (auto error = writeAudited(
          db, exportEvent(db.actor(), data, format, options.language, path, bytes, out.pages), path,
          bytes)) {
    out.message = *error;
    qCWarning(lcReport) << *error;
    return out;
  }
  qCInfo(lcReport) << "report exported:" << formatName(format) << path;
  out.ok = true;
  return out;
}

}  // namespace turmell::report
