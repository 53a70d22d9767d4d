#pragma once

#include "turmell/analysis/ClinicalComparison.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Records.h"
#include "turmell/ui/ViewState.h"

// What the Progress view shows of one patient: session::patientProgress of each side, the
// changes and the left/right comparison (docs/clinical.md), mapped to the view's state. Degrees.
namespace turmell::app {

ui::ProgressViewState progressViewState(storage::ClinicalRecords& records,
                                        const storage::Patient& patient,
                                        const analysis::Repeatability& repeatability = {});

}  // namespace turmell::app
