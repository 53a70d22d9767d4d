#pragma once

#include <QPointF>
#include <QString>
#include <optional>
#include <utility>

#include "turmell/analysis/AxisFit.h"
#include "turmell/analysis/ClinicalSummary.h"
#include "turmell/analysis/TwoAxisModel.h"
#include "turmell/session/SessionAnalysis.h"
#include "turmell/storage/Records.h"
#include "turmell/ui/ViewState.h"

// What the Results view and the live 3D view show of one result, prepared on a worker so that
// the GUI thread only copies finished data into the views: the tables' numbers, the chart's
// region and trajectories (decimated for drawing), the PM surface with the trajectories on it,
// the model for geodesics, and, for a fresh fit, the result to store. Base frame, mm, degrees.
namespace turmell::app {

struct PreparedResult {
  quint64 generation = 0;  // the session workspace it was prepared for (SessionController)
  std::optional<analysis::FitResult> fit;  // a fresh fit; no value for a stored result
  // Why nothing was fitted, for the notice: the session could not be read, or it has no
  // accepted poses (an information, not an error).
  QString inputProblem;
  bool inputProblemIsInfo = false;
  ui::AnalysisResult shown;
  ui::ManifoldChartData chart;
  ui::ManifoldSurfaceData surface;
  std::optional<analysis::TwoAxisModel> model;
  std::optional<storage::Result> toStore;
  // The demo's two geodesic picks (samples on the trajectories).
  std::optional<QPointF> demoPickFlexion_deg;
  std::optional<QPointF> demoPickInversion_deg;
};

ui::AnalysisResult toUi(const analysis::FitResult& fit);
// A stored result as the tables show it (resultId, computedAt and version included).
ui::AnalysisResult toUi(const storage::Result& result);

// The reference value a quantity is shown against (AAOS ROM, the published axis-angle means) and
// its source, short and in the user's language.
std::pair<std::optional<double>, QString> clinicalReference(analysis::ClinicalQuantity quantity);

// A stored result of a session on `side` as a clinician reads it (session::clinicalSummaryOf:
// the ROM in the clinical sense of the side, the four axis angles mirrored for a left ankle)
// against the published values; with the other ankle's newest result and the patient's involved
// side, the limb symmetry index of the ROM. Names are left for the view (its language).
ui::ClinicalView clinicalView(const storage::Result& result, storage::Side side,
                              const std::optional<storage::Result>& otherSide,
                              std::optional<storage::Side> involved);

// A fresh fit of `input` with `options`: a comparison carries the tables only.
PreparedResult prepareFit(analysis::FitResult fit, const session::SessionInput& input,
                          const analysis::FitOptions& options, bool comparison);

// A stored result of the session whose accepted poses are `input`: the chart's θ by inverse
// kinematics of the stored axes, with the mean of the neutral poses as the neutral platform (as
// the report does); the ROM outline and surface over the stored range of motion.
PreparedResult prepareStored(const storage::Result& result, const session::SessionInput& input);

}  // namespace turmell::app
