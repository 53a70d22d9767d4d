#include "DeviceLog.h"

// Debug and info messages are off unless QT_LOGGING_RULES="turmell.device.debug=true".
Q_LOGGING_CATEGORY(lcDevice, "turmell.device", QtWarningMsg)
