// The IMU cross-check through the real data path: the simulated device's bytes (with a slack
// wire, a snagged wire, a slipping base or nothing wrong) → decoder → pipeline (device EWMA,
// least-squares pose) → device::crossCheckTrial. The truth is the injected fault.
#include <gtest/gtest.h>

#include <QString>
#include <cstdint>
#include <cstdlib>
#include <optional>

#include "StudySize.h"
#include "turmell/acquisition/CrossCheckInput.h"
#include "turmell/acquisition/Pipeline.h"
#include "turmell/acquisition/SimulatedDevice.h"
#include "turmell/device/DeviceProfile.h"
#include "turmell/device/ImuCrossCheck.h"

namespace turmell::acquisition {
namespace {

constexpr double kTrialSeconds = 8.0;  // as the demo's movement trials: rest, movement, rest

struct TrialRun {
  device::ImuCrossCheck check;
  int faultySamples = 0;
};

// TURMELL_IMU_SIZE=F scales the injected faults (slack 6 mm, snag 4 mm, slip 3° and 2.8 mm).
double faultSize() {
  if (const char* v = std::getenv("TURMELL_IMU_SIZE")) {
    const double f = std::atof(v);
    if (f > 0.0) return f;
  }
  return 1.0;
}

TrialRun runTrial(InjectedFault fault, int sensor, TrialKind kind, std::uint64_t seed) {
  SimulatorOptions o;
  o.trial = kind;
  o.scriptSeconds = kTrialSeconds;
  o.seed = seed;
  // Uncalibrated gyros (±2 °/s): the check measures their biases over the leading rest.
  o.gyroBias_dps = simulatedGyroBiases(seed);
  o.faults.injected.kind = fault;
  o.faults.injected.sensor = sensor;
  const double size = faultSize();
  o.faults.injected.slack_mm *= size;
  o.faults.injected.snag_mm *= size;
  o.faults.injected.slipRotation_deg *= size;
  o.faults.injected.slipShift_base *= size;
  const MovementScript script = MovementScript::make(kind, kTrialSeconds, o.script);
  const auto window = faultWindow(script);
  o.faults.injected.start_s = window->first;
  o.faults.injected.end_s = window->second;
  const SimulatedRecording r = simulateRecording(o, kTrialSeconds);
  PipelineOptions po;
  po.pose = PoseMethod::LeastSquares;
  Pipeline pipeline(o.profile, po);
  PipelineOutput out;
  pipeline.feed(r.bytes, 0, out);
  pipeline.finish(out);
  TrialRun run;
  run.check = device::crossCheckTrial(o.profile, crossCheckSamples(out.samples));
  for (const TruthSample& t : r.truth) run.faultySamples += t.faulty ? 1 : 0;
  return run;
}

// Whether the check names the injected fault: the wire faults by kind and sensor.
bool named(const device::ImuCrossCheck& c, InjectedFault fault, int sensor) {
  for (const device::ImuFault& f : c.faults) {
    switch (fault) {
      case InjectedFault::Slack:
        if (f.kind == device::ImuFaultKind::WireSlack && f.sensor == sensor) return true;
        break;
      case InjectedFault::Snag:
        if (f.kind == device::ImuFaultKind::WireSnag && f.sensor == sensor) return true;
        break;
      case InjectedFault::BaseSlip:
        if (f.kind == device::ImuFaultKind::BaseSlip) return true;
        break;
      case InjectedFault::None:
        break;
    }
  }
  return false;
}

// TURMELL_IMU_TRIALS=N runs the documented, longer study (docs/device.md).
constexpr const char* kTrialsVariable = "TURMELL_IMU_TRIALS";

struct Rate {
  int hits = 0, trials = 0;
  double fraction() const { return trials ? static_cast<double>(hits) / trials : 0.0; }
};

Rate detectionRate(InjectedFault fault, int trials, std::uint64_t seedBase) {
  Rate rate;
  for (int i = 0; i < trials; ++i) {
    const TrialKind kind = i % 2 == 0 ? TrialKind::Flexion : TrialKind::Inversion;
    const int sensor = i % device::kSensorCount;
    const TrialRun r = runTrial(fault, sensor, kind, seedBase + static_cast<std::uint64_t>(i));
    ++rate.trials;
    const bool hit = named(r.check, fault, sensor);
    rate.hits += hit ? 1 : 0;
    if (!hit) {
      QString found;
      for (const auto& f : r.check.faults)
        found += QStringLiteral(" %1(%2, size %3, evidence %4)")
                     .arg(device::faultKindWord(f.kind))
                     .arg(f.sensor)
                     .arg(f.size)
                     .arg(f.evidence);
      std::printf("miss: %s sensor %d %s seed %llu:%s\n", injectedFaultName(fault), sensor,
                  trialKindName(kind), static_cast<unsigned long long>(seedBase + i),
                  qPrintable(found));
    }
  }
  std::printf("%s: %d of %d trials named\n", injectedFaultName(fault), rate.hits, rate.trials);
  return rate;
}

TEST(ImuCrossCheck, CleanTrialsRaiseNoFault) {
  const int trials = test::studySize(kTrialsVariable, 16);
  Rate alarms;
  double maxStatistic = 0.0;
  for (int i = 0; i < trials; ++i) {
    const TrialKind kind = i % 2 == 0 ? TrialKind::Flexion : TrialKind::Inversion;
    const TrialRun r = runTrial(InjectedFault::None, 0, kind, 1000 + static_cast<std::uint64_t>(i));
    ASSERT_TRUE(r.check.available) << qPrintable(r.check.reason);
    EXPECT_EQ(r.faultySamples, 0);
    ++alarms.trials;
    alarms.hits += r.check.faults.empty() ? 0 : 1;
    double trialMax = 0.0;
    for (const auto& s : r.check.perSample) trialMax = std::max(trialMax, s.statistic);
    if (trialMax > 40.0) std::printf("seed %d: largest statistic %.1f\n", 1000 + i, trialMax);
    maxStatistic = std::max(maxStatistic, trialMax);
    if (!r.check.faults.empty())
      std::printf("false alarm: %s seed %d: %s sensor %d\n", trialKindName(kind), 1000 + i,
                  device::faultKindWord(r.check.faults.front().kind),
                  r.check.faults.front().sensor);
  }
  std::printf("clean: %d false alarms in %d trials; largest statistic %.2f\n", alarms.hits,
              alarms.trials, maxStatistic);
  EXPECT_LE(alarms.fraction(), 0.01 + 1e-9);
}

TEST(ImuCrossCheck, NamesASlackWire) {
  const Rate r = detectionRate(InjectedFault::Slack, test::studySize(kTrialsVariable, 7), 2000);
  EXPECT_GE(r.fraction(), 0.95);
}

TEST(ImuCrossCheck, NamesASnaggedWire) {
  const Rate r = detectionRate(InjectedFault::Snag, test::studySize(kTrialsVariable, 7), 3000);
  EXPECT_GE(r.fraction(), 0.95);
}

TEST(ImuCrossCheck, FindsASlippingBase) {
  const Rate r = detectionRate(InjectedFault::BaseSlip, test::studySize(kTrialsVariable, 8), 4000);
  EXPECT_GE(r.fraction(), 0.95);
}

}  // namespace
}  // namespace turmell::acquisition
