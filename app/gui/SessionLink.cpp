#include "SessionController.h"

#include <QDateTime>
#include <QLoggingCategory>
#include <algorithm>
#include <cmath>

#include "WizardSource.h"
#include "turmell/analysis/Registration.h"
#include "turmell/analysis/TrialQuality.h"
#include "turmell/analysis/TwoAxisModel.h"
#include "turmell/kinematics/Anthropometry.h"
#include "turmell/storage/CalibrationInUse.h"
#include "turmell/ui/CalibrationWizard.h"
#include "turmell/ui/CaptureView.h"
#include "turmell/ui/NoticeBar.h"
#include "turmell/ui/PlatformView.h"
#include "turmell/ui/RegistrationWizard.h"

// The device link: connecting, the calibration in use for the connected device, the calibration
// and registration wizards, and the live angles shown while a trial is armed.
namespace turmell::app {

Q_LOGGING_CATEGORY(lcCalibration, "turmell.gui.calibration")

void SessionController::connectTo(const ui::ConnectionRequest& request) {
  // The demo's records (one single-user administrator, a published password) are for the
  // simulated device: a patient measured on the real device belongs in records with accounts,
  // as `turmell-cli capture --port` refuses too.
  if (request.kind == ui::LinkKind::Device && m_access == storage::AccessMode::SingleUser) {
    m_window.notice()->showNotice(
        tr("These are the demo's records, for the simulated device only: measure patients on "
           "the device in records with accounts (choose them in File ▸ Settings…, then start "
           "Turmell again)."),
        ui::NoticeBar::Level::Warning);
    return;
  }
  m_lastConnection = request;
  m_window.notice()->clearNotice();
  m_deviceSerial.clear();  // until the device announces itself (then the calibration is found)
  switch (request.kind) {
    case ui::LinkKind::Simulated:
      QMetaObject::invokeMethod(m_worker, [w = m_worker] { w->openSimulated(false); });
      break;
    case ui::LinkKind::Device:
      m_settings.lastPort = request.port;
      m_settings.lastBaud = request.baud;
      QMetaObject::invokeMethod(
          m_worker, [w = m_worker, request] { w->openSerial(request.port, request.baud); });
      break;
    case ui::LinkKind::Replay:
      QMetaObject::invokeMethod(m_worker,
                                [w = m_worker, request] { w->openReplay(request.replayFile); });
      break;
    case ui::LinkKind::Disconnected:
      break;
  }
  if (request.kind == ui::LinkKind::Replay) loadCalibrationInUse(true);
}

QString SessionController::deviceSerial() const {
  if (!m_deviceSerial.isEmpty()) return m_deviceSerial;
  return m_nominalProfile ? m_nominalProfile->serial : m_profile.serial;
}

void SessionController::loadCalibrationInUse(bool connecting) {
  if (!m_nominalProfile) m_nominalProfile = m_profile;
  const QString serial = deviceSerial();
  m_calibration = {};
  m_calibration.deviceSerial = serial;
  if (m_records) {
    const QDateTime now = QDateTime::currentDateTimeUtc();
    // Nothing connected: the serial is the profile's, the device expected here.
    const bool connected =
        !m_deviceSerial.isEmpty() || m_linkStatus.kind != ui::LinkKind::Disconnected;
    m_calibration = session::findCalibrationInUse(*m_records, serial, now,
                                                  m_settings.calibrationMaxAgeDays, connected);
    if (!m_calibration.usable() && m_demo && connecting &&
        m_lastConnection.kind == ui::LinkKind::Simulated) {
      storeDemoCalibration(serial);
      m_calibration =
          session::findCalibrationInUse(*m_records, serial, now, m_settings.calibrationMaxAgeDays);
    }
  }
  QString problem;
  std::optional<device::DeviceProfile> profile =
      session::profileForChoice(*m_nominalProfile, m_calibration, &problem);
  if (!profile) {
    m_window.notice()->showNotice(
        tr("The stored calibration cannot be used (%1); the device is not calibrated.")
            .arg(problem),
        ui::NoticeBar::Level::Warning);
    m_calibration.calibration.reset();
    profile = *m_nominalProfile;
  }
  m_profile = *profile;
  QMetaObject::invokeMethod(m_worker, [w = m_worker, p = *profile] { w->setProfile(p); });
  // The IMU rest check of the same calibration: the cross-check's gyro biases.
  std::array<Eigen::Vector3d, 2> biases{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  if (m_calibration.usable()) {
    for (std::size_t k = 0; k < biases.size(); ++k) {
      if (m_calibration.calibration->imus[k])
        biases[k] = m_calibration.calibration->imus[k]->gyroBias_dps;
    }
  }
  QMetaObject::invokeMethod(m_worker, [w = m_worker, biases] { w->setGyroBiases(biases); });

  if (m_calibration.calibration) {
    const storage::CalibrationWarning& warning = m_calibration.warning;
    if (warning.any()) qCWarning(lcCalibration).noquote() << warning.message;
    if (warning.otherDevice) {
      m_window.notice()->showNotice(
          tr("The only calibration on record belongs to device %1, not to %2: calibrate this "
             "device (Device ▸ Calibrate) before measuring.")
              .arg(m_calibration.calibrationSerial, serial),
          ui::NoticeBar::Level::Warning);
    } else if (warning.tooOld) {
      m_window.notice()->showNotice(
          tr("The calibration in use is %n day(s) old, older than the %1-day limit: recalibrate "
             "the device (Device ▸ Calibrate).",
             nullptr, warning.ageDays)
              .arg(m_settings.calibrationMaxAgeDays),
          ui::NoticeBar::Level::Warning);
    }
  } else if (connecting) {
    qCWarning(lcCalibration).noquote() << "device" << serial << "is not calibrated";
    m_window.notice()->showNotice(tr("Device %1 is not calibrated: run Device ▸ Calibrate before "
                                     "measuring.")
                                      .arg(serial),
                                  ui::NoticeBar::Level::Warning);
  }
  updateContext();
}

void SessionController::storeDemoCalibration(const QString& serial) {
  // The demo's simulated device has the sensors of acquisition::simulatedTrueCalibration; a
  // real calibration with the wizard finds the same values (tests/ui/CalibrationWizardTest).
  device::DeviceProfile truth = *m_nominalProfile;
  const auto calibration =
      acquisition::simulatedTrueCalibration(*m_nominalProfile, LinkWorker::kSimulatorSeed);
  for (std::size_t i = 0; i < truth.sensors.size(); ++i) {
    truth.sensors[i].calibration = calibration[i];
  }
  const auto device = m_records->ensureDevice(serial, QString::fromUtf8(device::toJson(truth)));
  if (!device) return;
  storage::Calibration c = storage::calibrationRecord(truth);
  c.deviceId = device.id;
  if (const auto examiner = m_records->ensureExaminer(tr("Demo examiner")))
    c.examinerId = examiner.id;
  c.calibratedAt = QDateTime::currentDateTimeUtc();
  const auto biases = acquisition::simulatedGyroBiases(LinkWorker::kSimulatorSeed);
  for (std::size_t k = 0; k < 2; ++k) {
    storage::ImuCalibration imu;
    imu.gyroBias_dps = biases[k];
    imu.gravity_g = 1.0;
    c.imus[k] = imu;
  }
  const auto w = m_records->addCalibration(c);
  if (!w) m_window.notice()->showNotice(w.error, ui::NoticeBar::Level::Error);
}

void SessionController::openCalibrationWizard() {
  if (m_linkStatus.kind == ui::LinkKind::Disconnected) {
    m_window.notice()->showNotice(tr("Connect the device (or the simulated device) first: the "
                                     "calibration reads its sensors."),
                                  ui::NoticeBar::Level::Info);
    return;
  }
  if (!m_nominalProfile) m_nominalProfile = m_profile;
  auto* wizard = new ui::CalibrationWizard(
      *new WizardSource(m_worker, m_linkStatus.kind == ui::LinkKind::Simulated, deviceSerial()),
      m_profile, &m_window);
  wizard->source().setParent(wizard);
  wizard->setAttribute(Qt::WA_DeleteOnClose);
  wizard->setRecords(m_records.get());
  connect(wizard, &ui::CalibrationWizard::calibrationStored, this,
          [this](const ui::CalibrationOutcome& outcome) {
            if (m_records) {
              loadCalibrationInUse();
            } else {
              m_profile = outcome.calibratedProfile;
              const device::DeviceProfile p = m_profile;
              QMetaObject::invokeMethod(m_worker, [w = m_worker, p] { w->setProfile(p); });
              storage::Calibration c;
              c.calibratedAt = outcome.calibratedAt;
              m_calibration = {};
              m_calibration.deviceSerial = outcome.deviceSerial;
              m_calibration.calibrationSerial = outcome.deviceSerial;
              m_calibration.calibration = c;
              updateContext();
            }
            m_window.notice()->showNotice(tr("The new calibration is stored and in use."),
                                          ui::NoticeBar::Level::Info);
          });
  wizard->open();
}

void SessionController::openRegistrationWizard() {
  if (!m_workspace) {
    m_window.notice()->showNotice(tr("Select or create a session first: the registration "
                                     "belongs to the session."),
                                  ui::NoticeBar::Level::Info);
    return;
  }
  if (m_linkStatus.kind == ui::LinkKind::Disconnected) {
    m_window.notice()->showNotice(tr("Connect the device (or the simulated device) first: the "
                                     "registration reads its sensors."),
                                  ui::NoticeBar::Level::Info);
    return;
  }
  if (!m_nominalProfile) m_nominalProfile = m_profile;
  kinematics::Anthropometry anthropometry;
  if (m_patient && m_patient->height_mm) anthropometry.height_mm = *m_patient->height_mm;
  auto* wizard = new ui::RegistrationWizard(
      *new WizardSource(m_worker, m_linkStatus.kind == ui::LinkKind::Simulated, deviceSerial()),
      m_profile, anthropometry, &m_window);
  wizard->source().setParent(wizard);
  wizard->setAttribute(Qt::WA_DeleteOnClose);
  wizard->setRecords(m_records.get(), m_workspace->session.id);
  connect(wizard, &ui::RegistrationWizard::registrationStored, this,
          [this](const ui::RegistrationOutcome& o) {
            const auto mmp = o.registration->mmp_base_mm;
            const auto mlp = o.registration->mlp_base_mm;
            const auto tc = o.tcInitial;
            const auto st = o.stInitial;
            QMetaObject::invokeMethod(
                m_worker, [w = m_worker, mmp, mlp, tc, st] { w->setOverlay(mmp, mlp, tc, st); });
            refreshWorkspace();
            m_window.notice()->showNotice(tr("The malleoli are registered with this session."),
                                          ui::NoticeBar::Level::Info);
          });
  wizard->open();
}

void SessionController::resetLiveRange(ui::TrialKind kind) {
  m_liveKind = kind;
  m_liveRange_deg.reset();
  QString source, why;
  if (!liveModel(&source, &why)) m_window.captureView()->setLiveAngles(std::nullopt, why);
}

const analysis::TwoAxisModel* SessionController::liveModel(QString* source, QString* why) {
  if (m_model) {
    *source = tr("last fit of this session");
    return &*m_model;
  }
  if (!m_workspace) {
    *why = tr("Live angles need a session.");
    return nullptr;
  }
  if (m_registrationModelGeneration != m_generation) {
    m_registrationModelGeneration = m_generation;
    m_registrationModel.reset();
    if (m_workspace->registration && m_records) {
      // The neutral pose: the mean of the session's first included neutral trial.
      std::vector<kinematics::PlatformPoints> neutral;
      for (const storage::Trial& t : m_workspace->trials) {
        if (t.kind != storage::TrialKind::Neutral || t.status != storage::TrialStatus::Complete ||
            t.excluded)
          continue;
        for (const storage::PoseRecord& p : m_records->poses(t.id)) {
          if (p.status != storage::PoseStatus::Ok) continue;
          kinematics::PlatformPoints pts;
          pts.A = p.A_mm;
          pts.B = p.B_mm;
          pts.C = p.C_mm;
          pts.PM = (p.A_mm + p.B_mm + p.C_mm) / 3.0;
          neutral.push_back(pts);
        }
        break;
      }
      const std::optional<kinematics::PlatformPoints> mean = analysis::meanPose(neutral);
      const analysis::RegistrationResult r = analysis::computeRegistration(
          m_workspace->registration->mmp_mm, m_workspace->registration->mlp_mm,
          kinematics::Anthropometry{});
      if (mean && r.ok) {
        analysis::TwoAxisModel m;
        m.tc = geometry::Line{r.estimate.r1, r.estimate.omega1.normalized()};
        m.st = geometry::Line{r.estimate.r2, r.estimate.omega2.normalized()};
        m.neutral = *mean;
        m_registrationModel = m;
      }
    }
  }
  if (m_registrationModel) {
    *source = tr("registration's initial axes (before the first fit)");
    return &*m_registrationModel;
  }
  *why = !m_workspace->registration
             ? tr("Live angles appear once the malleoli are registered (or after a fit).")
             : tr("Live angles appear after the neutral trial.");
  return nullptr;
}

void SessionController::updateLiveAngles(const ui::PlatformViewState& view) {
  if (!view.platform_base_mm) return;
  QString source, why;
  const analysis::TwoAxisModel* model = liveModel(&source, &why);
  if (!model) return;
  const auto& v = *view.platform_base_mm;
  kinematics::PlatformPoints observed;
  observed.A = v[0];
  observed.B = v[1];
  observed.C = v[2];
  observed.PM = v[3];
  const std::optional<analysis::JointAngles> a =
      analysis::inverseKinematics(*model, observed, m_liveStart_deg);
  if (!a) return;
  m_liveStart_deg = {a->theta1_deg, a->theta2_deg};
  const double along = m_liveKind == ui::TrialKind::Inversion ? a->theta2_deg : a->theta1_deg;
  if (!m_liveRange_deg)
    m_liveRange_deg = std::pair{along, along};
  else
    m_liveRange_deg = std::pair{std::min(m_liveRange_deg->first, along),
                                std::max(m_liveRange_deg->second, along)};
  ui::CaptureView::LiveAngles live;
  live.theta1_deg = a->theta1_deg;
  live.theta2_deg = a->theta2_deg;
  live.reachedMin_deg = m_liveRange_deg->first;
  live.reachedMax_deg = m_liveRange_deg->second;
  live.targetRange_deg =
      m_liveKind == ui::TrialKind::Neutral ? 0.0 : ui::TrialQuality{}.minRange_deg;
  live.source = source;
  m_window.captureView()->setLiveAngles(live);
}

}  // namespace turmell::app
