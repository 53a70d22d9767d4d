#include "turmell/report/ReportData.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "ReportLog.h"
#include "turmell/Version.h"
#include "turmell/session/DeviceCalibration.h"
#include "turmell/session/TrialKinds.h"

namespace turmell::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

kinematics::PlatformPoints pointsOf(const storage::PoseRecord& p) {
  kinematics::PlatformPoints pts;
  pts.A = p.A_mm;
  pts.B = p.B_mm;
  pts.C = p.C_mm;
  pts.PM = (p.A_mm + p.B_mm + p.C_mm) / 3.0;
  return pts;
}

bool usable(const storage::PoseRecord& p) { return p.status == storage::PoseStatus::Ok; }

// The newest of a session's results: latest computedAt, then highest id.
std::optional<storage::Result> newest(const std::vector<storage::Result>& results) {
  std::optional<storage::Result> best;
  for (const storage::Result& r : results) {
    if (!best || r.computedAt > best->computedAt ||
        (r.computedAt == best->computedAt && r.id > best->id))
      best = r;
  }
  return best;
}

// θ of every ok pose, warm-started from the previous pose of the trial. `fitted` (when given:
// a trial whose IMU check changed what the fit used) maps a pose's device sequence to its
// vertices as the fit saw them; a pose it lacks was left out of the fit and gets no θ.
void solveAngles(const analysis::TwoAxisModel& model, TrialReport& t,
                 const std::map<qint64, kinematics::PlatformPoints>* fitted = nullptr) {
  t.theta_deg.assign(t.poses.size(), Eigen::Vector2d(kNaN, kNaN));
  Eigen::Vector2d start(0.0, 0.0);
  double sum2 = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.poses.size(); ++i) {
    if (!usable(t.poses[i])) continue;
    kinematics::PlatformPoints points = pointsOf(t.poses[i]);
    if (fitted) {
      const auto it =
          t.poses[i].deviceSequence ? fitted->find(*t.poses[i].deviceSequence) : fitted->end();
      if (it == fitted->end()) continue;
      points = it->second;
    }
    const auto ik = analysis::inverseKinematics(model, points, start);
    if (!ik) continue;
    t.theta_deg[i] = Eigen::Vector2d(ik->theta1_deg, ik->theta2_deg);
    start = t.theta_deg[i];
    sum2 += ik->rms_mm * ik->rms_mm;
    ++n;
  }
  if (n > 0) t.modelResidual_mm = std::sqrt(sum2 / n);
}

// This side's visits up to and including `session`, with the changes and symmetry days of those
// visits only (see ReportData::progress).
std::optional<session::PatientProgress> progressUpTo(storage::ClinicalRecords& records,
                                                     const storage::Session& session) {
  session::ProgressOptions options;
  options.side = session.side;
  session::PatientProgress p = session::patientProgress(records, session.patientId, options);
  if (!p.ok()) return std::nullopt;
  const auto it =
      std::find_if(p.visits.begin(), p.visits.end(),
                   [&](const session::ProgressVisit& v) { return v.sessionId == session.id; });
  if (it == p.visits.end() || it == p.visits.begin()) return std::nullopt;
  p.visits.erase(it + 1, p.visits.end());
  std::vector<analysis::ClinicalSummary> summaries;
  for (const session::ProgressVisit& v : p.visits) summaries.push_back(v.clinical);
  p.changes = analysis::changesOverVisits(summaries, options.repeatability);
  const QDate day = session.startedAt.toUTC().date();
  std::erase_if(p.symmetry, [&](const session::SymmetryVisit& s) { return s.date > day; });
  return p;
}

}  // namespace

std::vector<Eigen::Vector2d> ReportData::fitAngles_deg() const {
  std::vector<Eigen::Vector2d> out;
  for (const TrialReport& t : trials) {
    if (!t.usedInFit) continue;
    for (const Eigen::Vector2d& a : t.theta_deg)
      if (a.allFinite()) out.push_back(a);
  }
  return out;
}

