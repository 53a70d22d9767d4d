#pragma once

#include <QLoggingCategory>

// Logging category of the device area (profiles, calibration, pose from wire lengths).
Q_DECLARE_LOGGING_CATEGORY(lcDevice)
