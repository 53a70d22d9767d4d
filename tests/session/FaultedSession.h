#pragma once

#include <QTemporaryDir>
#include <memory>

#include <cstdint>

#include "turmell/acquisition/SimulatedDevice.h"
#include "turmell/session/DemoSession.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Database.h"

// The stored demo session the session-level IMU tests read (session_imu_tests).
namespace turmell::session {

// A demo session (left ankle, the demo's default) with an optional fault (None: a clean
// session), in a database file of its own.
struct FaultedSession {
  QTemporaryDir dir;
  std::unique_ptr<storage::Database> db;
  std::unique_ptr<storage::ClinicalRecords> records;
  DemoOutcome demo;

  FaultedSession(std::uint64_t seed, acquisition::InjectedFault kind, int sensor = 0,
                 storage::TrialKind where = storage::TrialKind::Flexion) {
    db = storage::Database::open(storage::DatabaseConfig::sqlite(dir.filePath("s.sqlite")));
    records = std::make_unique<storage::ClinicalRecords>(*db);
    DemoOptions o;
    o.seed = seed;
    o.fault.kind = kind;
    o.fault.sensor = sensor;
    o.faultTrial = where;
    demo = runDemoSession(*records, o);
  }
};

}  // namespace turmell::session
