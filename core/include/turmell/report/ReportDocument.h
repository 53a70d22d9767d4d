#pragma once

#include <QImage>
#include <QString>

#include "turmell/report/ReportData.h"
#include "turmell/report/ReportLanguage.h"

QT_BEGIN_NAMESPACE
class QObject;
class QTextDocument;
QT_END_NAMESPACE

// The session report as one rich-text document, used by both the PDF and the GUI preview. Page 1
// is the clinical summary: clinic header, patient and session, the range of motion in the
// clinical sense and the four axis angles with their 95 % intervals against reference values,
// left against right (difference, limb symmetry index) and, when earlier visits of the side
// exist, the progress chart and the changes since the previous and the first visit. The
// technical pages follow: device-frame axes and Plücker coordinates, the manifold chart and a 3D
// snapshot, the stored left/right values, per-trial quality, notes, method and software. Numbers to
// the precision the report promises: directions to three decimals, points and Plücker moments to
// 0.1 mm, angles to 0.1°.
namespace turmell::report {

struct ReportOptions {
  Language language = Language::English;
  QString clinicName;  // shown in the header; empty: none
  QImage logo;         // shown in the header; null: none
  QImage snapshot;     // the 3D view (e.g. the GUI's Qt3D grab); null: renderSnapshot()
};

// Image resources the HTML refers to.
inline constexpr const char* kLogoUrl = "report:logo";
inline constexpr const char* kManifoldUrl = "report:manifold";
inline constexpr const char* kSnapshotUrl = "report:snapshot";
inline constexpr const char* kClinicalUrl = "report:clinical";
inline constexpr const char* kProgressRomUrl = "report:progress-rom";
inline constexpr const char* kProgressAnglesUrl = "report:progress-angles";

struct ReportContent {
  Language language = Language::English;
  QString title;   // e.g. "Ankle axis report — Ana Pérez (P-001), right ankle"
  QString html;    // the body, for QTextDocument
  QString footer;  // the running footer line (the PDF adds "page n of m")
  // Printed in the top margin of every page when not empty (the simulated device's reports:
  // every page says it is not a patient measurement).
  QString pageMark;
  QImage logo;      // may be null
  QImage manifold;  // the session report's technical page
  QImage snapshot;
  QImage clinical;        // the session report's page 1: ROM bars and axis angles (null: none)
  QImage progressRom;     // ROM over visits (null: no progress shown)
  QImage progressAngles;  // axis angles over visits (the progress report's)
};

// The reference values the ROM table shows (degrees) and their source, as cited in the report.
struct RomReference {
  double dorsiflexion_deg;
  double plantarflexion_deg;
  double inversion_deg;
  double eversion_deg;
};
RomReference romReference();  // AAOS normal values (see docs/report.md)

ReportContent buildReport(const ReportData& data, const ReportOptions& options);

// A QTextDocument of `content` with its images added as resources, owned by `parent`. Its width
// is that of the A4 body (see kBodyWidth_px).
QTextDocument* makeDocument(const ReportContent& content, QObject* parent = nullptr);

// The A4 page in document units (1/96 inch): 210 × 297 mm with the report's margins.
inline constexpr double kPageWidth_px = 210.0 / 25.4 * 96.0;
inline constexpr double kPageHeight_px = 297.0 / 25.4 * 96.0;
inline constexpr double kMarginSide_px = 16.0 / 25.4 * 96.0;
inline constexpr double kMarginTop_px = 14.0 / 25.4 * 96.0;
inline constexpr double kMarginBottom_px = 20.0 / 25.4 * 96.0;  // the footer sits in it
inline constexpr double kBodyWidth_px = kPageWidth_px - 2 * kMarginSide_px;
inline constexpr double kBodyHeight_px = kPageHeight_px - kMarginTop_px - kMarginBottom_px;

}  // namespace turmell::report
