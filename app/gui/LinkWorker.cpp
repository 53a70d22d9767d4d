#include "LinkWorker.h"

#include "EnumMapping.h"

#include <QDateTime>
#include <algorithm>
#include <cmath>

#include "turmell/acquisition/CrossCheckInput.h"
#include "turmell/acquisition/ReplayTransport.h"
#include "turmell/acquisition/SerialTransport.h"
#include "turmell/acquisition/SimulatedTransport.h"
#include "turmell/analysis/AxisFit.h"
#include "turmell/analysis/Simulator.h"
#include "turmell/analysis/TrialQuality.h"
#include "turmell/analysis/TwoAxisModel.h"
#include "turmell/device/AnalysisUse.h"
#include "turmell/geometry/Units.h"
#include "turmell/session/DeviceCalibration.h"
#include "turmell/session/SampleRecords.h"
#include "turmell/session/TrialKinds.h"

namespace turmell::app {

namespace {

constexpr double kHighResidual_mm = 2.0;  // a wire whose length the pose misses by more
constexpr int kTrailSamples = 400;        // 2 s at 200 Hz
constexpr int kTrailStep = 4;
constexpr int kMinTrialSamples = 20;  // 0.1 s at 200 Hz
// The IMU cross-check while recording: every second, and never more than a tenth of the link
// thread's time (the check re-reads the whole trial so far, so its cost grows with the trial).
constexpr int kLiveCheckInterval_ms = 1000;
constexpr int kLiveCheckDutyFactor = 10;

ui::ImuFaultKind faultKind(device::ImuFaultKind kind) {
  switch (kind) {
    case device::ImuFaultKind::WireSlack:
      return ui::ImuFaultKind::WireSlack;
    case device::ImuFaultKind::WireSnag:
      return ui::ImuFaultKind::WireSnag;
    case device::ImuFaultKind::BaseSlip:
      return ui::ImuFaultKind::BaseSlip;
    case device::ImuFaultKind::ImuDisagreement:
      break;
  }
  return ui::ImuFaultKind::Disagreement;
}

}  // namespace

LinkWorker::LinkWorker(device::DeviceProfile profile, acquisition::JerkTriggerOptions trigger)
    : m_profile(std::move(profile)), m_triggerOptions(trigger), m_publish(this) {
  // m_publish is a child, so it moves to the link thread with the worker.
  // The parts of the 3D view that never move: module centres and wire exits.
  std::array<Eigen::Vector3d, 3> sums{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                      Eigen::Vector3d::Zero()};
  std::array<int, 3> counts{0, 0, 0};
  double radius = 0.0;
  for (const device::Sensor& s : m_profile.sensors) {
    const int m = std::clamp(s.module - 'A', 0, 2);
    sums[std::size_t(m)] += s.anchor_base_mm;
    ++counts[std::size_t(m)];
    radius = std::max(radius, s.anchor_base_mm.head<2>().norm());
    ui::WireState w;
    w.id = s.id;
    w.exit_base_mm = s.anchor_base_mm;
    w.end_base_mm = s.anchor_base_mm;
    m_view.wires.push_back(w);
  }
  for (int m = 0; m < 3; ++m) {
    if (counts[std::size_t(m)] > 0) {
      m_view.moduleCentres_base_mm[std::size_t(m)] = sums[std::size_t(m)] / counts[std::size_t(m)];
    }
  }
  m_view.baseRadius_mm = radius + 50.0;
  m_publish.setInterval(kPublishInterval_ms);
  connect(&m_publish, &QTimer::timeout, this, &LinkWorker::publish);
}

LinkWorker::~LinkWorker() { close(); }

void LinkWorker::attach(acquisition::Transport* transport, ui::LinkKind kind) {
  // The least-squares pose uses all seven wires (the analytic one three per vertex): about 5 mm
  // instead of 17 mm at vertex C under 0.5 mm wire noise (docs/device.md), at 7 µs a sample.
  acquisition::PipelineOptions pipeline;
  pipeline.pose = acquisition::PoseMethod::LeastSquares;
  m_link = std::make_unique<acquisition::DeviceLink>(m_profile, pipeline, m_triggerOptions);
  m_transport.reset(transport);
  m_kind = kind;
  m_lost = false;
  m_bootId = -1;
  connect(m_link.get(), &acquisition::DeviceLink::sampleReady, this, &LinkWorker::onSample);
  connect(m_link.get(), &acquisition::DeviceLink::identified, this,
          [this](const protocol::IdentifyPayload& identity) {
            emit deviceIdentified(session::announcedDeviceSerial(
                identity.deviceSerial, m_kind == ui::LinkKind::Simulated));
          });
  connect(m_link.get(), &acquisition::DeviceLink::trialStarted, this, [this](quint64) {
    if (m_armed && *m_armed != ui::TrialKind::Neutral && !m_collecting) {
      startCollecting(m_lastTime_s);
    }
  });
  connect(m_link.get(), &acquisition::DeviceLink::trialEnded, this,
          [this](const acquisition::TrialWindow& w) {
            if (m_collecting && m_armed && *m_armed != ui::TrialKind::Neutral) {
              finishCollecting(w.end_us);
            }
          });
  connect(transport, &acquisition::Transport::stateChanged, this, &LinkWorker::onState);
  m_everConnected = false;
  m_lastError.clear();
  connect(transport, &acquisition::Transport::errorOccurred, this, [this](const QString& message) {
    m_lastError = message;
    emit linkProblem(message, false);
  });
  m_link->setTransport(transport);
  transport->open();
  m_link->startStreaming();
  m_rateClock.start();
  m_rateSamples = 0;
  m_publish.start();
}

void LinkWorker::openSimulated(bool fast) {
  close();
  m_fastSimulation = fast;
  restartSimulation(ui::TrialKind::Neutral);
}

void LinkWorker::restartSimulation(ui::TrialKind kind) {
  acquisition::SimulatorOptions device;
  device.profile = m_profile;
  device.trial = session::scriptKind(toStorage(kind));
  device.scriptSeconds = kind == ui::TrialKind::Neutral ? 4.0 : 8.0;
  device.seed = 7 + static_cast<std::uint64_t>(kind);
  if (m_leftAnkle) {
    device.leftAnkle = true;
    device.anthropometry =
        analysis::withNaturalAsymmetry(device.anthropometry, kNaturalAsymmetry_deg, kSimulatorSeed);
  }
  // Real sensors differ from the nominal profile; a calibration finds out by how much.
  if (!m_simulatedTruth)
    m_simulatedTruth = acquisition::simulatedTrueCalibration(m_profile, kSimulatorSeed);
  device.trueCalibration = m_simulatedTruth;
  device.gyroBias_dps = acquisition::simulatedGyroBiases(kSimulatorSeed);
  if (m_simulatedFault && m_simulatedFault->trial == kind) {
    const auto window = acquisition::faultWindow(
        acquisition::MovementScript::make(device.trial, device.scriptSeconds, device.script));
    if (window) {
      device.faults.injected.kind = m_simulatedFault->kind;
      device.faults.injected.sensor = m_simulatedFault->sensor;
      device.faults.injected.start_s = window->first;
      device.faults.injected.end_s = window->second;
    }
  }
  acquisition::SimulatedTransportOptions options;
  options.realTime = !m_fastSimulation;
  options.fastStep_ms = 25.0;
  const bool keepArm = m_armed.has_value();
  const auto armed = m_armed;
  if (m_link) {
    m_link->setTransport(nullptr);
  }
  m_transport.reset();
  attach(new acquisition::SimulatedTransport(device, options), ui::LinkKind::Simulated);
  if (keepArm) m_armed = armed;
  applySimulatedFixtures();
}

void LinkWorker::setSimulatedSide(bool leftAnkle) {
  if (leftAnkle == m_leftAnkle) return;
  m_leftAnkle = leftAnkle;
  if (m_kind == ui::LinkKind::Simulated && m_transport)
    restartSimulation(m_armed.value_or(ui::TrialKind::Neutral));
}

void LinkWorker::setGyroBiases(const std::array<Eigen::Vector3d, 2>& bias_dps) {
  m_checkOptions.imu.gyroBias_dps = bias_dps;
}

void LinkWorker::setSimulatedFault(acquisition::InjectedFault fault, int sensor,
                                   ui::TrialKind trial) {
  if (fault == acquisition::InjectedFault::None) {
    m_simulatedFault.reset();
  } else {
    m_simulatedFault =
        SimulatedFault{fault, std::clamp(sensor, 0, device::kSensorCount - 1), trial};
  }
}

void LinkWorker::startSteady(quint64 token) {
  m_steadyOn = true;
  m_steadyToken = token;
  m_steadyReader.reset();
  if (!m_steadyTimer) {
    m_steadyTimer = new QTimer(this);
    m_steadyTimer->setInterval(kSteadyInterval_ms);
    connect(m_steadyTimer, &QTimer::timeout, this,
            [this] { emit steadyReading(m_steadyReader.reading(), m_steadyToken); });
  }
  m_steadyTimer->start();
}

void LinkWorker::stopSteady() {
  m_steadyOn = false;
  if (m_steadyTimer) m_steadyTimer->stop();
  m_steadyReader.reset();
}

void LinkWorker::simulateJig(int wire, double length_mm) {
  if (wire >= 0 && wire < device::kSensorCount) {
    m_jig = acquisition::JigHold{wire, length_mm};
  } else {
    m_jig.reset();
  }
  applySimulatedFixtures();
}

void LinkWorker::simulateTip(ui::SimulatedTip tip) {
  m_tip = tip;
  applySimulatedFixtures();
}

void LinkWorker::applySimulatedFixtures() {
  if (m_kind != ui::LinkKind::Simulated || !m_transport) return;
  acquisition::SimulatedDevice& d =
      static_cast<acquisition::SimulatedTransport*>(m_transport.get())->device();
  d.setJig(m_jig);
  switch (m_tip) {
    case ui::SimulatedTip::Attached:
      d.setReferenceTip(std::nullopt);
      break;
    case ui::SimulatedTip::Mmp:
      d.setReferenceTip(d.mmp_base());
      break;
    case ui::SimulatedTip::Mlp:
      d.setReferenceTip(d.mlp_base());
      break;
  }
}

void LinkWorker::setProfile(const device::DeviceProfile& profile) {
  if (!m_simulatedTruth) {
    m_simulatedTruth = acquisition::simulatedTrueCalibration(m_profile, kSimulatorSeed);
  }
  m_profile = profile;
  if (m_kind == ui::LinkKind::Simulated) {
    restartSimulation(m_armed.value_or(ui::TrialKind::Neutral));
  } else if (m_link) {
    emit linkProblem(tr("The new calibration is used from the next connection: reconnect the "
                        "device."),
                     false);
  }
}

void LinkWorker::openSerial(const QString& port, int baud) {
  close();
  acquisition::SerialOptions options;
  options.portPath = port;
  options.baud = baud;
  attach(new acquisition::SerialTransport(options), ui::LinkKind::Device);
}

void LinkWorker::openReplay(const QString& path) {
  close();
  acquisition::ReplayOptions options;
  options.realTime = true;
  attach(new acquisition::ReplayTransport(path, options), ui::LinkKind::Replay);
}

void LinkWorker::close() {
  m_publish.stop();
  if (m_collecting) finishCollecting(std::nullopt);
  if (m_link) m_link->setTransport(nullptr);
  if (m_transport) m_transport->close();
  m_transport.reset();
  m_link.reset();
  m_kind = ui::LinkKind::Disconnected;
  LiveBatch b;
  b.view = m_view;
  emit batch(b);
}

void LinkWorker::arm(ui::TrialKind kind, qint64 trialId, storage::CaptureWriter* writer) {
  m_armed = kind;
  m_trialId = trialId;
  m_writer = writer;
  m_collecting = false;
  m_poses.clear();
  m_poseTimes_us.clear();
  m_residuals.clear();
  m_checkSamples.clear();
  m_armedAt_s = -1.0;
  if (m_kind == ui::LinkKind::Simulated) restartSimulation(kind);
}

void LinkWorker::disarm() {
  m_armed.reset();
  m_collecting = false;
  m_writer = nullptr;
}

void LinkWorker::manualStart() {
  if (m_armed && !m_collecting) startCollecting(m_lastTime_s);
}

void LinkWorker::manualStop() {
  if (m_collecting) finishCollecting(std::nullopt);
}

void LinkWorker::setOverlay(std::optional<Eigen::Vector3d> mmp, std::optional<Eigen::Vector3d> mlp,
                            std::optional<ui::AxisLine> tc, std::optional<ui::AxisLine> st) {
  m_view.mmp_base_mm = mmp;
  m_view.mlp_base_mm = mlp;
  m_view.tcAxis = tc;
  m_view.stAxis = st;
  LiveBatch b;
  b.view = m_view;
  b.link.kind = m_kind;
  emit batch(b);
}

void LinkWorker::onState(acquisition::TransportState state) {
  using acquisition::TransportState;
  if (state == TransportState::Reconnecting && !m_lost) {
    m_lost = true;
    if (m_collecting) finishCollecting(std::nullopt);
    // A port that never opened is not a lost link: say why it does not open (a wrong or absent
    // port, permissions), or the examiner waits for a device that is not there.
    emit linkProblem(
        m_everConnected ? tr("The device link was lost; reconnecting automatically…")
        : m_lastError.isEmpty()
            ? tr("Cannot open %1; retrying automatically…").arg(m_transport->description())
            : tr("Cannot open %1 (%2); retrying automatically…")
                  .arg(m_transport->description(), m_lastError),
        true);
  } else if (state == TransportState::Connected) {
    m_everConnected = true;
    if (!m_lost) return;
    m_lost = false;
    emit linkRestored();
  } else if (state == TransportState::Failed) {
    emit linkProblem(tr("The device link failed: %1").arg(m_transport->description()), true);
  } else if (state == TransportState::Finished) {
    m_link->finish();
    emit linkProblem(tr("The replay reached its end."), false);
  }
}

void LinkWorker::onSample(const acquisition::Sample& s) {
  // One time axis across reboots (the device clock restarts at each boot).
  const double device_s = static_cast<double>(s.deviceTime_us) * 1e-6;
  if (m_bootId != s.bootId) {
    m_timeBase_s = m_bootId < 0 && m_lastTime_s == 0.0 ? -device_s : m_lastTime_s + 0.05 - device_s;
    m_bootId = s.bootId;
  }
  const double t = m_timeBase_s + device_s;
  m_lastTime_s = t;
  ++m_rateSamples;
  if (m_steadyOn) m_steadyReader.add(s);

  ui::LiveSample live;
  live.time_s = t;
  for (int i = 0; i < device::kSensorCount; ++i)
    live.lengths_mm[std::size_t(i)] = s.lengths_mm[std::size_t(i)];
  live.relativeAcceleration = s.relativeAccel_g().norm();
  live.jerk = m_link ? m_link->trigger().jerk_gps() : 0.0;
  m_pending.append(live);

  // The 3D view: the latest pose, its per-wire warnings and the trails.
  std::array<double, device::kSensorCount> residual{};
  if (s.poseOk) {
    const device::WireLengths modelled = m_profile.lengthsFor(s.vertices_base);
    for (int i = 0; i < device::kSensorCount; ++i) {
      residual[std::size_t(i)] = modelled[std::size_t(i)] - s.lengths_mm[std::size_t(i)];
    }
    const auto& v = s.vertices_base;
    m_view.platform_base_mm = std::array<Eigen::Vector3d, 4>{v.A, v.B, v.C, v.PM};
    if (s.frameNumber % kTrailStep == 0) {
      m_trail.push_back({v.A, v.B, v.C, v.PM});
      while (m_trail.size() > kTrailSamples / kTrailStep) m_trail.pop_front();
    }
  }
  for (int i = 0; i < device::kSensorCount && i < static_cast<int>(m_view.wires.size()); ++i) {
    const device::Sensor& sensor = m_profile.sensors[std::size_t(i)];
    ui::WireState& w = m_view.wires[std::size_t(i)];
    const double l = s.lengths_mm[std::size_t(i)];
    w.outOfRange = l < sensor.minLength_mm || l > sensor.maxLength_mm;
    w.highResidual = s.poseOk && std::abs(residual[std::size_t(i)]) > kHighResidual_mm;
    w.residual_mm = s.poseOk ? residual[std::size_t(i)] : 0.0;
    w.residualLimit_mm = kHighResidual_mm;
    if (s.poseOk) w.end_base_mm = device::vertexOf(s.vertices_base, sensor.vertex);
  }

  // The trial being captured.
  if (m_armed && m_armedAt_s < 0.0) m_armedAt_s = t;
  if (m_armed && *m_armed == ui::TrialKind::Neutral && !m_collecting && t - m_armedAt_s > 0.5) {
    startCollecting(t);  // a neutral trial is a stretch of rest, not a movement
  }
  if (m_collecting) {
    if (s.poseOk) {
      m_poses.push_back(analysis::makePose(session::analysisTrial(toStorage(*m_armed)),
                                           s.vertices_base.A, s.vertices_base.B,
                                           s.vertices_base.C));
      m_poseTimes_us.push_back(s.deviceTime_us);
      double sum = 0.0;
      for (double r : residual) sum += r * r;
      m_residuals.push_back(std::sqrt(sum / device::kSensorCount));
    }
    ++m_samplesCollected;
    m_checkSamples.push_back(acquisition::crossCheckSample(s));
    if (m_writer) {
      const session::SampleRecords r = session::toRecords(s);
      m_writer->push(r.raw);
      m_writer->push(r.pose);
    }
    if (*m_armed == ui::TrialKind::Neutral && t - m_collectStart_s >= kNeutralSeconds) {
      finishCollecting(std::nullopt);
    }
  }
}

void LinkWorker::startCollecting(double time_s) {
  m_collecting = true;
  m_samplesCollected = 0;
  m_checkSamples.clear();
  m_liveCheckClock.start();
  m_liveCheckCost_ms = 0;
  m_collectStart_s = time_s;
  emit trialStarted(time_s);
}

void LinkWorker::finishCollecting(std::optional<std::uint64_t> end_us) {
  m_collecting = false;
  if (end_us) {
    // The trigger confirms the end after its hold time: drop the rest after the movement.
    while (!m_poseTimes_us.empty() && m_poseTimes_us.back() > *end_us) {
      m_poseTimes_us.pop_back();
      m_poses.pop_back();
      m_residuals.pop_back();
    }
  }
  emit trialEnded(m_lastTime_s);
  CapturedTrial trial;
  trial.kind = m_armed.value_or(ui::TrialKind::Neutral);
  trial.trialId = m_trialId;
  trial.poses = m_poses;
  trial.quality = judge(m_poses, m_residuals);
  // The count on screen is the count stored: every sample handed to the writer.
  trial.quality.samples = static_cast<int>(m_samplesCollected);
  trial.quality.imu = checkImus(true);
  if (trial.kind == ui::TrialKind::Neutral && !m_poses.empty()) {
    std::vector<kinematics::PlatformPoints> points;
    points.reserve(m_poses.size());
    for (const auto& p : m_poses) points.push_back(p.points);
    m_neutral = analysis::meanPose(points);
  }
  m_armed.reset();
  m_writer = nullptr;
  emit trialCaptured(trial);
}

ui::TrialQuality LinkWorker::judge(const std::vector<analysis::LabelledPose>& poses,
                                   const std::vector<double>& residuals) const {
  const ui::TrialKind kind = m_armed.value_or(ui::TrialKind::Neutral);
  std::vector<kinematics::PlatformPoints> points;
  points.reserve(poses.size());
  for (const auto& p : poses) points.push_back(p.points);
  analysis::TrialQualityLimits limits;
  limits.minSamples = kMinTrialSamples;
  const analysis::TrialQuality core = analysis::assessTrial(session::analysisTrial(toStorage(kind)),
                                                            points, residuals, m_neutral, limits);
  ui::TrialQuality q;
  q.kind = kind;
  q.samples = core.samples;
  q.minSamples = core.minSamples;
  q.rangeCovered_deg = core.rangeCovered_deg;
  q.minRange_deg = kind == ui::TrialKind::Neutral ? 0.0 : limits.minRange_deg;
  q.residual_mm = core.residual_mm;
  q.maxResidual_mm = limits.maxResidual_mm;
  q.otherJointMoved_deg = core.otherJointMoved_deg;
  q.maxOtherJoint_deg = limits.maxOtherJoint_deg;
  if (kind != ui::TrialKind::Neutral && !core.referenceIsNeutral && !poses.empty()) {
    q.note = tr("No neutral trial yet: the range is measured from the trial's first pose.");
  }
  return q;
}

ui::ImuCheck LinkWorker::checkImus(bool whatTheAnalysisDoes) const {
  // The documented wire noise, the device's default EWMA weight and the calibration's gyro
  // biases: the options the session analysis checks the stored trial with
  // (session/TrialImuCheck.h), so that the samples left out here are the ones it leaves out.
  const device::ImuCrossCheck check =
      device::crossCheckTrial(m_profile, m_checkSamples, m_checkOptions);
  ui::ImuCheck out;
  out.available = check.available;
  out.reason = check.reason;
  out.checkedSamples = check.samples;
  // What the analysis does with the trial's samples (device/AnalysisUse.h, the function the
  // stored trial's analysis calls): re-solves a named wire's samples from the six others where
  // they fix the pose, turns a slipped base back, leaves out the rest of what the check flagged.
  if (whatTheAnalysisDoes) {
    const device::AnalysisUse use =
        device::analysisUse(m_profile, m_checkSamples, check, m_checkOptions);
    out.excludedSamples = use.leftOut;
    out.repairedSamples = use.repaired;
    if (use.repaired > 0 && use.repair.wire >= 0 && use.repair.wire < device::kSensorCount)
      out.repairedWithout = m_profile.sensors[static_cast<std::size_t>(use.repair.wire)].id;
    if (use.reframe.applied) {
      out.reframedSamples = use.reframed;
      out.slipRotation_deg = use.reframe.rotation_deg;
    }
  }
  if (m_checkSamples.empty()) return out;
  const auto last = static_cast<int>(m_checkSamples.size()) - 1;
  const auto timeOf = [&](int i) {
    return m_checkSamples[static_cast<std::size_t>(std::clamp(i, 0, last))].imu.time_s -
           m_checkSamples.front().imu.time_s;
  };
  for (const device::ImuFault& f : check.faults) {
    ui::ImuFaultView v;
    v.kind = faultKind(f.kind);
    if (f.sensor >= 0 && f.sensor < device::kSensorCount)
      v.sensor = m_profile.sensors[static_cast<std::size_t>(f.sensor)].id;
    v.from_s = timeOf(f.firstSample);
    v.to_s = timeOf(f.lastSample);
    v.size = f.size;
    out.faults.push_back(v);
  }
  return out;
}

void LinkWorker::publish() {
  const qint64 elapsed = m_rateClock.elapsed();
  if (elapsed >= 1000) {
    m_rate_hz = 1000.0 * static_cast<double>(m_rateSamples) / static_cast<double>(elapsed);
    m_rateSamples = 0;
    m_rateClock.restart();
  }
  LiveBatch b;
  b.samples = std::move(m_pending);
  m_pending.clear();
  for (int k = 0; k < 4; ++k) {
    auto& trail = m_view.trails_base_mm[std::size_t(k)];
    trail.clear();
    for (const auto& p : m_trail) trail.push_back(p[std::size_t(k)]);
  }
  b.view = m_view;
  b.link.kind = m_lost ? ui::LinkKind::Disconnected : m_kind;
  b.link.reconnecting = m_lost;
  b.link.frameRate_hz = m_rate_hz;
  b.link.description = m_transport ? m_transport->description() : QString();
  if (m_link) b.link.droppedFrames = static_cast<qint64>(m_link->counters().decoder.framesMissing);
  emit batch(b);
  if (m_collecting) {
    emit trialRecording(static_cast<int>(m_samplesCollected), m_lastTime_s - m_collectStart_s);
    const qint64 interval =
        std::max<qint64>(kLiveCheckInterval_ms, kLiveCheckDutyFactor * m_liveCheckCost_ms);
    if (m_liveCheckClock.isValid() && m_liveCheckClock.elapsed() >= interval) {
      QElapsedTimer cost;
      cost.start();
      emit trialImuCheck(checkImus(false));
      m_liveCheckCost_ms = cost.elapsed();
      m_liveCheckClock.restart();
    }
  }
}

}  // namespace turmell::app
