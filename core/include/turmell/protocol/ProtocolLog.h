#pragma once

#include <QLoggingCategory>

// The protocol area's log category, turmell.protocol. The decoder itself never logs (it
// counts); transports and tools built on it log here.
namespace turmell::protocol {

const QLoggingCategory& lcProtocol();

}  // namespace turmell::protocol
