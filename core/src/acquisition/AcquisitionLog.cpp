#include "turmell/acquisition/AcquisitionLog.h"

namespace turmell::acquisition {

Q_LOGGING_CATEGORY(lcAcquisitionCategory, "turmell.acquisition", QtInfoMsg)

const QLoggingCategory& lcAcquisition() { return lcAcquisitionCategory(); }

}  // namespace turmell::acquisition
