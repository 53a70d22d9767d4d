#include <QCoreApplication>
#include <QDateTime>
#include <QEventLoop>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLoggingCategory>
#include <QTimer>
#include <memory>

#include "CliCommon.h"
#include "Commands.h"
#include "FaultOptions.h"
#include "SignIn.h"
#include "turmell/acquisition/DeviceLink.h"
#include "turmell/acquisition/SerialTransport.h"
#include "turmell/acquisition/SimulatedTransport.h"
#include "turmell/io/Text.h"
#include "turmell/session/DeviceCalibration.h"
#include "turmell/session/SampleRecords.h"
#include "turmell/session/SessionWorkspace.h"
#include "turmell/storage/CaptureWriter.h"
#include "turmell/storage/ClinicalRecords.h"

namespace turmell::cli {

int runCapture(const QStringList& arguments) {
  const QString command = QStringLiteral("capture");
  QLoggingCategory::setFilterRules(
      QStringLiteral("turmell.storage.info=false\nturmell.storage.warning=false\n"
                     "turmell.acquisition.info=false"));
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Captures one trial from the simulated device (real time) or a serial Turmell-Meter and "
      "stores its raw samples and poses as they arrive. The patient (found by identifier or "
      "name, else created with NAME as both) and today's session for the side are created if "
      "needed. Prints the trial's id and counts as JSON."));
  const QCommandLineOption simulate(QStringLiteral("simulate"),
                                    QStringLiteral("Use the built-in simulated device."));
  const QCommandLineOption port(
      QStringLiteral("port"), QStringLiteral("Serial port of the device."), QStringLiteral("DEV"));
  const QCommandLineOption database(QStringLiteral("database"),
                                    QStringLiteral("SQLite file or postgresql:... settings."),
                                    QStringLiteral("DB"));
  const QCommandLineOption patient(QStringLiteral("patient"),
                                   QStringLiteral("Patient identifier or name."),
                                   QStringLiteral("NAME"));
  const QCommandLineOption side(QStringLiteral("side"), QStringLiteral("left (default) or right."),
                                QStringLiteral("SIDE"), QStringLiteral("left"));
  const QCommandLineOption trial(QStringLiteral("trial"),
                                 QStringLiteral("neutral, flexion or inversion."),
                                 QStringLiteral("KIND"));
  const QCommandLineOption seconds(QStringLiteral("seconds"),
                                   QStringLiteral("How long to capture."), QStringLiteral("N"));
  const QCommandLineOption examiner(QStringLiteral("examiner"),
                                    QStringLiteral("Who captures: recorded with the session "
                                                   "(and in the audit log)."),
                                    QStringLiteral("NAME"));
  const QCommandLineOption pose(
      QStringLiteral("pose"),
      QStringLiteral("How poses are solved: lsq (all seven wires, least squares; default, as the "
                     "GUI) or analytic (the paper's trilateration)."),
      QStringLiteral("METHOD"), QStringLiteral("lsq"));
  const QCommandLineOption excludeFaulted(
      QStringLiteral("exclude-faulted"),
      QStringLiteral("Exclude the whole trial from the session's analysis when the IMU check "
                     "names a fault (default: keep it; the fit leaves out the flagged samples)."));
  const FaultCliOptions fault = makeFaultOptions(QStringLiteral(
      "the trial's movement (flexion or inversion, the default) or, for a neutral trial, "
      "neutral (the middle 60 % of it); with --simulate only"));
  parser.addOptions({simulate, port, database, patient, side, trial, seconds, examiner, pose,
                     excludeFaulted, fault.fault, fault.sensor, fault.trial});
  const SignInOptions signInOptions = signInOptionSpecs();
  parser.addOptions({signInOptions.user, signInOptions.passwordFile});
  if (auto exit = parseOptionsOrExit(parser, arguments, command)) return *exit;

  if (parser.isSet(simulate) == parser.isSet(port)) {
    printError(command, QStringLiteral("give exactly one of --simulate and --port DEV"));
    return kExitUsage;
  }
  if (auto exit = requireOptions(parser, {&patient, &trial, &seconds}, command)) return *exit;
  const auto kind = storage::trialKindFromString(parser.value(trial));
  if (!kind) {
    printError(command, QStringLiteral("--trial \"%1\" is not neutral, flexion or inversion")
                            .arg(parser.value(trial)));
    return kExitUsage;
  }
  const auto sideValue = storage::sideFromString(parser.value(side));
  if (!sideValue) {
    printError(command,
               QStringLiteral("--side \"%1\" is not left or right").arg(parser.value(side)));
    return kExitUsage;
  }
  const auto duration = parseNumber(parser.value(seconds));
  if (!duration || *duration <= 0 || *duration > 3600) {
    printError(command, QStringLiteral("--seconds \"%1\" is not a duration in (0, 3600] s")
                            .arg(parser.value(seconds)));
    return kExitUsage;
  }
  // A fault for the simulated device (the tests and the demonstrations of the IMU check).
  FaultChoice faultChoice;
  if (auto exit = readFaultOptions(parser, fault, command, device::defaultDeviceProfile(),
                                   {storage::toString(*kind)}, &faultChoice))
    return *exit;
  if (faultChoice.kind != acquisition::InjectedFault::None && !parser.isSet(simulate)) {
    printError(command, QStringLiteral("--fault injects a fault into the simulated device: it "
                                       "needs --simulate"));
    return kExitUsage;
  }
  acquisition::PoseMethod poseMethod = acquisition::PoseMethod::LeastSquares;
  if (parser.value(pose) == QLatin1String("analytic")) {
    poseMethod = acquisition::PoseMethod::Analytic;
  } else if (parser.value(pose) != QLatin1String("lsq")) {
    printError(command,
               QStringLiteral("--pose \"%1\" is not lsq or analytic").arg(parser.value(pose)));
    return kExitUsage;
  }
  // The patient's name is checked with the other options, before the device is contacted.
  const QString who = parser.value(patient).trimmed();
  if (const auto problem = io::checkSingleLine(who)) {
    printError(command, QStringLiteral("--patient: %1").arg(*problem));
    return kExitUsage;
  }
  storage::DatabaseConfig config;
  if (auto exit = databaseOption(parser, database, command, DatabaseFile::MayBeCreated, &config))
    return *exit;
  config.actor =
      parser.isSet(examiner) ? parser.value(examiner) : QStringLiteral("turmell-cli capture");
  storage::OpenReport report;
  auto db = storage::Database::open(config, &report);
  if (!db) {
    printError(command, report.message);
    return kExitDataError;
  }
  storage::AccessMode mode = storage::AccessMode::Unprotected;
  if (auto exit = signIn(parser, signInOptions, *db, command, storage::Permission::Measure, &mode))
    return *exit;
  if (!parser.isSet(simulate)) {
    if (mode == storage::AccessMode::SingleUser) {
      printError(command, QStringLiteral("%1 is a demo database, for simulated sessions only: "
                                         "measure patients in a database with accounts")
                              .arg(config.describe()));
      return kExitDataError;
    }
  }
  storage::ClinicalRecords records(*db);

  // The device, and the serial it announces: the records know it by that, and its calibration
  // in use (session::findCalibrationInUse, the GUI's rule) converts its counts.
  const device::DeviceProfile nominal = device::defaultDeviceProfile();
  std::unique_ptr<acquisition::Transport> transport;
  if (parser.isSet(simulate)) {
    acquisition::SimulatorOptions o;
    o.trial = *kind == storage::TrialKind::Flexion     ? acquisition::TrialKind::Flexion
              : *kind == storage::TrialKind::Inversion ? acquisition::TrialKind::Inversion
                                                       : acquisition::TrialKind::Neutral;
    o.scriptSeconds = *duration;
    o.profile = nominal;
    o.seed = static_cast<std::uint64_t>(QDateTime::currentMSecsSinceEpoch());
    if (auto exit = injectFault(faultChoice, *duration, command, &o)) return *exit;
    transport = std::make_unique<acquisition::SimulatedTransport>(o);
  } else {
    acquisition::SerialOptions o;
    o.portPath = parser.value(port);
    transport = std::make_unique<acquisition::SerialTransport>(o);
  }
  // The probe: the device is asked for its serial. A port that cannot be opened, or a device
  // that does not answer, still gets its trial, stored as interrupted with the reason (never
  // complete), under the port's name.
  QString serial;
  QString probeFailure;
  {
    acquisition::DeviceLink probe(nominal);
    QEventLoop wait;
    QObject::connect(&probe, &acquisition::DeviceLink::identified, &wait,
                     [&](const protocol::IdentifyPayload& id) {
                       serial =
                           session::announcedDeviceSerial(id.deviceSerial, parser.isSet(simulate));
                       wait.quit();
                     });
    QObject::connect(transport.get(), &acquisition::Transport::errorOccurred, &wait,
                     [&](const QString& m) {
                       if (probeFailure.isEmpty())
                         probeFailure = QStringLiteral("device: %1").arg(m);
                       wait.quit();
                     });
    QTimer::singleShot(5000, &wait, &QEventLoop::quit);
    probe.setTransport(transport.get());
    transport->open();
    probe.requestIdentity();
    if (serial.isEmpty() && probeFailure.isEmpty()) wait.exec();
    probe.setTransport(nullptr);
  }
  if (serial.isEmpty()) {
    if (probeFailure.isEmpty())
      probeFailure = QStringLiteral("the device did not announce its serial within 5 s");
    serial = parser.isSet(simulate) ? QStringLiteral("SIMULATED") : parser.value(port);
    transport->close();
  }
  const session::CalibrationChoice inUse =
      session::findCalibrationInUse(records, serial, QDateTime::currentDateTimeUtc(), 0);
  QString problem;
  const std::optional<device::DeviceProfile> calibrated =
      session::profileForChoice(nominal, inUse, &problem);
  if (!calibrated) {
    printError(
        command,
        QStringLiteral("the calibration in use of %1 cannot be used: %2").arg(serial, problem));
    transport->close();
    return kExitDataError;
  }
  if (!inUse.usable() && probeFailure.isEmpty())
    printError(command, QStringLiteral("warning: device %1 has no calibration in use; measuring "
                                       "with the nominal profile")
                            .arg(serial));
  const device::DeviceProfile& profile = *calibrated;
  acquisition::PipelineOptions pipeline;
  pipeline.keepRawFrames = true;
  pipeline.pose = poseMethod;
  acquisition::DeviceLink link(profile, pipeline);

  // Patient and today's session, with who measures on which device and calibration.
  // Find or create, atomically across processes: when another capture created the patient
  // between the look-up and the insert (a unique identifier), the insert fails and the second
  // look-up finds it.
  const auto find = [&]() -> std::optional<storage::Patient> {
    std::optional<storage::Patient> found = records.patientByIdentifier(who);
    if (!found)
      for (const storage::Patient& candidate : records.patients(who))
        if (candidate.name == who) found = candidate;
    return found;
  };
  std::optional<storage::Patient> p = find();
  if (!p) {
    storage::Patient fresh;
    fresh.identifier = who;
    fresh.name = who;
    const storage::WriteResult w = records.addPatient(fresh);
    p = w ? records.patient(w.id) : find();
    if (!p) {
      printError(command, w.error);
      return kExitDataError;
    }
  }
  qint64 sessionId = 0;
  const QDate today = QDateTime::currentDateTimeUtc().date();
  for (const storage::Session& s : records.sessionsOfPatient(p->id))
    if (s.side == *sideValue && s.startedAt.date() == today) {
      sessionId = s.id;
      break;
    }
  if (!sessionId) {
    storage::Session s;
    s.patientId = p->id;
    s.side = *sideValue;
    s.startedAt = QDateTime::currentDateTimeUtc();
    const storage::WriteResult w = records.addSession(s);
    if (!w) {
      printError(command, w.error);
      return kExitDataError;
    }
    sessionId = w.id;
  }
  // ensure* insert when absent; a concurrent insert of the same name makes the first try fail.
  storage::WriteResult equipment = session::recordSessionEquipment(
      records, sessionId, parser.value(examiner), serial, inUse.usableId());
  if (!equipment)
    equipment = session::recordSessionEquipment(records, sessionId, parser.value(examiner), serial,
                                                inUse.usableId());
  if (!equipment) {
    printError(command, equipment.error);
    return kExitDataError;
  }
  const storage::WriteResult t =
      records.beginTrial(sessionId, *kind, QDateTime::currentMSecsSinceEpoch());
  if (!t) {
    printError(command, t.error);
    return kExitDataError;
  }

  storage::CaptureWriter writer(config, t.id);
  QEventLoop loop;
  QString failure;
  QObject::connect(&writer, &storage::CaptureWriter::failed, &loop, [&](const QString& m) {
    failure = m;
    loop.quit();
  });
  // A device that cannot be opened, or fails before its first sample, ends the capture: the
  // trial is kept as interrupted, never complete.
  qint64 samplesSeen = 0;
  QObject::connect(transport.get(), &acquisition::Transport::errorOccurred, &loop,
                   [&](const QString& m) {
                     const QString line = QStringLiteral("device: %1").arg(m);
                     if (samplesSeen == 0 && failure.isEmpty()) {
                       failure = line;  // printed once, below
                       loop.quit();
                       return;
                     }
                     printError(command, line);
                   });
  QObject::connect(&link, &acquisition::DeviceLink::sampleReady, &loop,
                   [&](const acquisition::Sample& s) {
                     ++samplesSeen;
                     const session::SampleRecords r = session::toRecords(s);
                     writer.push(r.raw);
                     writer.push(r.pose);
                   });
  if (probeFailure.isEmpty()) {
    link.setTransport(transport.get());
    link.startStreaming();
    QTimer::singleShot(static_cast<int>(*duration * 1000.0), &loop, &QEventLoop::quit);
    loop.exec();
    link.stopStreaming();
    link.setTransport(nullptr);
    transport->close();
  } else {
    failure = probeFailure;
  }

  if (failure.isEmpty() && samplesSeen == 0)
    failure = QStringLiteral("no sample arrived in %1 s; the trial is kept as interrupted")
                  .arg(*duration);
  const storage::CaptureSummary summary = writer.finish(
      failure.isEmpty() ? storage::TrialStatus::Complete : storage::TrialStatus::Interrupted);
  // The IMU check of the stored trial: a named fault is not accepted silently.
  QJsonObject imuJson;
  bool trialExcluded = false;
  if (summary.finalStatus == storage::TrialStatus::Complete && summary.error.isEmpty()) {
    session::TrialImuSummary imu;
    session::usedTrialPoses(records, t.id, &imu);
    warnAboutImuCheck(command, imu, storage::toString(*kind));
    if (parser.isSet(excludeFaulted) && !imu.faults.empty()) {
      const storage::WriteResult w = records.setTrialExclusion(
          t.id, true, QStringLiteral("IMU check: %1").arg(session::describeFaults(imu.faults)));
      if (!w) {
        printError(command, w.error);
        return kExitDataError;
      }
      trialExcluded = true;
      printError(command, QStringLiteral("warning: trial %1 excluded from the analysis "
                                         "(--exclude-faulted)")
                              .arg(t.id));
    }
    imuJson = imuChecksJson({imu}).at(0).toObject();
  }
  const QJsonObject out{
      {QStringLiteral("trial"), t.id},
      {QStringLiteral("imu_check"), imuJson.isEmpty() ? QJsonValue() : QJsonValue(imuJson)},
      {QStringLiteral("excluded"), trialExcluded},
      {QStringLiteral("session"), sessionId},
      {QStringLiteral("patient"), p->id},
      {QStringLiteral("status"), storage::toString(summary.finalStatus)},
      {QStringLiteral("samples"), summary.samplesStored},
      {QStringLiteral("poses"), summary.posesStored},
      {QStringLiteral("samples_lost"), summary.samplesLost},
      {QStringLiteral("device"), serial},
      {QStringLiteral("calibration"),
       inUse.usable() ? QJsonValue(inUse.calibration->id) : QJsonValue()}};
  printOut(QJsonDocument(out).toJson(QJsonDocument::Compact) + '\n');
  if (!summary.error.isEmpty()) {
    printError(command, summary.error);
    return kExitDataError;
  }
  if (summary.finalStatus != storage::TrialStatus::Complete) {
    printError(command, failure.isEmpty() ? QStringLiteral("the trial was interrupted") : failure);
    return kExitDataError;
  }
  return kExitOk;
}

}  // namespace turmell::cli
