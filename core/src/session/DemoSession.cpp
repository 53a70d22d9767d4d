#include "turmell/session/DemoSession.h"

#include <QDateTime>
#include <algorithm>

#include "SessionLog.h"
#include "turmell/acquisition/CrossCheckInput.h"
#include "turmell/acquisition/MovementScript.h"
#include "turmell/acquisition/Pipeline.h"
#include "turmell/acquisition/SimulatedDevice.h"
#include "turmell/analysis/Simulator.h"
#include "turmell/device/DeviceProfile.h"
#include "turmell/session/DeviceCalibration.h"
#include "turmell/session/SampleRecords.h"
#include "turmell/session/SessionAnalysis.h"
#include "turmell/session/TrialKinds.h"
#include "turmell/storage/CaptureWriter.h"

namespace turmell::session {
namespace {

constexpr double kNeutralSeconds = 3.0;
// One movement (0 → +peak → −peak → 0, 4 s) with the script's rests of 1.5 s either side.
constexpr double kMovementTrialSeconds = 8.0;
constexpr std::uint64_t kHostStep_us = 10000;  // the host reads the port every 10 ms

// SplitMix64: independent, reproducible seeds for the trials from the demo's seed.
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

acquisition::SimulatorOptions simulatorOptions(const device::DeviceProfile& profile,
                                               const DemoOptions& demo, storage::TrialKind kind,
                                               double seconds, std::uint64_t seed) {
  acquisition::SimulatorOptions o;
  o.trial = scriptKind(kind);
  o.scriptSeconds = seconds;
  o.seed = seed;
  o.profile = profile;
  o.anthropometry = demo.anthropometry;
  o.leftAnkle = demo.side == storage::Side::Left;
  o.script = demo.script;
  return o;
}

struct TrialRecording {
  qint64 trialId = 0;
  storage::CaptureSummary summary;
  QString error;
  device::ImuCrossCheck check;
};

// One trial through the real data path: the simulated device's bytes, read by the host every
// 10 ms, through the decoder and the pipeline (least-squares pose) into the capture writer.
TrialRecording recordTrial(storage::ClinicalRecords& records, qint64 sessionId,
                           storage::TrialKind kind, const acquisition::SimulatorOptions& sim,
                           double seconds, qint64 startedAt_ms) {
  TrialRecording out;
  const storage::WriteResult t = records.beginTrial(sessionId, kind, startedAt_ms);
  if (!t) {
    out.error =
        QStringLiteral("cannot begin the %1 trial: %2").arg(storage::toString(kind), t.error);
    return out;
  }
  out.trialId = t.id;
  acquisition::PipelineOptions pipelineOptions;
  pipelineOptions.pose = acquisition::PoseMethod::LeastSquares;
  pipelineOptions.keepRawFrames = true;
  acquisition::Pipeline pipeline(sim.profile, pipelineOptions);
  acquisition::SimulatedDevice device(sim);
  storage::CaptureWriter writer(records.database().config(), t.id);
  acquisition::PipelineOutput output;
  std::vector<device::CrossCheckSample> checked;
  const std::uint64_t end_us = static_cast<std::uint64_t>(seconds * 1e6);
  const qint64 hostStart_us = startedAt_ms * 1000;
  for (std::uint64_t now = kHostStep_us; now <= end_us && !writer.hasFailed();
       now += kHostStep_us) {
    const std::vector<std::uint8_t> bytes = device.advanceTo(now);
    output.clear();
    pipeline.feed(bytes, hostStart_us + static_cast<qint64>(now), output);
    for (const acquisition::Sample& s : output.samples) {
      const SampleRecords r = toRecords(s);
      writer.push(r.raw);
      writer.push(r.pose);
      checked.push_back(acquisition::crossCheckSample(s));
    }
  }
  output.clear();
  pipeline.finish(output);
  for (const acquisition::Sample& s : output.samples) {
    const SampleRecords r = toRecords(s);
    writer.push(r.raw);
    writer.push(r.pose);
    checked.push_back(acquisition::crossCheckSample(s));
  }
  // The IMUs check the wires (the simulator's wire noise and the device's EWMA weight).
  device::CrossCheckOptions checkOptions;
  checkOptions.wireNoise_mm = sim.wireNoise_mm;
  checkOptions.ewmaAlpha = sim.alpha_q8 / 256.0;
  out.check = device::crossCheckTrial(sim.profile, checked, checkOptions);
  out.summary = writer.finish(storage::TrialStatus::Complete);
  if (!out.summary.error.isEmpty())
    out.error = QStringLiteral("storing the %1 trial failed: %2")
                    .arg(storage::toString(kind), out.summary.error);
  else if (out.summary.finalStatus != storage::TrialStatus::Complete)
    out.error = QStringLiteral("the %1 trial ended %2")
                    .arg(storage::toString(kind), storage::toString(out.summary.finalStatus));
  return out;
}

}  // namespace

QString demoPatientIdentifier(const QString& name) {
  QString id = QStringLiteral("DEMO-");
  bool dash = false;
  for (const QChar c : name.trimmed().toUpper()) {
    if (c.isLetterOrNumber()) {
      id += c;
      dash = false;
    } else if (!dash) {
      id += QLatin1Char('-');
      dash = true;
    }
  }
  while (id.endsWith(QLatin1Char('-')) && id.size() > 5) id.chop(1);
  return id;
}

DemoOutcome runDemoSession(storage::ClinicalRecords& records, const DemoOptions& options) {
  DemoOutcome out;
  const QString name = options.patientName.trimmed();
  if (name.isEmpty()) {
    out.error = QStringLiteral("the demo patient's name is empty");
    return out;
  }
  if (options.neutralTrials < 1 || options.flexionTrials < 1 || options.inversionTrials < 1) {
    out.error = QStringLiteral("the demo needs at least one trial of each kind");
    return out;
  }
  if (records.database().config().backend == storage::Backend::Sqlite &&
      records.database().config().sqlitePath == QLatin1String(":memory:")) {
    out.error = QStringLiteral(
        "the demo needs a database file (the capture writer opens its own "
        "connection)");
    return out;
  }
  const int trialCount = options.neutralTrials + options.flexionTrials + options.inversionTrials;
  const QDateTime startedAt =
      options.startedAt.isValid() ? options.startedAt.toUTC() : QDateTime::currentDateTimeUtc();
  auto progress = [&](int done, const QString& stage) {
    if (!options.progress) return true;
    return options.progress(static_cast<double>(done) / (trialCount + 1), stage);
  };

  // Patient, examiner, device and its nominal calibration.
  const QString identifier =
      options.patientIdentifier.isEmpty() ? demoPatientIdentifier(name) : options.patientIdentifier;
  if (const auto p = records.patientByIdentifier(identifier)) {
    out.patientId = p->id;
  } else {
    storage::Patient fresh;
    fresh.identifier = identifier;
    fresh.name = name;
    fresh.height_mm = 1750.0;
    fresh.notes = QStringLiteral("Simulated patient of the demo session.");
    const storage::WriteResult w = records.addPatient(fresh);
    if (!w) {
      out.error = QStringLiteral("cannot create the demo patient: %1").arg(w.error);
      return out;
    }
    out.patientId = w.id;
  }
  const storage::WriteResult examiner = records.ensureExaminer(options.examinerName);
  if (!examiner) {
    out.error = QStringLiteral("cannot store the examiner: %1").arg(examiner.error);
    return out;
  }
  out.examinerId = examiner.id;

  const device::DeviceProfile nominal = device::defaultDeviceProfile();
  const acquisition::SimulatorOptions base;
  const QString serial = announcedDeviceSerial(base.deviceSerial, true);
  const storage::WriteResult dev =
      records.ensureDevice(serial, QString::fromUtf8(device::toJson(nominal)));
  if (!dev) {
    out.error = QStringLiteral("cannot store the simulated device: %1").arg(dev.error);
    return out;
  }
  out.deviceId = dev.id;
  storage::Calibration calibration;
  calibration.deviceId = dev.id;
  calibration.examinerId = examiner.id;
  calibration.calibratedAt = startedAt.addSecs(-600);
  for (std::size_t i = 0; i < nominal.sensors.size() && i < calibration.sensors.size(); ++i) {
    const device::WireCalibration& c = nominal.sensors[i].calibration;
    storage::SensorCalibration s;
    s.sensor = static_cast<int>(i);
    s.offset_mm = c.offset_mm;
    s.scale_mm_per_count = 1.0 / c.counts_per_mm;
    calibration.sensors[i] = s;
  }
  const storage::WriteResult cal = records.addCalibration(calibration);
  if (!cal) {
    out.error = QStringLiteral("cannot store the nominal calibration: %1").arg(cal.error);
    return out;
  }
  // The session measures with the calibration in use, found by the rule the GUI and the CLI
  // use (it is the one just stored: the device's newest).
  const CalibrationChoice inUse =
      findCalibrationInUse(records, serial, QDateTime::currentDateTimeUtc(), 0);
  QString problem;
  const std::optional<device::DeviceProfile> calibrated =
      profileForChoice(nominal, inUse, &problem);
  if (!inUse.usable() || !calibrated) {
    out.error = QStringLiteral("the calibration in use of %1 cannot be used: %2")
                    .arg(serial, problem.isEmpty() ? inUse.error : problem);
    return out;
  }
  const device::DeviceProfile& profile = *calibrated;
  out.calibrationId = inUse.calibration->id;

  // The session and its registration.
  storage::Session session;
  session.patientId = out.patientId;
  session.side = options.side;
  session.startedAt = startedAt;
  session.examinerId = examiner.id;
  session.deviceId = dev.id;
  session.calibrationId = out.calibrationId;
  session.notes = QStringLiteral("Simulated demo session (seed %1).").arg(options.seed);
  const storage::WriteResult s = records.addSession(session);
  if (!s) {
    out.error = QStringLiteral("cannot create the session: %1").arg(s.error);
    return out;
  }
  out.sessionId = s.id;
  {
    // The simulated patient's malleoli at rest (eqs. 42–43 read backwards, mirrored for a left
    // ankle).
    const acquisition::SimulatedDevice device(simulatorOptions(
        profile, options, storage::TrialKind::Neutral, kNeutralSeconds, mixSeed(options.seed, 0)));
    storage::Registration reg;
    reg.sessionId = s.id;
    reg.mmp_mm = device.mmp_base();
    reg.mlp_mm = device.mlp_base();
    reg.registeredAt = startedAt;
    const storage::WriteResult r = records.addRegistration(reg);
    if (!r) {
      out.error = QStringLiteral("cannot store the registration: %1").arg(r.error);
      return out;
    }
    out.registrationId = r.id;
  }

  // The trials, in the GUI's plan order: neutral first, then flexion, then inversion.
  std::vector<storage::TrialKind> plan;
  plan.insert(plan.end(), static_cast<std::size_t>(options.neutralTrials),
              storage::TrialKind::Neutral);
  plan.insert(plan.end(), static_cast<std::size_t>(options.flexionTrials),
              storage::TrialKind::Flexion);
  plan.insert(plan.end(), static_cast<std::size_t>(options.inversionTrials),
              storage::TrialKind::Inversion);
  qint64 clock_ms = startedAt.toMSecsSinceEpoch();
  bool faultPending = options.fault.kind != acquisition::InjectedFault::None;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const storage::TrialKind kind = plan[i];
    if (!progress(static_cast<int>(i),
                  QStringLiteral("recording the %1 trial").arg(storage::toString(kind)))) {
      out.error = QStringLiteral("cancelled");
      return out;
    }
    const double seconds =
        kind == storage::TrialKind::Neutral ? kNeutralSeconds : kMovementTrialSeconds;
    acquisition::SimulatorOptions sim =
        simulatorOptions(profile, options, kind, seconds, mixSeed(options.seed, i + 1));
    const bool injected = faultPending && kind == options.faultTrial;
    if (injected) {
      const auto window = acquisition::faultWindow(
          acquisition::MovementScript::make(sim.trial, seconds, sim.script));
      sim.faults.injected = options.fault;
      sim.faults.injected.start_s = window ? window->first : 0.0;
      sim.faults.injected.end_s = window ? window->second : 0.0;
      faultPending = false;
    }
    const TrialRecording t = recordTrial(records, s.id, kind, sim, seconds, clock_ms);
    if (t.trialId) {
      out.trialIds.push_back(t.trialId);
      out.imuChecks.push_back(
          {t.trialId, kind, t.check.available, t.check.reason, t.check.faults, injected});
    }
    if (!t.error.isEmpty()) {
      out.error = t.error;
      return out;
    }
    qCDebug(lcSession) << "demo trial" << t.trialId << storage::toString(kind)
                       << t.summary.samplesStored << "samples";
    clock_ms += static_cast<qint64>(seconds * 1000.0) + 1000;
  }

