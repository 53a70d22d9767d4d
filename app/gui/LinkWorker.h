#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <QVector>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "turmell/acquisition/DeviceLink.h"
#include "turmell/acquisition/SimulatedDevice.h"
#include "turmell/acquisition/SteadyReading.h"
#include "turmell/acquisition/Transport.h"
#include "turmell/analysis/Poses.h"
#include "turmell/device/DeviceProfile.h"
#include "turmell/device/ImuCrossCheck.h"
#include "turmell/storage/CaptureWriter.h"
#include "turmell/ui/CalibrationSource.h"
#include "turmell/ui/ViewState.h"

// The device side of the application, on a thread of its own: a transport (serial, simulated or
// replay) feeds the core's DeviceLink (pipeline + jerk trigger); this worker collects the trial
// being captured, hands its samples to the records' CaptureWriter as they arrive, and sends the
// GUI what it shows in batches (at most kPublishInterval_ms apart), so the GUI thread never sees
// the 200 Hz stream.
namespace turmell::app {

struct CapturedTrial {
  ui::TrialKind kind = ui::TrialKind::Neutral;
  qint64 trialId = 0;
  std::vector<analysis::LabelledPose> poses;
  ui::TrialQuality quality;
};

struct LiveBatch {
  QVector<ui::LiveSample> samples;
  ui::PlatformViewState view;
  ui::LinkStatus link;
};

class LinkWorker : public QObject {
  Q_OBJECT

 public:
  static constexpr int kPublishInterval_ms = 33;
  static constexpr double kNeutralSeconds = 2.0;  // a neutral trial: this long at rest
  static constexpr int kSteadyInterval_ms = 100;
  // The simulated device's sensors differ from the nominal profile by
  // acquisition::simulatedTrueCalibration(nominal, kSimulatorSeed) and its gyroscopes have
  // acquisition::simulatedGyroBiases(kSimulatorSeed) (docs/gui.md).
  static constexpr std::uint64_t kSimulatorSeed = 2026;
  // How much the simulated left ankle's four axis angles differ from the right one's (σ, °).
  static constexpr double kNaturalAsymmetry_deg = 1.5;

  LinkWorker(device::DeviceProfile profile, acquisition::JerkTriggerOptions trigger);
  ~LinkWorker() override;

 public slots:
  // fast: the simulation runs as fast as the event loop allows (the demo), else in real time.
  void openSimulated(bool fast);
  void openSerial(const QString& port, int baud);
  void openReplay(const QString& path);
  void close();
  // Starts collecting a trial of `kind`; samples go to `writer` (thread-safe; may be null). The
  // simulated device then performs that movement.
  void arm(ui::TrialKind kind, qint64 trialId, storage::CaptureWriter* writer);
  void disarm();
  void manualStart();
  void manualStop();
  // The wizards' steady-reading service: while on, steadyReading() comes about every
  // kSteadyInterval_ms with the window of the latest samples; startSteady() also forgets the
  // window (a fresh one starts) and tags the readings that follow with `token`, so that the
  // receiver can drop readings still queued from before (a window it no longer wants).
  void startSteady(quint64 token = 0);
  void stopSteady();
  // Simulated device only: the calibration jig holds `wire` at `length_mm` (wire < 0 releases
  // it); the reference tip of module A is held on the simulated patient's MMP or MLP or attached
  // to the platform again.
  void simulateJig(int wire, double length_mm);
  void simulateTip(ui::SimulatedTip tip);
  // A new calibration in use: the simulated link restarts with it at once; a device or replay
  // link uses it from its next connection.
  void setProfile(const device::DeviceProfile& profile);
  // The simulated device measures a left ankle (the mirror image of its right one, with the
  // small natural asymmetry of a real pair) or a right one: the session's side. A running
  // simulation restarts with the other ankle.
  void setSimulatedSide(bool leftAnkle);
  // The gyroscope biases of the calibration in use (its IMU rest check; zero without one),
  // which the IMU cross-check subtracts: a trial the trigger starts has no leading rest of its
  // own to measure them from.
  void setGyroBiases(const std::array<Eigen::Vector3d, 2>& bias_dps);
  // Simulated device only: a slack or snagged wire (`sensor` in profile order) or a slipping
  // base in every trial of kind `trial` from now on (acquisition::FaultInjection, in the
  // trial's movement as `turmell-cli demo --fault` puts it); InjectedFault::None removes it.
  // For training and tests: what the IMU cross-check shows when a wire or the base fails.
  void setSimulatedFault(acquisition::InjectedFault fault, int sensor, ui::TrialKind trial);
  // The registration markers and estimated axes drawn in the 3D view.
  void setOverlay(std::optional<Eigen::Vector3d> mmp, std::optional<Eigen::Vector3d> mlp,
                  std::optional<ui::AxisLine> tc, std::optional<ui::AxisLine> st);

