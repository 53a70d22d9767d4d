#pragma once

#include <QImage>
#include <QSize>
#include <span>

#include "turmell/report/ReportData.h"
#include "turmell/report/ReportLanguage.h"
#include "turmell/session/PatientProgress.h"

// The report's pictures, painted with QPainter into images (no OpenGL, so they render headless).
namespace turmell::report {

// The manifold chart (θ1, θ2) in degrees: the region the fit's samples visited (its outline,
// analysis::romOutline), each trial's trajectory, and the stored range of motion as dashed
// limits. An image with a "no result" note when the report has no model.
QImage renderManifoldChart(const ReportData& data, const ReportText& text, QSize size_px);

// An orthographic view of the device and the ankle model, base frame: the wire exits of modules
// A, B and C, the platform at the neutral pose with its wires, the TC and ST axes of the stored
// result and the trials' vertex trajectories.
QImage renderSnapshot(const ReportData& data, const ReportText& text, QSize size_px);

// The clinical summary in two panels: the four ROM values (clinical sense) as bars with their
// 95 % intervals against the AAOS normal values (ticks), and the four axis angles as dots with
// their intervals against the published means (diamonds; means only, no spread drawn).
QImage renderClinicalChart(const analysis::ClinicalSummary& summary, const ReportText& text,
                           QSize size_px);

// One panel per quantity (up to four a row): its value at each visit against the visit date with
// the 95 % interval as a bar, a line through the visits, and a ring where the change since the
// previous visit is beyond measurement error (progress.changes). The session report's progress
// chart and the progress report's charts.
QImage renderProgressChart(const session::PatientProgress& progress,
                           std::span<const analysis::ClinicalQuantity> quantities,
                           const ReportText& text, QSize size_px);

}  // namespace turmell::report
