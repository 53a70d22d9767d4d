#pragma once

#include <QDateTime>
#include <QString>
#include <optional>

#include "turmell/report/ReportDocument.h"
#include "turmell/report/ReportExport.h"
#include "turmell/session/PatientProgress.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Database.h"
#include "turmell/storage/Records.h"

// The progress report: every visit of one side of one patient (docs/report.md), with the range
// of motion and the four axis angles and their 95 % intervals, a chart per value against the
// visit date, the changes between visits flagged when beyond measurement error, and left against
// right on the days both were measured. The numbers are session::patientProgress's, the same
// `turmell-cli progress` prints. It renders through makeDocument, paintReport and reportPdf like
// the session report.
namespace turmell::report {

struct ProgressReportData {
  storage::Patient patient;
  storage::Side side = storage::Side::Right;
  session::PatientProgress progress;  // that side's visits, changes, symmetry
  bool simulated = false;             // any visit measured on the simulated device
  QString softwareVersion;
  QDateTime generatedAt;  // UTC
};

// No value and *error a one-line message when the patient does not exist, cannot be read or has
// no stored result on that side. The verdicts use `repeatability` (the GUI's setting).
std::optional<ProgressReportData> loadProgressReportData(
    storage::ClinicalRecords& records, qint64 patientId, storage::Side side,
    QString* error = nullptr, const analysis::Repeatability& repeatability = {});

ReportContent buildProgressReport(const ProgressReportData& data, const ReportOptions& options);

// PDF through QSaveFile, audited like exportReport (event "progress report exported", table
// "patients", the patient's row) in one transaction.
ExportOutcome exportProgressReport(storage::Database& db, const ProgressReportData& data,
                                   const ReportOptions& options, const QString& path);

}  // namespace turmell::report
