#pragma once

#include <Eigen/Core>
#include <QTemporaryDir>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <vector>

#include "turmell/analysis/AxisFit.h"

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

// Direction errors (TC, ST) in degrees of a fit against the simulated left ankle's axes at the
// neutral pose (base frame).
struct AxisErrors {
  double tc = NAN;
  double st = NAN;
};

inline double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(std::abs(a.normalized().dot(b.normalized())), 0.0, 1.0)) * 180.0 /
         std::numbers::pi;
}

inline AxisErrors axisErrors(const analysis::FitResult& fit) {
  acquisition::SimulatorOptions truth;
  truth.leftAnkle = DemoOptions{}.side == storage::Side::Left;
  const acquisition::SimulatedDevice device{truth};
  return {angle_deg(fit.tc.line.direction, device.tcAxis_base().direction),
          angle_deg(fit.st.line.direction, device.stAxis_base(0.0).direction)};
}

inline double rms(const std::vector<double>& v) {
  double sum = 0.0;
  for (const double x : v) sum += x * x;
  return v.empty() ? NAN : std::sqrt(sum / static_cast<double>(v.size()));
}

}  // namespace turmell::session
