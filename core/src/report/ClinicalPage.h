#pragma once

#include <QSize>
#include <QString>
#include <optional>
#include <vector>

#include "turmell/analysis/ClinicalComparison.h"
#include "turmell/report/ReportData.h"
#include "turmell/report/ReportLanguage.h"
#include "turmell/session/PatientProgress.h"

// The clinical parts of the reports (docs/report.md): the session report's page 1 and the pieces
// the progress report shares with it. Degrees, values with their 95 % half-widths.
namespace turmell::report {

// The clinical summary of the report's stored result (session::clinicalSummaryOf on its side).
analysis::ClinicalSummary clinicalSummaryOf(const ReportData& d);

// The reference values a quantity is shown against (degrees): the AAOS normal value of a ROM
// value (romReference()), the published mean of an axis angle (analysis::publishedAxisAngles()).
double romReferenceOf(analysis::ClinicalQuantity q);
std::optional<double> publishedMeanOf(analysis::ClinicalQuantity q);

// The size the charts are rendered at (three times their size in the document, for print).
QSize clinicalChartSize();
QSize progressChartSize();

// "Clinical summary": the chart (kClinicalUrl), and a table of the four ROM values against the
// AAOS reference and the four axis angles against the published means, with the other side,
// left − right and the LSI when the other side has a stored result.
QString clinicalSummarySection(const ReportText& t, const ReportData& d);

// "Progress over visits" up to visit `upTo` (an index into p.visits): the ROM chart
// (kProgressRomUrl), the ROM changes of that visit and the repeatability note (the axis angles'
// changes are in the progress report).
QString progressSection(const ReportText& t, const session::PatientProgress& p, std::size_t upTo);

// The changes of visit `to` (an index into p.visits) since the previous and the first visit,
// one row per quantity (the ROM values only with `romOnly`), each with its "beyond measurement
// error" flag.
QString changeTable(const ReportText& t, const session::PatientProgress& p, int to,
                    bool romOnly = false);

// How a change is flagged, that the repeatability is borrowed and that the device has no
// test-retest study of its own yet; `withAngles`: that the axis angles' changes are not flagged.
QString repeatabilityNote(const ReportText& t, bool withAngles);

// One day's left/right table: both values, left − right and the LSI.
QString symmetryTable(const ReportText& t, const std::vector<analysis::SymmetryRow>& rows);

// The numbered sources: ¹ AAOS ROM, ² the published axis angles (means only), ³ the LSI threshold
// (when `symmetry`).
QString clinicalReferences(const ReportText& t, bool symmetry);

}  // namespace turmell::report