 signals:
  void batch(const turmell::app::LiveBatch& batch);
  void trialStarted(double time_s);
  void trialRecording(int samples, double seconds);
  // The IMU cross-check of the samples recorded so far (about once a second while recording).
  void trialImuCheck(const turmell::ui::ImuCheck& check);
  void trialEnded(double time_s);
  void trialCaptured(const turmell::app::CapturedTrial& trial);
  // One line for the notice bar; `lost` when the link went away (it recovers by itself).
  void linkProblem(const QString& message, bool lost);
  void linkRestored();
  // The device announced its serial (session::announcedDeviceSerial: "SIMULATED-1", "TM-…").
  void deviceIdentified(const QString& serial);
  void steadyReading(const turmell::acquisition::SteadyReading& reading, quint64 token);

 private:
  void attach(acquisition::Transport* transport, ui::LinkKind kind);
  void onSample(const acquisition::Sample& sample);
  void onState(acquisition::TransportState state);
  void startCollecting(double time_s);
  void finishCollecting(std::optional<std::uint64_t> end_us);
  void publish();
  void restartSimulation(ui::TrialKind kind);
  ui::TrialQuality judge(const std::vector<analysis::LabelledPose>& poses,
                         const std::vector<double>& residuals) const;

  device::DeviceProfile m_profile;
  acquisition::JerkTriggerOptions m_triggerOptions;
  std::unique_ptr<acquisition::DeviceLink> m_link;
  std::unique_ptr<acquisition::Transport> m_transport;
  ui::LinkKind m_kind = ui::LinkKind::Disconnected;
  bool m_fastSimulation = false;
  bool m_leftAnkle = false;
  QTimer m_publish;
  QElapsedTimer m_rateClock;
  qint64 m_rateSamples = 0;
  double m_rate_hz = 0.0;
  bool m_lost = false;
  bool m_everConnected = false;  // the current transport has been connected at least once
  QString m_lastError;           // the transport's last error message

  // Time axis across reboots, seconds.
  double m_timeBase_s = 0.0;
  double m_lastTime_s = 0.0;
  int m_bootId = -1;

  QVector<ui::LiveSample> m_pending;
  ui::PlatformViewState m_view;
  std::deque<std::array<Eigen::Vector3d, 4>> m_trail;

  // The trial being captured.
  std::optional<ui::TrialKind> m_armed;
  qint64 m_trialId = 0;
  storage::CaptureWriter* m_writer = nullptr;
  bool m_collecting = false;
  double m_collectStart_s = 0.0;
  double m_armedAt_s = -1.0;
  std::vector<analysis::LabelledPose> m_poses;
  qint64 m_samplesCollected = 0;  // samples of the trial handed to the writer (all stored)
  std::vector<std::uint64_t> m_poseTimes_us;
  std::vector<double> m_residuals;
  std::optional<kinematics::PlatformPoints> m_neutral;  // mean of the last neutral trial
  // Every sample of the trial (as stored) as the IMU cross-check reads it, and when it last ran.
  std::vector<device::CrossCheckSample> m_checkSamples;
  device::CrossCheckOptions m_checkOptions;
  QElapsedTimer m_liveCheckClock;
  qint64 m_liveCheckCost_ms = 0;  // what the last live check took
  // The IMU check of the trial so far. `whatTheAnalysisDoes`: also which samples the analysis
  // re-solves or leaves out (device::repairNamedWire), for the trial's end; the live check shows
  // the faults alone and skips that solve.
  ui::ImuCheck checkImus(bool whatTheAnalysisDoes) const;

  // The wizards' steady readings and the simulated fixtures (kept across simulator restarts).
  bool m_steadyOn = false;
  quint64 m_steadyToken = 0;
  acquisition::SteadyReader m_steadyReader;
  QTimer* m_steadyTimer = nullptr;
  std::optional<acquisition::JigHold> m_jig;
  ui::SimulatedTip m_tip = ui::SimulatedTip::Attached;
  std::optional<std::array<device::WireCalibration, device::kSensorCount>> m_simulatedTruth;
  struct SimulatedFault {
    acquisition::InjectedFault kind = acquisition::InjectedFault::None;
    int sensor = 0;
    ui::TrialKind trial = ui::TrialKind::Flexion;
  };
  std::optional<SimulatedFault> m_simulatedFault;
  void applySimulatedFixtures();
};

}  // namespace turmell::app

Q_DECLARE_METATYPE(turmell::app::LiveBatch)
Q_DECLARE_METATYPE(turmell::app::CapturedTrial)
Q_DECLARE_METATYPE(turmell::ui::ImuCheck)
