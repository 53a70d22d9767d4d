#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLoggingCategory>
#include <cmath>

#include "CliCommon.h"
#include "Commands.h"
#include "FaultOptions.h"
#include "SignIn.h"
#include "turmell/analysis/ClinicalSummary.h"
#include "turmell/session/DemoSession.h"
#include "turmell/session/PatientProgress.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Database.h"

namespace turmell::cli {
namespace {

QString vec(const Eigen::Vector3d& v, int decimals) {
  return QStringLiteral("(%1, %2, %3)")
      .arg(v.x(), 0, 'f', decimals)
      .arg(v.y(), 0, 'f', decimals)
      .arg(v.z(), 0, 'f', decimals);
}

QString axisLine(const char* name, const analysis::AxisEstimate& a) {
  return QStringLiteral("  %1 axis: direction %2, sagittal point %3 mm, %4\n")
      .arg(QString::fromLatin1(name), vec(a.line.direction, 3), vec(a.line.point_mm, 1),
           a.identifiable ? QStringLiteral("identifiable")
                          : QStringLiteral("NOT identifiable (%1)").arg(a.reason));
}

// The ROM in the clinical sense of the side (a left ankle's fit orients ST the other way).
QString romLine(const analysis::FitResult& fit, storage::Side side) {
  const analysis::ClinicalSummary c =
      analysis::clinicalSummary(fit, {session::ankleSide(side), {}});
  using Q = analysis::ClinicalQuantity;
  return QStringLiteral(
             "  ROM: dorsiflexion %1°, plantarflexion %2°, inversion %3°, eversion %4°\n")
      .arg(c[Q::Dorsiflexion].value_deg, 0, 'f', 1)
      .arg(c[Q::Plantarflexion].value_deg, 0, 'f', 1)
      .arg(c[Q::Inversion].value_deg, 0, 'f', 1)
      .arg(c[Q::Eversion].value_deg, 0, 'f', 1);
}

int printVisits(storage::ClinicalRecords& records, const session::DemoOptions& one, int visits,
                const QString& where, bool json) {
  const QString command = QStringLiteral("demo");
  session::DemoVisitsOptions options;
  options.patientName = one.patientName;
  options.examinerName = one.examinerName;
  options.visits = visits;
  options.involved = one.side;
  options.seed = one.seed;
  const session::DemoVisitsOutcome out = session::runDemoVisits(records, options);
  if (!out.ok()) {
    printError(command, out.error);
    return kExitDataError;
  }
  if (json) {
    QJsonArray sessions;
    for (const session::DemoOutcome& s : out.sessions) {
      const auto stored = records.session(s.sessionId);
      sessions.append(QJsonObject{
          {QStringLiteral("session"), s.sessionId},
          {QStringLiteral("side"), stored ? storage::toString(stored->side) : QString()},
          {QStringLiteral("date"),
           stored ? stored->startedAt.toUTC().toString(Qt::ISODateWithMs) : QString()},
          {QStringLiteral("result"), s.resultId}});
    }
    const QJsonObject o{{QStringLiteral("patient"), out.patientId},
                        {QStringLiteral("involved_side"), storage::toString(one.side)},
                        {QStringLiteral("visits"), visits},
                        {QStringLiteral("sessions"), sessions},
                        {QStringLiteral("database"), where},
                        {QStringLiteral("seed"), QString::number(one.seed)}};
    printOut(QJsonDocument(o).toJson(QJsonDocument::Indented));
    return kExitOk;
  }
  QString text = QStringLiteral("Demo patient %1 (%2 ankle involved): %3 visits stored in %4\n")
                     .arg(out.patientId)
                     .arg(storage::toString(one.side))
                     .arg(visits)
                     .arg(where);
  for (const session::DemoOutcome& s : out.sessions) {
    const auto stored = records.session(s.sessionId);
    if (!stored) continue;
    text += QStringLiteral("  %1 %2 ankle: session %3, result %4\n")
                .arg(stored->startedAt.toUTC().date().toString(Qt::ISODate),
                     storage::toString(stored->side))
                .arg(s.sessionId)
                .arg(s.resultId);
    text += QStringLiteral("  ") + romLine(s.fit, stored->side);
  }
  text += QStringLiteral("  turmell-cli progress --database %1 --patient %2\n")
              .arg(where)
              .arg(out.patientId);
  printOut(text);
  return kExitOk;
}

// The faults the IMU cross-check found in each trial: [{"kind", "sensor"}] (sensor: the wire's
// profile id, null for a base slip or an unnamed disagreement).
QJsonArray faultsJson(const std::vector<device::ImuFault>& faults,
                      const device::DeviceProfile& profile) {
  QJsonArray out;
  for (const device::ImuFault& f : faults) {
    out.append(QJsonObject{
        {QStringLiteral("kind"), QString::fromLatin1(device::faultKindWord(f.kind))},
        {QStringLiteral("sensor"),
         f.sensor >= 0 ? QJsonValue(profile.sensors[static_cast<std::size_t>(f.sensor)].id)
                       : QJsonValue(QJsonValue::Null)}});
  }
  return out;
}

QString faultsText(const std::vector<device::ImuFault>& faults,
                   const device::DeviceProfile& profile) {
  QStringList words;
  for (const device::ImuFault& f : faults) {
    QString w = QString::fromLatin1(device::faultKindWord(f.kind));
    if (f.sensor >= 0)
      w += QLatin1Char(' ') + profile.sensors[static_cast<std::size_t>(f.sensor)].id;
    words << w;
  }
  return words.isEmpty() ? QStringLiteral("clean") : words.join(QStringLiteral(", "));
}

}  // namespace

int runDemo(const QStringList& arguments) {
  QLoggingCategory::setFilterRules(
      QStringLiteral("turmell.storage.info=false\nturmell.storage.warning=false\n"
                     "turmell.session.info=false\nturmell.acquisition.info=false"));
  const QString command = QStringLiteral("demo");
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Runs a whole simulated measuring session into the records database: the demo patient "
      "(found by identifier DEMO-<NAME>, else created), the simulated device with its nominal "
      "calibration, a session of the side, the registration of the simulated malleoli, one "
      "neutral, two flexion and two inversion trials recorded through the real data path "
      "(simulated device bytes, decoder, least-squares poses, capture writer), and the session's "
      "analysis (PoE fit), stored as its result. Deterministic for a seed: the result equals "
      "'turmell-cli fit' of 'turmell-cli export --poses' of the session."));
  const QCommandLineOption database(QStringLiteral("database"),
                                    QStringLiteral("SQLite file (created if absent) or "
                                                   "postgresql:... settings."),
                                    QStringLiteral("DB"));
  const QCommandLineOption patient(
      QStringLiteral("patient"), QStringLiteral("The demo patient's name (default Demo Patient)."),
      QStringLiteral("NAME"), QStringLiteral("Demo Patient"));
  const QCommandLineOption side(QStringLiteral("side"), QStringLiteral("left (default) or right."),
                                QStringLiteral("SIDE"), QStringLiteral("left"));
  const QCommandLineOption seed(QStringLiteral("seed"),
                                QStringLiteral("Seed of the simulated noise (default 1)."),
                                QStringLiteral("N"), QStringLiteral("1"));
  const QCommandLineOption examiner(
      QStringLiteral("examiner"),
      QStringLiteral("Who examines: recorded with the session (default Demo examiner)."),
      QStringLiteral("NAME"), QStringLiteral("Demo examiner"));
  const QCommandLineOption visits(
      QStringLiteral("visits"),
      QStringLiteral("Instead of one session: N visits (1 to 12, two weeks apart, the last "
                     "today) measuring both ankles, the --side ankle involved and its ROM "
                     "catching up with the other's; the patient's involved side is recorded. "
                     "See 'turmell-cli progress'."),
      QStringLiteral("N"));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
  const FaultCliOptions fault =
      makeFaultOptions(QStringLiteral("neutral, flexion (default) or inversion: the first trial of "
                                      "that kind"));
  parser.addOptions({database, patient, side, seed, examiner, visits, json, fault.fault,
                     fault.sensor, fault.trial});
  const SignInOptions signInOptions = signInOptionSpecs();
  parser.addOptions({signInOptions.user, signInOptions.passwordFile});
  if (auto exit = parseOptionsOrExit(parser, arguments, command)) return *exit;
  if (auto exit = requireOptions(parser, {&database}, command)) return *exit;

  session::DemoOptions options;
  options.patientName = parser.value(patient).trimmed();
  if (options.patientName.isEmpty()) {
    printError(command, QStringLiteral("--patient: the name is empty"));
    return kExitUsage;
  }
  options.examinerName = parser.value(examiner).trimmed();
  if (options.examinerName.isEmpty()) {
    printError(command, QStringLiteral("--examiner: the name is empty"));
    return kExitUsage;
  }
  const auto sideValue = storage::sideFromString(parser.value(side));
  if (!sideValue) {
    printError(command,
               QStringLiteral("--side \"%1\" is not left or right").arg(parser.value(side)));
    return kExitUsage;
  }
  options.side = *sideValue;
  bool seedOk = false;
  options.seed = parser.value(seed).toULongLong(&seedOk);
  if (!seedOk) {
    printError(
        command,
        QStringLiteral("--seed \"%1\" is not a non-negative integer").arg(parser.value(seed)));
    return kExitUsage;
  }

  const device::DeviceProfile profile = device::defaultDeviceProfile();
  FaultChoice faultChoice;
  if (auto exit = readFaultOptions(
          parser, fault, command, profile,
          {QStringLiteral("neutral"), QStringLiteral("flexion"), QStringLiteral("inversion")},
          &faultChoice))
    return *exit;
  options.fault.kind = faultChoice.kind;
  options.fault.sensor = faultChoice.sensor;
  if (!faultChoice.trial.isEmpty())
    options.faultTrial = *storage::trialKindFromString(faultChoice.trial);

  int visitCount = 0;
  if (parser.isSet(visits)) {
    bool ok = false;
    visitCount = parser.value(visits).toInt(&ok);
    if (!ok || visitCount < 1 || visitCount > 12) {
      printError(
          command,
          QStringLiteral("--visits \"%1\" is not a number from 1 to 12").arg(parser.value(visits)));
      return kExitUsage;
    }
    if (faultChoice.kind != acquisition::InjectedFault::None) {
      printError(command, QStringLiteral("--fault applies to one session, not to --visits"));
      return kExitUsage;
    }
  }

  storage::DatabaseConfig config;
  if (auto exit = databaseOption(parser, database, command, DatabaseFile::MayBeCreated, &config))
    return *exit;
  if (config.backend == storage::Backend::Sqlite &&
      config.sqlitePath == QLatin1String(":memory:")) {
    printError(command, QStringLiteral("--database: the demo needs a file, not :memory:"));
    return kExitUsage;
  }
  config.actor = QStringLiteral("turmell-cli demo");
  storage::OpenReport report;
  auto db = storage::Database::open(config, &report);
  if (!db) {
    printError(command, report.message);
    return kExitDataError;
  }
  // A new database made by the demo is a demo database: its one account is the documented demo
  // administrator, and commands use it without signing in while it stays the only one
  // (storage/Accounts.h, docs/security.md).
  if (report.foundVersion == 0) {
    QString error;
    if (!storage::addAccount(
            *db,
            {QString::fromLatin1(storage::kDemoAccountName), QStringLiteral("Demo administrator"),
             storage::Role::Administrator, QByteArray(storage::kDemoAccountPassword), true},
            &error)) {
      printError(command, QStringLiteral("cannot create the demo account: %1").arg(error));
      return kExitDataError;
    }
  }
  if (auto exit = signIn(parser, signInOptions, *db, command, storage::Permission::Measure))
    return *exit;
  storage::ClinicalRecords records(*db);
  const QString where =
      config.backend == storage::Backend::Sqlite ? config.sqlitePath : parser.value(database);
  if (visitCount > 0) return printVisits(records, options, visitCount, where, parser.isSet(json));
  const session::DemoOutcome out = session::runDemoSession(records, options);
  if (!out.ok()) {
    printError(command, out.error);
    return kExitDataError;
  }

  // A trial with a named fault is not stored silently (the result lists it too).
  for (const session::TrialImuSummary& c : out.analysisImuChecks) {
    const auto trial = records.trial(c.trialId);
    warnAboutImuCheck(command, c, trial ? storage::toString(trial->kind) : QString());
  }
  if (parser.isSet(json)) {
    QJsonArray trials;
    for (qint64 id : out.trialIds) trials.append(id);
    QJsonArray checks;
    for (const session::DemoTrialCheck& c : out.imuChecks) {
      QJsonObject o{{QStringLiteral("trial"), c.trialId},
                    {QStringLiteral("kind"), storage::toString(c.kind)},
                    {QStringLiteral("checked"), c.available},
                    {QStringLiteral("fault_injected"), c.faultInjected},
                    {QStringLiteral("faults"), faultsJson(c.faults, profile)}};
      if (!c.available) o.insert(QStringLiteral("reason"), c.reason);
      checks.append(o);
    }
    const QJsonObject o{{QStringLiteral("patient"), out.patientId},
                        {QStringLiteral("session"), out.sessionId},
                        {QStringLiteral("result"), out.resultId},
                        {QStringLiteral("trials"), trials},
                        {QStringLiteral("database"), where},
                        {QStringLiteral("side"), storage::toString(options.side)},
                        {QStringLiteral("seed"), QString::number(options.seed)},
                        {QStringLiteral("examiner"), out.examinerId},
                        {QStringLiteral("device"), out.deviceId},
                        {QStringLiteral("calibration"), out.calibrationId},
                        {QStringLiteral("registration"), out.registrationId},
                        {QStringLiteral("method"), analysis::fitMethodName(out.fit.method)},
                        {QStringLiteral("rms_mm"), out.fit.rms_mm},
                        {QStringLiteral("imu_checks"), checks},
                        {QStringLiteral("fit_imu_check"), imuChecksJson(out.analysisImuChecks)}};
    printOut(QJsonDocument(o).toJson(QJsonDocument::Indented));
    return kExitOk;
  }
  QString text = QStringLiteral(
                     "Demo session %1 (%2 ankle) of patient %3 stored in %4\n"
                     "  trials %5 (1 neutral, 2 flexion, 2 inversion), result %6\n")
                     .arg(out.sessionId)
                     .arg(storage::toString(options.side), QString::number(out.patientId), where)
                     .arg([&] {
                       QStringList ids;
                       for (qint64 id : out.trialIds) ids << QString::number(id);
                       return ids.join(QLatin1Char(' '));
                     }())
                     .arg(out.resultId);
  text += QStringLiteral("  %1 fit, RMS %2 mm\n")
              .arg(analysis::fitMethodName(out.fit.method))
              .arg(out.fit.rms_mm, 0, 'f', 3);
  text += axisLine("TC", out.fit.tc);
  text += axisLine("ST", out.fit.st);
  text += romLine(out.fit, options.side);
  for (const session::DemoTrialCheck& c : out.imuChecks) {
    text += QStringLiteral("  trial %1 (%2%3): IMU check %4\n")
                .arg(c.trialId)
                .arg(storage::toString(c.kind),
                     c.faultInjected ? QStringLiteral(", fault injected") : QString(),
                     c.available ? faultsText(c.faults, profile)
                                 : QStringLiteral("not done (%1)").arg(c.reason));
  }
  // What the fit saw: the check recomputed from the stored trials, and what it left out.
  int excluded = 0, repaired = 0;
  QStringList faulted;
  for (const session::TrialImuSummary& c : out.analysisImuChecks) {
    excluded += c.excludedSamples;
    repaired += c.repairedSamples;
    if (!c.checked || !c.faults.empty())
      faulted << QStringLiteral("trial %1: %2").arg(c.trialId).arg(session::describeImuCheck(c));
  }
  text += faulted.isEmpty()
              ? QStringLiteral("  fit: every trial clean by the IMU check, no sample left out\n")
              : QStringLiteral(
                    "  fit: %1 samples left out, %2 re-solved without a faulty wire; "
                    "%3\n")
                    .arg(excluded)
                    .arg(repaired)
                    .arg(faulted.join(QStringLiteral("; ")));
  printOut(text);
  return kExitOk;
}

}  // namespace turmell::cli
