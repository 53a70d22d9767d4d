// A fixture read by the architecture_layering_refuses_a_private_header test, never compiled: the
// session may use the analysis, but only through its public headers (turmell/analysis/).
#include "analysis/PoeResidual.h"
#include "turmell/analysis/AxisFit.h"
