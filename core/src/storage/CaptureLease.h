#pragma once

#include <QtGlobal>

// A trial being recorded holds a lease (capture_leases: host, process id, heartbeat) so that a
// later start can tell a trial whose writer died from one still being written by another
// process (Database::recoverInterruptedTrials, defined in CaptureLease.cpp).
namespace turmell::storage {

// This process's id, as leases record it.
qint64 currentProcessId();

// Whether the process `pid` of this host still runs (true where that cannot be asked: the
// heartbeat decides there).
bool processAlive(qint64 pid);

}  // namespace turmell::storage
