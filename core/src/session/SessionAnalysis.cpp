#include "turmell/session/SessionAnalysis.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonValue>
#include <array>
#include <cmath>
#include <type_traits>
#include <utility>

#include "SessionLog.h"
#include "turmell/Version.h"
#include "turmell/analysis/ClinicalSummary.h"
#include "turmell/device/DeviceProfile.h"
#include "turmell/session/TrialKinds.h"

Q_LOGGING_CATEGORY(lcSession, "turmell.session", QtInfoMsg)

namespace turmell::session {
namespace {

QJsonArray vectorJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

std::optional<double> finite(double v) {
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

storage::AxisResult axisResult(const analysis::AxisEstimate& a) {
  storage::AxisResult r;
  r.point_mm = a.line.point_mm;
  r.direction = a.line.direction;
  r.directionCi95_deg = finite(a.directionCi95_deg);
  r.pointCi95_mm = finite(a.pointCi95_mm);
  r.plucker = a.plucker.asVector();
  r.sagittalPointValid = a.sagittalPointValid;
  r.identifiable = a.identifiable;
  r.reason = a.reason;
  r.range_deg = a.range_deg;
  r.directionCovariance_rad2 = analysis::angleCovariance_rad2(a);
  return r;
}

// The identifiability and residual limits beyond the three above, by their JSON keys.
template <typename Options>
auto doubleLimits(Options& o) {
  using Value = std::conditional_t<std::is_const_v<Options>, const double*, double*>;
  return std::array<std::pair<const char*, Value>, 15>{{
      {"min_axis_separation_deg", &o.minAxisSeparation_deg},
      {"collapse_separation_deg", &o.collapseSeparation_deg},
      {"max_angle_correlation", &o.maxAngleCorrelation},
      {"max_ci_to_separation", &o.maxCiToSeparation},
      {"max_outlier_fraction", &o.maxOutlierFraction},
      {"ambiguity_chi2", &o.ambiguityChi2},
      {"ambiguity_angle_deg", &o.ambiguityAngle_deg},
      {"max_dorsiflexion_deg", &o.maxDorsiflexion_deg},
      {"max_plantarflexion_deg", &o.maxPlantarflexion_deg},
      {"max_inversion_deg", &o.maxInversion_deg},
      {"max_eversion_deg", &o.maxEversion_deg},
      {"max_rms_mm", &o.maxRms_mm},
      {"heavy_tail_ratio", &o.heavyTailRatio},
      {"bootstrap_below_excitation_deg", &o.bootstrapBelowExcitation_deg},
      {"bootstrap_below_separation_deg", &o.bootstrapBelowSeparation_deg},
  }};
}

std::optional<device::ImuFaultKind> faultKindFromWord(const QString& word) {
  for (const device::ImuFaultKind k :
       {device::ImuFaultKind::WireSlack, device::ImuFaultKind::WireSnag,
        device::ImuFaultKind::BaseSlip, device::ImuFaultKind::ImuDisagreement})
    if (word == QLatin1String(device::faultKindWord(k))) return k;
  return std::nullopt;
}

// Largest integer a JSON number (a double) holds exactly.
constexpr double kMaxExactJsonInteger = 9007199254740992.0;  // 2^53

}  // namespace

bool isAcceptedTrial(const storage::Trial& trial) {
  return trial.status == storage::TrialStatus::Complete && !trial.excluded;
}

bool isUsedPose(const storage::PoseRecord& pose) { return pose.status == storage::PoseStatus::Ok; }

SessionInput readSessionInput(storage::ClinicalRecords& records, qint64 sessionId,
                              ImuExclusion imu) {
  SessionInput in;
  in.sessionId = sessionId;
  const auto s = records.session(sessionId);
  if (!s) {
    const QString readError = records.lastReadError();
    in.error = readError.isEmpty()
                   ? QStringLiteral("session %1 does not exist").arg(sessionId)
                   : QStringLiteral("session %1 cannot be read: %2").arg(sessionId).arg(readError);
    return in;
  }
  in.calibrationId = s->calibrationId;
  const auto registrations = records.registrationsOfSession(sessionId);
  if (!registrations.empty()) in.registrationId = registrations.back().id;
  for (const storage::Trial& t : records.trialsOfSession(sessionId)) {
    if (!isAcceptedTrial(t)) continue;
    in.trialIds.push_back(t.id);
    const analysis::Trial kind = analysisTrial(t.kind);
    TrialImuSummary summary;
    const std::vector<storage::PoseRecord> used = usedTrialPoses(records, t.id, &summary, imu);
    // A re-expressed slip: one offset group per trial, numbered by the trial's place.
    const int group = static_cast<int>(in.trialIds.size()) - 1;
    for (std::size_t k = 0; k < used.size(); ++k) {
      const storage::PoseRecord& p = used[k];
      in.poses.push_back(analysis::makePose(kind, p.A_mm, p.B_mm, p.C_mm));
      if (k < summary.slipProgress.size() && summary.slipProgress[k]) {
        in.poses.back().offsetGroup = group;
        in.poses.back().offsetScale = *summary.slipProgress[k];
      }
    }
    if (!summary.checked)
      qCInfo(lcSession) << "trial" << t.id << "used whole, no IMU check:" << summary.reason;
    else if (!summary.faults.empty())
      qCInfo(lcSession) << "trial" << t.id << describeImuCheck(summary);
    in.imuChecks.push_back(std::move(summary));
  }
  qCDebug(lcSession) << "session" << sessionId << ":" << in.trialIds.size() << "accepted trials,"
                     << in.poses.size() << "poses";
  return in;
}

std::vector<storage::PoseRecord> usedTrialPoses(storage::ClinicalRecords& records, qint64 trialId,
                                                TrialImuSummary* summary, ImuExclusion imu) {
  return usedTrialPoses(records, trialId, records.samples(trialId), records.poses(trialId), summary,
                        imu);
}

std::vector<storage::PoseRecord> usedTrialPoses(storage::ClinicalRecords& records, qint64 trialId,
                                                const std::vector<storage::RawSample>& samples,
                                                std::vector<storage::PoseRecord> poses,
                                                TrialImuSummary* summary, ImuExclusion imu) {
  device::CrossCheckOptions options;
  options.fuseImuRotation = imu == ImuExclusion::ApplyAndFuse;
  const StoredTrialCheck check = checkStoredTrial(records, trialId, samples, poses, options);
  const bool apply = imu != ImuExclusion::Ignore;
  TrialImuSummary s;
  s.trialId = trialId;
  s.checked = check.available;
  s.reason = check.reason;
  s.faults = check.storedFaults;
  if (apply) s.repairRefused = check.repairRefused;
  std::erase_if(poses, [&](const storage::PoseRecord& p) {
    if (!isUsedPose(p)) return true;
    ++s.okPoses;
    if (apply && check.excludes(p)) {
      ++s.excludedSamples;
      return true;
    }
    return false;
  });
  if (!apply) {
    if (summary) *summary = std::move(s);
    return poses;
  }
  const auto place = [](storage::PoseRecord& p, const auto& v) {
    p.A_mm = v.A_mm;
    p.B_mm = v.B_mm;
    p.C_mm = v.C_mm;
  };
  if (!check.reframedPoses.empty()) {
    s.slipRotation_deg = check.slipRotation_deg;
    s.slipProgress.assign(poses.size(), std::nullopt);
  }
  for (std::size_t k = 0; k < poses.size(); ++k) {
    storage::PoseRecord& p = poses[k];
    if (const StoredTrialCheck::RepairedPose* r = check.repairOf(p)) {
      place(p, *r);
      ++s.repairedSamples;
    } else if (const StoredTrialCheck::FusedPose* f = check.fusionOf(p)) {
      place(p, *f);
      ++s.fusedSamples;
    } else if (const StoredTrialCheck::ReframedPose* t = check.reframeOf(p)) {
      place(p, *t);
      s.slipProgress[k] = t->progress;
      ++s.reframedSamples;
      s.fusedSamples += t->fused ? 1 : 0;
    }
  }
  if (s.repairedSamples > 0) s.repairedWithout = check.repairedWithoutId;
  s.reframeRefused = check.reframeRefused;
  if (summary) *summary = std::move(s);
  return poses;
}

std::vector<storage::PoseRecord> fittedTrialPoses(std::vector<storage::PoseRecord> used,
                                                  const TrialImuSummary& summary) {
  if (!summary.slipOffset_mm || summary.slipProgress.size() != used.size()) return used;
  for (std::size_t k = 0; k < used.size(); ++k) {
    if (!summary.slipProgress[k]) continue;
    const Eigen::Vector3d shift = *summary.slipProgress[k] * *summary.slipOffset_mm;
    used[k].A_mm += shift;
    used[k].B_mm += shift;
    used[k].C_mm += shift;
  }
  return used;
}

QString describeImuCheck(const TrialImuSummary& c) {
  if (!c.checked) return QStringLiteral("not checked by the IMUs (%1): used whole").arg(c.reason);
  if (c.faults.empty()) return QStringLiteral("IMU check clean");
  QString line = describeFaults(c.faults);
  if (c.repairedSamples > 0)
    line += QStringLiteral("; re-solved without wire %1 for %2 samples")
                .arg(c.repairedWithout)
                .arg(c.repairedSamples);
  if (c.reframedSamples > 0)
    line += QStringLiteral("; %1 samples turned back by the base's %2° (its shift fitted)")
                .arg(c.reframedSamples)
                .arg(c.slipRotation_deg, 0, 'f', 1);
  if (!c.reframeRefused.isEmpty())
    line += QStringLiteral("; the slip is not re-expressed: %1").arg(c.reframeRefused);
  if ((c.repairedSamples == 0 && c.reframedSamples == 0) || c.excludedSamples > 0)
    line += QStringLiteral("; %1 of %2 samples left out of the fit")
                .arg(c.excludedSamples)
                .arg(c.okPoses);
  if (c.repairRefused > 0)
    line += QStringLiteral(" (%1 not re-solved: the six other wires do not fix the pose there)")
                .arg(c.repairRefused);
  return line;
}

QJsonObject imuCheckToJson(const std::vector<TrialImuSummary>& checks) {
  QJsonArray trials;
  int excluded = 0;
  int repaired = 0;
  int reframed = 0;
  int fused = 0;
  int unchecked = 0;
  for (const TrialImuSummary& c : checks) {
    QJsonArray faults;
    for (const StoredFault& f : c.faults)
      faults.append(QJsonObject{
          {QStringLiteral("kind"), QString::fromLatin1(device::faultKindWord(f.fault.kind))},
          {QStringLiteral("sensor"),
           f.sensorId.isEmpty() ? QJsonValue(QJsonValue::Null) : QJsonValue(f.sensorId)},
          {QStringLiteral("first_s"), f.first_s},
          {QStringLiteral("last_s"), f.last_s}});
    QJsonObject t{{QStringLiteral("trial"), static_cast<double>(c.trialId)},
                  {QStringLiteral("checked"), c.checked},
                  {QStringLiteral("faults"), faults},
                  {QStringLiteral("excluded_samples"), c.excludedSamples},
                  {QStringLiteral("repaired_samples"), c.repairedSamples},
                  {QStringLiteral("repaired_without"), c.repairedWithout.isEmpty()
                                                           ? QJsonValue(QJsonValue::Null)
                                                           : QJsonValue(c.repairedWithout)},
                  {QStringLiteral("repair_refused"), c.repairRefused},
                  {QStringLiteral("reframed_samples"), c.reframedSamples},
                  {QStringLiteral("slip_rotation_deg"), c.slipRotation_deg},
                  {QStringLiteral("fused_samples"), c.fusedSamples}};
    if (c.slipOffset_mm)
      t.insert(QStringLiteral("slip_offset_mm"),
               QJsonArray{c.slipOffset_mm->x(), c.slipOffset_mm->y(), c.slipOffset_mm->z()});
    if (!c.reframeRefused.isEmpty()) t.insert(QStringLiteral("reframe_refused"), c.reframeRefused);
    if (!c.checked) t.insert(QStringLiteral("reason"), c.reason);
    trials.append(t);
    excluded += c.excludedSamples;
    repaired += c.repairedSamples;
    reframed += c.reframedSamples;
    fused += c.fusedSamples;
    unchecked += c.checked ? 0 : 1;
  }
  return {{QStringLiteral("trials"), trials},
          {QStringLiteral("excluded_samples"), excluded},
          {QStringLiteral("repaired_samples"), repaired},
          {QStringLiteral("reframed_samples"), reframed},
          {QStringLiteral("fused_samples"), fused},
          {QStringLiteral("unchecked_trials"), unchecked}};
}

std::vector<TrialImuSummary> imuCheckFromJson(const QJsonObject& imuCheck) {
  std::vector<TrialImuSummary> out;
  for (const QJsonValue& v : imuCheck.value(QLatin1String("trials")).toArray()) {
    const QJsonObject t = v.toObject();
    if (!t.value(QLatin1String("trial")).isDouble()) continue;
    TrialImuSummary s;
    s.trialId = static_cast<qint64>(t.value(QLatin1String("trial")).toDouble());
    s.checked = t.value(QLatin1String("checked")).toBool();
    s.reason = t.value(QLatin1String("reason")).toString();
    s.excludedSamples = t.value(QLatin1String("excluded_samples")).toInt();
    // Results stored before the repair have none of these: 0 and empty.
    s.repairedSamples = t.value(QLatin1String("repaired_samples")).toInt();
    s.repairedWithout = t.value(QLatin1String("repaired_without")).toString();
    s.repairRefused = t.value(QLatin1String("repair_refused")).toInt();
    s.reframedSamples = t.value(QLatin1String("reframed_samples")).toInt();
    s.fusedSamples = t.value(QLatin1String("fused_samples")).toInt();
    s.slipRotation_deg = t.value(QLatin1String("slip_rotation_deg")).toDouble();
    s.reframeRefused = t.value(QLatin1String("reframe_refused")).toString();
    if (const QJsonArray o = t.value(QLatin1String("slip_offset_mm")).toArray(); o.size() == 3)
      s.slipOffset_mm = Eigen::Vector3d(o[0].toDouble(), o[1].toDouble(), o[2].toDouble());
    for (const QJsonValue& fv : t.value(QLatin1String("faults")).toArray()) {
      const QJsonObject f = fv.toObject();
      const auto kind = faultKindFromWord(f.value(QLatin1String("kind")).toString());
      if (!kind) continue;
      StoredFault sf;
      sf.fault.kind = *kind;
      sf.sensorId = f.value(QLatin1String("sensor")).toString();
      sf.first_s = f.value(QLatin1String("first_s")).toDouble();
      sf.last_s = f.value(QLatin1String("last_s")).toDouble();
      s.faults.push_back(sf);
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<TrialImuSummary> imuCheckOfResult(const storage::Result& result) {
  const QJsonObject parameters = QJsonDocument::fromJson(result.parameters.toUtf8()).object();
  return imuCheckFromJson(parameters.value(QLatin1String("imu_check")).toObject());
}

std::vector<analysis::LabelledPose> sessionPoses(storage::ClinicalRecords& records,
                                                 qint64 sessionId, QString* error) {
  SessionInput in = readSessionInput(records, sessionId);
  if (error) *error = in.error;
  return std::move(in.poses);
}

QJsonObject fitOptionsToJson(const analysis::FitOptions& o) {
  QJsonObject j;
  j.insert(QStringLiteral("method"), analysis::fitMethodName(o.method));
  j.insert(QStringLiteral("circle_method"), o.circleMethod == analysis::CircleMethod::Kasa
                                                ? QStringLiteral("kasa")
                                                : QStringLiteral("geometric"));
  j.insert(QStringLiteral("robust_loss"), o.robustLoss);
  j.insert(QStringLiteral("robust_scale_mm"), o.robustScale_mm);
  j.insert(QStringLiteral("starts"), o.starts);
  if (static_cast<double>(o.seed) <= kMaxExactJsonInteger)
    j.insert(QStringLiteral("seed"), static_cast<double>(o.seed));
  else
    j.insert(QStringLiteral("seed"), QString::number(o.seed));
  j.insert(QStringLiteral("multi_start_samples"), o.multiStartSamples);
  j.insert(QStringLiteral("max_iterations"), o.maxIterations);
  j.insert(QStringLiteral("covariance"), o.computeCovariance);
  j.insert(QStringLiteral("circle_bootstrap"), o.circleBootstrap);
  j.insert(QStringLiteral("noise_mm"), o.noise_mm ? QJsonValue(*o.noise_mm) : QJsonValue());
  j.insert(QStringLiteral("tc_reference"), vectorJson(o.tcReference));
  j.insert(QStringLiteral("st_reference"), vectorJson(o.stReference));
  j.insert(QStringLiteral("min_range_deg"), o.minRange_deg);
  j.insert(QStringLiteral("max_direction_ci95_deg"), o.maxDirectionCi95_deg);
  j.insert(QStringLiteral("max_point_ci95_mm"), o.maxPointCi95_mm);
  for (const auto& [key, value] : doubleLimits(o)) j.insert(QLatin1String(key), *value);
  j.insert(QStringLiteral("bootstrap_replicates"), o.bootstrapReplicates);
  if (o.registration) {
    const analysis::MalleolarEstimate& m = *o.registration;
    j.insert(QStringLiteral("registration"),
             QJsonObject{{QStringLiteral("M1"), vectorJson(m.M1)},
                         {QStringLiteral("M2"), vectorJson(m.M2)},
                         {QStringLiteral("r1"), vectorJson(m.r1)},
                         {QStringLiteral("r2"), vectorJson(m.r2)},
                         {QStringLiteral("omega1"), vectorJson(m.omega1)},
                         {QStringLiteral("omega2"), vectorJson(m.omega2)}});
  } else {
    j.insert(QStringLiteral("registration"), QJsonValue());
  }
  return j;
}

std::optional<analysis::FitOptions> fitOptionsFromJson(const QJsonObject& j, QString* error) {
  analysis::FitOptions o;
  QString problem;
  auto fail = [&](const char* key, const char* what) {
    if (problem.isEmpty())
      problem =
          QStringLiteral("fit parameter \"%1\" %2").arg(QLatin1String(key), QLatin1String(what));
  };
  auto number = [&](const char* key, double& out, double min) {
    const QJsonValue v = j.value(QLatin1String(key));
    if (v.isUndefined()) return;
    if (!v.isDouble() || !std::isfinite(v.toDouble()) || v.toDouble() < min)
      return fail(key, "is not a valid number");
    out = v.toDouble();
  };
  auto integer = [&](const char* key, int& out, int min) {
    const QJsonValue v = j.value(QLatin1String(key));
    if (v.isUndefined()) return;
    const double d = v.toDouble(-1.0);
    if (!v.isDouble() || d != std::floor(d) || d < min || d > 1e9)
      return fail(key, "is not a valid integer");
    out = static_cast<int>(d);
  };
  auto boolean = [&](const char* key, bool& out) {
    const QJsonValue v = j.value(QLatin1String(key));
    if (v.isUndefined()) return;
    if (!v.isBool()) return fail(key, "is not true or false");
    out = v.toBool();
  };
  auto vectorIn = [&](const QJsonObject& from, const char* key, Eigen::Vector3d& out) {
    const QJsonValue v = from.value(QLatin1String(key));
    if (v.isUndefined()) return;
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.size() != 3 || !a[0].isDouble() || !a[1].isDouble() || !a[2].isDouble())
      return fail(key, "is not a 3-vector");
    out = {a[0].toDouble(), a[1].toDouble(), a[2].toDouble()};
  };

  if (const QJsonValue v = j.value(QLatin1String("method")); !v.isUndefined()) {
    const auto m = analysis::parseFitMethod(v.toString());
    if (!v.isString() || !m)
      fail("method", "is not poe or circles");
    else
      o.method = *m;
  }
  if (const QJsonValue v = j.value(QLatin1String("circle_method")); !v.isUndefined()) {
    if (v.toString() == QLatin1String("kasa"))
      o.circleMethod = analysis::CircleMethod::Kasa;
    else if (v.toString() == QLatin1String("geometric"))
      o.circleMethod = analysis::CircleMethod::Geometric;
    else
      fail("circle_method", "is not kasa or geometric");
  }
  boolean("robust_loss", o.robustLoss);
  number("robust_scale_mm", o.robustScale_mm, 0.0);
  integer("starts", o.starts, 1);
  if (const QJsonValue v = j.value(QLatin1String("seed")); !v.isUndefined()) {
    bool ok = false;
    if (v.isString()) {
      o.seed = v.toString().toULongLong(&ok);
    } else if (v.isDouble() && v.toDouble() >= 0 && v.toDouble() <= kMaxExactJsonInteger &&
               v.toDouble() == std::floor(v.toDouble())) {
      o.seed = static_cast<std::uint64_t>(v.toDouble());
      ok = true;
    }
    if (!ok) fail("seed", "is not a valid seed");
  }
  integer("multi_start_samples", o.multiStartSamples, 1);
  integer("max_iterations", o.maxIterations, 1);
  boolean("covariance", o.computeCovariance);
  integer("circle_bootstrap", o.circleBootstrap, 0);
  if (const QJsonValue v = j.value(QLatin1String("noise_mm")); !v.isUndefined() && !v.isNull()) {
    if (!v.isDouble() || !(v.toDouble() > 0.0) || !std::isfinite(v.toDouble()))
      fail("noise_mm", "is not a positive number");
    else
      o.noise_mm = v.toDouble();
  }
  vectorIn(j, "tc_reference", o.tcReference);
  vectorIn(j, "st_reference", o.stReference);
  if (const QJsonValue v = j.value(QLatin1String("registration"));
      !v.isUndefined() && !v.isNull()) {
    if (!v.isObject()) {
      fail("registration", "is not an object");
    } else {
      const QJsonObject r = v.toObject();
      analysis::MalleolarEstimate m;
      vectorIn(r, "M1", m.M1);
      vectorIn(r, "M2", m.M2);
      vectorIn(r, "r1", m.r1);
      vectorIn(r, "r2", m.r2);
      vectorIn(r, "omega1", m.omega1);
      vectorIn(r, "omega2", m.omega2);
      o.registration = m;
    }
  }
  number("min_range_deg", o.minRange_deg, 0.0);
  number("max_direction_ci95_deg", o.maxDirectionCi95_deg, 0.0);
  number("max_point_ci95_mm", o.maxPointCi95_mm, 0.0);
  for (const auto& [key, value] : doubleLimits(o)) number(key, *value, 0.0);
  integer("bootstrap_replicates", o.bootstrapReplicates, 0);
  if (!problem.isEmpty()) {
    if (error) *error = problem;
    return std::nullopt;
  }
  return o;
}

storage::Result makeResult(const SessionInput& input, const analysis::FitResult& fit,
                           const analysis::FitOptions& options) {
  storage::Result r;
  r.sessionId = input.sessionId;
  r.computedAt = QDateTime::currentDateTimeUtc();
  r.method = analysis::fitMethodName(fit.method);
  r.softwareVersion = QLatin1String(kVersion);
  QJsonArray trials;
  for (qint64 id : input.trialIds) trials.append(static_cast<double>(id));
  // A re-expressed slip's fitted translation goes with its trial's check (offset group = the
  // trial's place, readSessionInput).
  std::vector<TrialImuSummary> checks = input.imuChecks;
  for (const auto& [group, offset] : fit.offsets_mm)
    if (group >= 0 && group < static_cast<int>(checks.size()))
      checks[static_cast<std::size_t>(group)].slipOffset_mm = offset;
  const QJsonObject parameters{{QStringLiteral("fit"), fitOptionsToJson(options)},
                               {QStringLiteral("trials"), trials},
                               {QStringLiteral("poses"), static_cast<int>(input.poses.size())},
                               {QStringLiteral("imu_check"), imuCheckToJson(checks)}};
  r.parameters = QString::fromUtf8(QJsonDocument(parameters).toJson(QJsonDocument::Compact));
  r.frame = QStringLiteral("base");
  r.tc = axisResult(fit.tc);
  r.st = axisResult(fit.st);
  // A ROM about an axis that is not identifiable is withheld (NaN) by the fit: stored empty.
  r.dorsiflexion_deg = finite(fit.rom.dorsiflexion.value_deg);
  r.plantarflexion_deg = finite(fit.rom.plantarflexion.value_deg);
  r.inversion_deg = finite(fit.rom.inversion.value_deg);
  r.eversion_deg = finite(fit.rom.eversion.value_deg);
  r.dorsiflexionCi95_deg = finite(fit.rom.dorsiflexion.ci95_deg);
  r.plantarflexionCi95_deg = finite(fit.rom.plantarflexion.ci95_deg);
  r.inversionCi95_deg = finite(fit.rom.inversion.ci95_deg);
  r.eversionCi95_deg = finite(fit.rom.eversion.ci95_deg);
  r.rms_mm = fit.rms_mm;
  r.sigma_mm = finite(fit.sigma_mm);
  storage::SolverSummary solver;
  solver.converged = fit.solver.converged;
  solver.iterations = fit.solver.iterations;
  solver.startsTried = fit.solver.startsTried;
  solver.bestStart = fit.solver.bestStart;
  solver.finalCost_mm2 = fit.solver.finalCost;
  solver.covarianceOk = fit.solver.covarianceOk;
  solver.termination = fit.solver.termination;
  r.solver = solver;
  const auto counts = analysis::countByTrial(input.poses);
  r.neutralSamples = counts[0];
  r.flexionSamples = counts[1];
  r.inversionSamples = counts[2];
  r.registrationId = input.registrationId;
  r.calibrationId = input.calibrationId;
  return r;
}

analysis::PoseGateOptions sessionGateOptions(storage::ClinicalRecords& records, qint64 sessionId) {
  analysis::PoseGateOptions gates;
  const auto session = records.session(sessionId);
  if (!session || !session->deviceId) return gates;
  for (const storage::Device& d : records.devices()) {
    if (d.id != *session->deviceId) continue;
    if (!d.profile.isEmpty()) {
      auto parsed = device::parseDeviceProfile(d.profile.toUtf8());
      if (const auto* p = std::get_if<device::DeviceProfile>(&parsed))
        gates.platform = p->platform_platform;
    } else if (d.serial == QLatin1String("SIMULATED")) {
      gates.platform = device::defaultDeviceProfile().platform_platform;
    }
  }
  return gates;
}

AnalysisOutcome analyseSession(storage::ClinicalRecords& records, qint64 sessionId,
                               const analysis::FitOptions& options, bool store, ImuExclusion imu) {
  AnalysisOutcome out;
  const SessionInput input = readSessionInput(records, sessionId, imu);
  out.imuChecks = input.imuChecks;
  if (!input.ok()) {
    out.error = input.error;
    return out;
  }
  if (input.trialIds.empty()) {
    out.error = QStringLiteral("session %1 has no accepted (complete) trials").arg(sessionId);
    return out;
  }
  out.gate = analysis::gatePoses(input.poses, sessionGateOptions(records, sessionId));
  if (!out.gate.ok()) {
    out.error =
        QStringLiteral("session %1: %2 (%3)").arg(sessionId).arg(out.gate.message, out.gate.reason);
    return out;
  }
  SessionInput gated = input;
  gated.poses = out.gate.accepted;
  out.fit = analysis::fitAnkleAxes(gated.poses, options);
  if (!out.fit.ok()) {
    out.error = QStringLiteral("session %1: %2").arg(sessionId).arg(out.fit.message);
    qCInfo(lcSession) << "analysis of session" << sessionId << "failed:" << out.fit.message;
    return out;
  }
  if (!store) return out;
  const storage::WriteResult w = records.addResult(makeResult(gated, out.fit, options));
  if (!w) {
    out.error =
        QStringLiteral("the result of session %1 cannot be stored: %2").arg(sessionId).arg(w.error);
    return out;
  }
  out.resultId = w.id;
  qCInfo(lcSession) << "session" << sessionId << "analysed, result" << w.id;
  return out;
}

}  // namespace turmell::session
