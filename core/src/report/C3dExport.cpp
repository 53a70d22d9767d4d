#include "turmell/report/C3dExport.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "AuditedExport.h"
#include "ReportLog.h"
#include "turmell/Version.h"
#include "turmell/analysis/Poses.h"
#include "turmell/protocol/WireProtocol.h"
#include "turmell/session/SessionAnalysis.h"
#include "turmell/storage/Pseudonym.h"

namespace turmell::report {
namespace {

QString capitalised(QString s) {
  if (!s.isEmpty()) s[0] = s[0].toUpper();
  return s;
}

// Frames per second from the device clock: the median interval between consecutive samples of
// the trials read; the protocol's default rate when there are fewer than two samples.
double deviceRate_hz(const std::vector<std::vector<storage::RawSample>>& trials) {
  std::vector<qint64> steps;
  for (const auto& samples : trials)
    for (std::size_t i = 1; i < samples.size(); ++i) {
      const qint64 d = samples[i].deviceTime_us - samples[i - 1].deviceTime_us;
      if (d > 0) steps.push_back(d);
    }
  if (steps.empty()) return protocol::kDefaultRate_hz;
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return 1e6 / static_cast<double>(steps[steps.size() / 2]);
}

std::vector<io::C3dLabel> pointLabels() {
  return {
      {QStringLiteral("A"), QStringLiteral("Platform vertex A, device base frame"), {}},
      {QStringLiteral("B"), QStringLiteral("Platform vertex B, device base frame"), {}},
      {QStringLiteral("C"), QStringLiteral("Platform vertex C, device base frame"), {}},
      {QStringLiteral("PM"), QStringLiteral("Platform centre (A + B + C) / 3, base frame"), {}}};
}

std::vector<io::C3dLabel> imuChannels() {
  std::vector<io::C3dLabel> out;
  const struct {
    const char* imu;
    const char* where;
  } imus[] = {{"IMU1", "shank base IMU"}, {"IMU2", "platform IMU"}};
  for (const auto& imu : imus) {
    for (const char* axis : {"X", "Y", "Z"})
      out.push_back({QStringLiteral("%1_A%2").arg(QLatin1String(imu.imu), QLatin1String(axis)),
                     QStringLiteral("%1 acceleration %2, sensor frame")
                         .arg(QLatin1String(imu.where), QString::fromLatin1(axis).toLower()),
                     QStringLiteral("m/s^2")});
    for (const char* axis : {"X", "Y", "Z"})
      out.push_back({QStringLiteral("%1_G%2").arg(QLatin1String(imu.imu), QLatin1String(axis)),
                     QStringLiteral("%1 angular rate %2, sensor frame")
                         .arg(QLatin1String(imu.where), QString::fromLatin1(axis).toLower()),
                     QStringLiteral("deg/s")});
  }
  return out;
}

std::vector<double> imuValues(const storage::RawSample* s) {
  std::vector<double> out;
  if (!s) return std::vector<double>(12, std::numeric_limits<double>::quiet_NaN());
  for (const Eigen::Vector3d* v :
       {&s->imu1Accel_mps2, &s->imu1Gyro_dps, &s->imu2Accel_mps2, &s->imu2Gyro_dps})
    for (int i = 0; i < 3; ++i) out.push_back((*v)[i]);
  return out;
}

QString fail(QString* error, const QString& why) {
  if (error) *error = why;
  return why;
}

}  // namespace

std::optional<io::C3dContent> sessionC3d(storage::ClinicalRecords& records, qint64 sessionId,
                                         std::optional<qint64> trialId, QString* error) {
  const auto session = records.session(sessionId);
  if (!session) {
    fail(error, QStringLiteral("session %1 does not exist").arg(sessionId));
    return std::nullopt;
  }
  std::vector<storage::Trial> trials;
  for (const storage::Trial& t : records.trialsOfSession(sessionId)) {
    if (trialId && t.id != *trialId) continue;
    if (trialId && !session::isAcceptedTrial(t)) {
      fail(error, QStringLiteral("trial %1 is not accepted (%2%3)")
                      .arg(t.id)
                      .arg(storage::toString(t.status),
                           t.excluded ? QStringLiteral(", excluded") : QString()));
      return std::nullopt;
    }
    if (session::isAcceptedTrial(t)) trials.push_back(t);
  }
  if (trialId && trials.empty()) {
    fail(error, QStringLiteral("trial %1 is not in session %2").arg(*trialId).arg(sessionId));
    return std::nullopt;
  }

  io::C3dContent c;
  c.points = pointLabels();
  c.analogChannels = imuChannels();
  const QString context = capitalised(storage::toString(session->side));
  std::vector<std::vector<storage::RawSample>> samples;
  QStringList trialIds;
  struct Span {
    const storage::Trial* trial;
    std::size_t first, last;  // frame indices, 0-based
  };
  std::vector<Span> spans;
  for (const storage::Trial& t : trials) {
    samples.push_back(records.samples(t.id));
    std::map<qint64, const storage::RawSample*> bySequence;
    for (const storage::RawSample& s : samples.back()) bySequence[s.deviceSequence] = &s;
    const std::size_t first = c.frames.size();
    for (const storage::PoseRecord& p : session::usedTrialPoses(records, t.id)) {
      const analysis::LabelledPose pose =
          analysis::makePose(analysis::Trial::Neutral, p.A_mm, p.B_mm, p.C_mm);
      io::C3dFrame f;
      for (const Eigen::Vector3d* v :
           {&pose.points.A, &pose.points.B, &pose.points.C, &pose.points.PM})
        f.points.push_back({*v, true});
      const auto s = p.deviceSequence ? bySequence.find(*p.deviceSequence) : bySequence.end();
      f.analog = imuValues(s == bySequence.end() ? nullptr : s->second);
      c.frames.push_back(std::move(f));
    }
    if (c.frames.size() > first) {
      spans.push_back({&t, first, c.frames.size() - 1});
      trialIds << QString::number(t.id);
    }
  }
  if (c.frames.empty()) {
    fail(error, trialId
                    ? QStringLiteral("trial %1 has no usable poses").arg(*trialId)
                    : QStringLiteral("session %1 has no accepted trial with poses").arg(sessionId));
    return std::nullopt;
  }
  c.rate_hz = deviceRate_hz(samples);
  for (const Span& s : spans) {
    const QString kind = storage::toString(s.trial->kind);
    for (const auto& [at, word] : {std::pair{s.first, "start"}, std::pair{s.last, "end"}})
      c.events.push_back({QStringLiteral("%1 %2").arg(capitalised(kind), QLatin1String(word)),
                          QStringLiteral("%1 of trial %2 (%3)")
                              .arg(capitalised(QLatin1String(word)))
                              .arg(s.trial->id)
                              .arg(kind),
                          context, static_cast<double>(at) / c.rate_hz});
  }
  const storage::Patient patient = records.patient(session->patientId).value_or(storage::Patient{});
  c.subject = patient.identifier;
  c.company = QStringLiteral("Turmell");
  c.software = QStringLiteral("turmell");
  c.version = QLatin1String(kVersion);
  c.extraGroup = QStringLiteral("TURMELL");
  c.extraGroupDescription = QStringLiteral("The Turmell session the frames come from");
  c.extraText = {{QStringLiteral("SESSION_ID"), QString::number(sessionId)},
                 {QStringLiteral("SIDE"), storage::toString(session->side)},
                 {QStringLiteral("STARTED"), session->startedAt.toString(Qt::ISODate)},
                 {QStringLiteral("TRIAL_IDS"), trialIds.join(QLatin1Char(' '))}};
  return c;
}

C3dExportOutcome exportSessionC3d(storage::Database& db, qint64 sessionId,
                                  std::optional<qint64> trialId, const QString& path,
                                  bool pseudonymise) {
  C3dExportOutcome out;
  storage::ClinicalRecords records(db);
  auto content = sessionC3d(records, sessionId, trialId, &out.message);
  if (!content) return out;
  if (pseudonymise) {
    const auto session = records.session(sessionId);
    QString why;
    const auto pseudonym =
        session ? storage::patientPseudonym(db, session->patientId, &why) : std::nullopt;
    if (!pseudonym) {
      out.message = QStringLiteral("no pseudonymised C3D: %1").arg(why);
      return out;
    }
    content->subject = *pseudonym;
  }
  const QByteArray bytes = io::c3dFile(*content, &out.message);
  if (bytes.isEmpty()) return out;
  out.frames = static_cast<int>(content->frames.size());
  out.bytes = bytes.size();
  out.sha256 = sha256(bytes);
  QJsonArray trials;
  for (const auto& [name, value] : content->extraText)
    if (name == QLatin1String("TRIAL_IDS"))
      for (const QString& id : value.split(QLatin1Char(' '))) trials.append(id.toLongLong());
  const storage::AuditEvent event{
      db.actor(), QStringLiteral("sessions"), sessionId, QStringLiteral("EXPORT"),
      QJsonObject{{QStringLiteral("event"), QStringLiteral("c3d exported")},
                  {QStringLiteral("format"), QStringLiteral("c3d")},
                  {QStringLiteral("file"), QFileInfo(path).absoluteFilePath()},
                  {QStringLiteral("bytes"), out.bytes},
                  {QStringLiteral("sha256"), out.sha256},
                  {QStringLiteral("trials"), trials},
                  {QStringLiteral("frames"), out.frames},
                  {QStringLiteral("pseudonymised"), pseudonymise},
                  {QStringLiteral("software_version"), QLatin1String(kVersion)}}};
  if (auto problem = writeAudited(db, event, path, bytes)) {
    out.message = *problem;
    qCWarning(lcReport) << *problem;
    return out;
  }
  qCInfo(lcReport) << "c3d exported:" << path << out.frames << "frames";
  out.ok = true;
  return out;
}

}  // namespace turmell::report
