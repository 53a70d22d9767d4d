#pragma once

#include "turmell/acquisition/MovementScript.h"
#include "turmell/analysis/Poses.h"
#include "turmell/storage/Records.h"

// A stored trial's kind in the terms of the areas that read it: the analysis (which samples move
// about which axis) and the simulated device's movement script. The one mapping the session's
// analysis, the demo and the report go through.
namespace turmell::session {

analysis::Trial analysisTrial(storage::TrialKind kind);
acquisition::TrialKind scriptKind(storage::TrialKind kind);

}  // namespace turmell::session