std::optional<ReportData> loadReportData(storage::ClinicalRecords& records, qint64 sessionId,
                                         QString* error) {
  auto fail = [&](const QString& message) -> std::optional<ReportData> {
    if (error) *error = message;
    qCWarning(lcReport) << message;
    return std::nullopt;
  };
  const std::optional<storage::Session> session = records.session(sessionId);
  if (!session) {
    if (!records.lastReadError().isEmpty())
      return fail(
          QStringLiteral("cannot read session %1: %2").arg(sessionId).arg(records.lastReadError()));
    return fail(QStringLiteral("session %1 does not exist").arg(sessionId));
  }
  const std::optional<storage::Patient> patient = records.patient(session->patientId);
  if (!patient)
    return fail(QStringLiteral("the patient of session %1 cannot be read").arg(sessionId));

  ReportData d;
  d.session = *session;
  d.patient = *patient;
  d.softwareVersion = QString::fromLatin1(kVersion);
  d.generatedAt = QDateTime::currentDateTimeUtc();
  d.profile = device::defaultDeviceProfile();

  if (session->examinerId) {
    for (const storage::Examiner& e : records.examiners())
      if (e.id == *session->examinerId) d.examiner = e.name;
  }
  if (session->deviceId) {
    for (const storage::Device& dev : records.devices()) {
      if (dev.id != *session->deviceId) continue;
      d.deviceSerial = dev.serial;
      if (!dev.profile.isEmpty()) {
        auto parsed = device::parseDeviceProfile(dev.profile.toUtf8());
        if (auto* p = std::get_if<device::DeviceProfile>(&parsed)) d.profile = *p;
      }
    }
  }

  d.result = newest(records.resultsOfSession(sessionId));
  d.simulated = session::isSimulatedSerial(d.deviceSerial);
  const std::vector<storage::Registration> registrations =
      records.registrationsOfSession(sessionId);
  if (!registrations.empty()) d.registration = registrations.back();

  // The calibration: the one the result or the session names, else the device's newest before
  // the session started.
  std::optional<qint64> calibrationId = session->calibrationId;
  if (d.result && d.result->calibrationId) calibrationId = d.result->calibrationId;
  if (calibrationId) {
    if (const auto c = records.calibration(*calibrationId)) {
      d.calibratedAt = c->calibratedAt;
      d.calibrationId = c->id;
    }
  } else if (session->deviceId) {
    for (const storage::Calibration& c : records.calibrationsOfDevice(*session->deviceId)) {
      if (c.calibratedAt > session->startedAt) continue;
      if (!d.calibratedAt || c.calibratedAt > *d.calibratedAt) {
        d.calibratedAt = c.calibratedAt;
        d.calibrationId = c.id;
      }
    }
  }

  // Trials and their poses.
  std::vector<kinematics::PlatformPoints> neutral;
  for (const storage::Trial& trial : records.trialsOfSession(sessionId)) {
    TrialReport t;
    t.trial = trial;
    t.storedSamples = trial.sampleCount;
    t.poses = records.poses(trial.id);
    t.usedInFit = trial.status == storage::TrialStatus::Complete && !trial.excluded;
    if (t.usedInFit && trial.kind == storage::TrialKind::Neutral)
      for (const storage::PoseRecord& p : t.poses)
        if (usable(p)) neutral.push_back(pointsOf(p));
    d.trials.push_back(std::move(t));
  }
  if (d.result) {
    const QJsonObject parameters = QJsonDocument::fromJson(d.result->parameters.toUtf8()).object();
    d.imuCheckRecorded = parameters.contains(QLatin1String("imu_check"));
    for (const session::TrialImuSummary& c : session::imuCheckOfResult(*d.result))
      for (TrialReport& t : d.trials)
        if (t.trial.id == c.trialId) t.imuCheck = c;
  }
  const std::optional<kinematics::PlatformPoints> neutralMean = analysis::meanPose(neutral);
  for (TrialReport& t : d.trials) {
    std::vector<kinematics::PlatformPoints> pts;
    std::vector<double> residuals;
    bool allResiduals = true;
    for (const storage::PoseRecord& p : t.poses) {
      if (!usable(p)) continue;
      pts.push_back(pointsOf(p));
      if (p.rms_mm)
        residuals.push_back(*p.rms_mm);
      else
        allResiduals = false;
    }
    if (!allResiduals) residuals.clear();
    t.quality =
        analysis::assessTrial(session::analysisTrial(t.trial.kind), pts, residuals, neutralMean);
  }

  if (d.result && neutralMean) {
    analysis::TwoAxisModel model;
    model.tc.point_mm = d.result->tc.point_mm;
    model.tc.direction = d.result->tc.direction.normalized();
    model.st.point_mm = d.result->st.point_mm;
    model.st.direction = d.result->st.direction.normalized();
    model.neutral = *neutralMean;
    d.model = model;
    for (TrialReport& t : d.trials) {
      // A trial the fit used otherwise than stored (the IMUs' rotation fused, a wire re-solved, a
      // slip turned back, samples left out): its angles and model residual from the poses as the
      // fit saw them (with the IMUs' rotation fused only if the stored result's were).
      const bool fused = t.imuCheck && t.imuCheck->fusedSamples > 0;
      const bool changed = t.usedInFit && t.imuCheck && t.imuCheck->checked &&
                           (!t.imuCheck->faults.empty() || fused);
      if (!changed) {
        solveAngles(model, t);
        continue;
      }
      session::TrialImuSummary used;
      std::vector<storage::PoseRecord> poses = session::usedTrialPoses(
          records, t.trial.id, records.samples(t.trial.id), t.poses, &used,
          fused ? session::ImuExclusion::ApplyAndFuse : session::ImuExclusion::Apply);
      used.slipOffset_mm = t.imuCheck->slipOffset_mm;
      std::map<qint64, kinematics::PlatformPoints> fitted;
      for (const storage::PoseRecord& p : session::fittedTrialPoses(std::move(poses), used))
        if (p.deviceSequence) fitted[*p.deviceSequence] = pointsOf(p);
      solveAngles(model, t, &fitted);
    }
  } else {
    for (TrialReport& t : d.trials) t.theta_deg.assign(t.poses.size(), Eigen::Vector2d(kNaN, kNaN));
  }

  // The other side: the latest session of the other ankle that started on or before this
  // session's day (the same visit, or the last before it), else the newest result.
  const QDate day = session->startedAt.toUTC().date();
  std::optional<OtherSide> before;
  for (const storage::Session& s : records.sessionsOfPatient(patient->id)) {
    if (s.side == session->side || s.id == session->id) continue;
    const std::optional<storage::Result> r = newest(records.resultsOfSession(s.id));
    if (!r) continue;
    if (!d.otherSide || r->computedAt > d.otherSide->result.computedAt)
      d.otherSide = OtherSide{s, *r};
    if (s.startedAt.toUTC().date() <= day &&
        (!before || s.startedAt > before->session.startedAt ||
         (s.startedAt == before->session.startedAt && s.id > before->session.id)))
      before = OtherSide{s, *r};
  }
  if (before) d.otherSide = before;
  if (d.result) d.progress = progressUpTo(records, *session);
  return d;
}

}  // namespace turmell::report
