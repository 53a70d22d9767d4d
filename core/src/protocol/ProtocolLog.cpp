#include "turmell/protocol/ProtocolLog.h"

namespace turmell::protocol {

Q_LOGGING_CATEGORY(lcProtocolCategory, "turmell.protocol")

const QLoggingCategory& lcProtocol() { return lcProtocolCategory(); }

}  // namespace turmell::protocol
