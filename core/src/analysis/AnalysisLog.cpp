#include "analysis/AnalysisLog.h"

Q_LOGGING_CATEGORY(lcAnalysis, "turmell.analysis", QtInfoMsg)
