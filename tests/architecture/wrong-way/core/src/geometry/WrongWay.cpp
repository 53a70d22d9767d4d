// A fixture read by the architecture_layering_refuses_a_wrong_way_include test, never compiled:
// geometry, the lowest layer, reaching up into the session workflow.
#include "turmell/geometry/Units.h"
#include "turmell/session/SessionAnalysis.h"
