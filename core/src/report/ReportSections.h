#pragma once

#include <QString>

#include "turmell/report/ReportData.h"
#include "turmell/report/ReportLanguage.h"

// The sections of the session report (ReportDocument.cpp) that have files of their own.
namespace turmell::report::sections {

// The trials table: kind, status, samples, quality verdict, IMU check and faults per trial.
QString trialsSection(const ReportText& t, const ReportData& d);

// The IMU cross-check's one line under the axes: what the IMUs said about the session's trials.
QString imuCheckLine(const ReportText& t, const ReportData& d);

}  // namespace turmell::report::sections