  if (!progress(trialCount, QStringLiteral("analysing the session"))) {
    out.error = QStringLiteral("cancelled");
    return out;
  }
  AnalysisOutcome analysis = analyseSession(records, s.id, options.fit);
  out.fit = std::move(analysis.fit);
  out.analysisImuChecks = std::move(analysis.imuChecks);
  out.resultId = analysis.resultId;
  out.error = analysis.error;
  if (out.ok())
    qCInfo(lcSession) << "demo session" << out.sessionId << "of patient" << out.patientId
                      << "stored, result" << out.resultId;
  return out;
}

DemoVisitsOutcome runDemoVisits(storage::ClinicalRecords& records,
                                const DemoVisitsOptions& options) {
  DemoVisitsOutcome out;
  if (options.visits < 1 || options.visits > 12) {
    out.error = QStringLiteral("the demo makes 1 to 12 visits, not %1").arg(options.visits);
    return out;
  }
  if (options.intervalDays < 1 || options.intervalDays > 365) {
    out.error = QStringLiteral("the days between visits must be 1 to 365");
    return out;
  }
  if (!(options.firstFraction > 0.0 && options.firstFraction <= 1.0 && options.lastFraction > 0.0 &&
        options.lastFraction <= 1.0)) {
    out.error = QStringLiteral("the involved side's fractions of the ROM must be in (0, 1]");
    return out;
  }
  const int sessions = 2 * options.visits;
  // Visits at 09:00 UTC of their day: both sides an hour apart, on the same day.
  QDateTime first =
      options.firstVisit.isValid()
          ? options.firstVisit.toUTC()
          : QDateTime(QDateTime::currentDateTimeUtc().date().addDays(
                          -static_cast<qint64>(options.visits - 1) * options.intervalDays),
                      QTime(9, 0), Qt::UTC);
  const kinematics::Anthropometry leftAnthropometry = analysis::withNaturalAsymmetry(
      options.anthropometry, options.asymmetry_deg, mixSeed(options.seed, 1000));
  for (int v = 0; v < options.visits; ++v) {
    const double t = options.visits > 1 ? static_cast<double>(v) / (options.visits - 1) : 1.0;
    const double fraction =
        options.firstFraction + t * (options.lastFraction - options.firstFraction);
    for (const storage::Side side : {storage::Side::Right, storage::Side::Left}) {
      DemoOptions d;
      d.patientName = options.patientName;
      d.patientIdentifier = options.patientIdentifier;
      d.examinerName = options.examinerName;
      d.side = side;
      d.seed =
          mixSeed(options.seed, static_cast<std::uint64_t>(2 * v + (side == storage::Side::Left)));
      d.fit = options.fit;
      d.anthropometry = side == storage::Side::Left ? leftAnthropometry : options.anthropometry;
      d.script = options.script;
      if (side == options.involved) {
        d.script.flexionAmplitude_deg *= fraction;
        d.script.inversionAmplitude_deg *= fraction;
      }
      d.startedAt = first.addDays(static_cast<qint64>(v) * options.intervalDays)
                        .addSecs(side == storage::Side::Right ? 0 : 3600);
      const int done = static_cast<int>(out.sessions.size());
      if (options.progress)
        d.progress = [&, done](double f, const QString& stage) {
          return options.progress((done + f) / sessions,
                                  QStringLiteral("visit %1 of %2, %3 ankle: %4")
                                      .arg(v + 1)
                                      .arg(options.visits)
                                      .arg(storage::toString(side), stage));
        };
      DemoOutcome o = runDemoSession(records, d);
      const bool ok = o.ok();
      const QString error = o.error;
      out.patientId = o.patientId;
      out.sessions.push_back(std::move(o));
      if (!ok) {
        out.error =
            QStringLiteral("visit %1, %2 ankle: %3").arg(v + 1).arg(storage::toString(side), error);
        return out;
      }
      if (done == 0) {
        // Record the involved side once the patient exists.
        auto p = records.patient(out.patientId);
        if (!p) {
          out.error = QStringLiteral("cannot read the demo patient back");
          return out;
        }
        p->involvedSide = options.involved;
        if (p->diagnosis.isEmpty())
          p->diagnosis = QStringLiteral("Simulated ankle sprain (demo), %1 side")
                             .arg(storage::toString(options.involved));
        const storage::WriteResult w = records.updatePatient(*p);
        if (!w) {
          out.error = QStringLiteral("cannot record the involved side: %1").arg(w.error);
          return out;
        }
      }
    }
  }
  return out;
}

}  // namespace turmell::session
