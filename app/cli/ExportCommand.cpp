#include <QDateTime>
#include <QLoggingCategory>
#include <QTextStream>
#include <algorithm>

#include "CliCommon.h"
#include "Commands.h"
#include "SignIn.h"
#include "turmell/Version.h"
#include "turmell/io/Csv.h"
#include "turmell/io/SafeFile.h"
#include "turmell/report/C3dExport.h"
#include "turmell/report/FhirExport.h"
#include "turmell/report/OsimExport.h"
#include "turmell/session/SessionAnalysis.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Database.h"
#include "turmell/storage/Pseudonym.h"

namespace turmell::cli {
namespace {

QString number(double v) { return QString::number(v, 'g', 17); }

// The patient by record number and name, or (pseudonymised) by the pseudonym alone.
QString header(const storage::Patient& patient, const storage::Session& session,
               const std::optional<QString>& pseudonym) {
  const QString who = pseudonym ? QStringLiteral("%1 (pseudonymised)").arg(*pseudonym)
                                : QStringLiteral("%1 (%2)").arg(io::safeText(patient.identifier),
                                                                io::safeText(patient.name));
  return QStringLiteral(
             "# Turmell export: session %1, patient %2, %3 ankle, started %4\n"
             "# exported %5 by turmell-cli %6\n")
      .arg(session.id)
      .arg(who, storage::toString(session.side), session.startedAt.toString(Qt::ISODate),
           QDateTime::currentDateTimeUtc().toString(Qt::ISODate), QLatin1String(kVersion));
}

bool writeFile(const QString& path, const QString& text, const QString& command) {
  if (auto error = io::writeFileAtomically(path, text.toUtf8())) {
    printError(command, *error);
    return false;
  }
  return true;
}

}  // namespace

int runExport(const QStringList& arguments) {
  // The one-line error on stderr says what the storage log would; QT_LOGGING_RULES still wins.
  QLoggingCategory::setFilterRules(
      QStringLiteral("turmell.storage.info=false\nturmell.storage.warning=false\n"
                     "turmell.report.info=false\nturmell.report.warning=false"));
  const QString command = QStringLiteral("export");
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Writes a session's stored data as CSV with the units in a header comment. --poses: the "
      "platform vertices A, B, C (mm, device base frame) in the input format of 'turmell-cli "
      "fit', from the complete (accepted) trials, as the session's analysis uses them "
      "(interrupted, rejected and still recording trials and unsolved poses left out). --frames: "
      "every raw sample as received. --c3d: the same poses as a C3D file (points A, B, C, PM in "
      "mm, "
      "both IMUs as analog channels, trial start and end events; docs/interoperability.md), "
      "recorded in the audit log. --fhir: the session's newest result as an HL7 FHIR R4 Bundle "
      "(JSON; Patient, Practitioner, Device and one Observation per ROM value and axis angle in "
      "degrees with its 95 % interval; docs/interoperability.md), recorded in the audit log; "
      "--pseudonymise leaves the patient's name, birth date and record number out of every file "
      "written (the CSV headers, the C3D subject, the FHIR Patient) and identifies the patient "
      "by a stable pseudonym instead. --osim with --model: a copy of an OpenSim "
      "4.x model whose ankle and subtalar joints of the session's side turn about the measured "
      "axes, placed through the session's registration (docs/interoperability.md), recorded in "
      "the audit log."));
  const QCommandLineOption database(QStringLiteral("database"),
                                    QStringLiteral("SQLite file or postgresql:... settings."),
                                    QStringLiteral("DB"));
  const QCommandLineOption session(QStringLiteral("session"), QStringLiteral("Session id."),
                                   QStringLiteral("ID"));
  const QCommandLineOption poses(QStringLiteral("poses"), QStringLiteral("Poses CSV to write."),
                                 QStringLiteral("FILE"));
  const QCommandLineOption frames(QStringLiteral("frames"),
                                  QStringLiteral("Raw samples CSV to write."),
                                  QStringLiteral("FILE"));
  const QCommandLineOption c3d(QStringLiteral("c3d"), QStringLiteral("C3D file to write."),
                               QStringLiteral("FILE"));
  const QCommandLineOption trial(QStringLiteral("trial"),
                                 QStringLiteral("With --c3d: this accepted trial alone."),
                                 QStringLiteral("ID"));
  const QCommandLineOption fhir(QStringLiteral("fhir"),
                                QStringLiteral("FHIR R4 Bundle (JSON) to write."),
                                QStringLiteral("FILE"));
  const QCommandLineOption pseudonymise(
      QStringLiteral("pseudonymise"),
      QStringLiteral("No name or record number in any file written: a stable pseudonym "
                     "identifies the patient."));
  parser.addOptions({database, session, poses, frames, c3d, trial, fhir, pseudonymise});
  // OpenSim: a copy of the user's model with the measured ankle and subtalar axes.
  const QCommandLineOption osim(QStringLiteral("osim"),
                                QStringLiteral("OpenSim model to write (needs --model)."),
                                QStringLiteral("FILE"));
  const QCommandLineOption osimModel(
      QStringLiteral("model"),
      QStringLiteral("With --osim: the OpenSim 4.x model (.osim) to start from."),
      QStringLiteral("FILE"));
  parser.addOptions({osim, osimModel});
  const SignInOptions signInOptions = signInOptionSpecs();
  parser.addOptions({signInOptions.user, signInOptions.passwordFile});
  if (auto exit = parseOrExit(parser, arguments, command)) return *exit;
  if (auto exit = requireOptions(parser, {&session}, command)) return *exit;
  qint64 sessionId = 0;
  if (auto exit = sessionOption(parser, session, command, &sessionId)) return *exit;
  if (!parser.isSet(poses) && !parser.isSet(frames) && !parser.isSet(c3d) && !parser.isSet(fhir) &&
      !parser.isSet(osim)) {
    printError(command, QStringLiteral("nothing to export: give --poses FILE, --frames FILE, "
                                       "--c3d FILE, --fhir FILE and/or --osim FILE --model FILE"));
    return kExitUsage;
  }
  if (parser.isSet(osim) != parser.isSet(osimModel)) {
    printError(command, parser.isSet(osim) ? QStringLiteral("--osim needs --model IN.osim")
                                           : QStringLiteral("--model needs --osim"));
    return kExitUsage;
  }
  std::optional<qint64> trialId;
  if (parser.isSet(trial)) {
    if (!parser.isSet(c3d)) {
      printError(command, QStringLiteral("--trial needs --c3d"));
      return kExitUsage;
    }
    bool ok = false;
    trialId = parser.value(trial).toLongLong(&ok);
    if (!ok || *trialId <= 0) {
      printError(command,
                 QStringLiteral("--trial \"%1\" is not a trial id").arg(parser.value(trial)));
      return kExitUsage;
    }
  }
  storage::DatabaseConfig config;
  if (auto exit = databaseOption(parser, database, command, DatabaseFile::MustExist, &config))
    return *exit;
  config.actor = QStringLiteral("turmell-cli export");
  storage::OpenReport report;
  auto db = storage::Database::open(config, &report);
  if (!db) {
    printError(command, report.message);
    return kExitDataError;
  }
  // Identifiable exports for clinicians and administrators; researchers get pseudonymised ones.
  if (auto exit = signIn(parser, signInOptions, *db, command,
                         parser.isSet(pseudonymise) ? storage::Permission::ExportPseudonymised
                                                    : storage::Permission::ReadIdentifiable))
    return *exit;
  storage::ClinicalRecords records(*db);
  const auto s = records.session(sessionId);
  if (!s) {
    printError(command, QStringLiteral("session %1 does not exist").arg(sessionId));
    return kExitDataError;
  }
  const storage::Patient patient = records.patient(s->patientId).value_or(storage::Patient{});
  std::optional<QString> pseudonym;
  if (parser.isSet(pseudonymise)) {
    QString why;
    pseudonym = storage::patientPseudonym(*db, s->patientId, &why);
    if (!pseudonym) {
      printError(command, QStringLiteral("cannot pseudonymise: %1").arg(why));
      return kExitDataError;
    }
  }
  const auto trials = records.trialsOfSession(sessionId);

  if (parser.isSet(poses)) {
    // Exactly the poses the session's analysis fits (session::sessionPoses), to full
    // precision: 'turmell-cli fit' of this file reproduces the stored result. A trial whose base
    // slipped has its poses turned back by the base gyro; they carry the fit's offset group and
    // the slip's progress (analysis::LabelledPose), in two more columns.
    QString readError;
    const std::vector<analysis::LabelledPose> used =
        session::sessionPoses(records, sessionId, &readError);
    const bool offsets = std::any_of(used.begin(), used.end(), [](const analysis::LabelledPose& p) {
      return p.offsetGroup >= 0;
    });
    QString text = header(patient, *s, pseudonym);
    text += QStringLiteral(
        "# poses: platform vertices A, B, C in mm, device base frame; trial = trial kind\n");
    if (offsets)
      text += QStringLiteral(
          "# offset_group, offset_scale: a slipped base's samples, turned back by the base gyro; "
          "their vertices lack offset_scale times the slip's translation, which the fit "
          "estimates per group (-1: a sample as measured)\n");
    text += QStringLiteral("trial,A_x,A_y,A_z,B_x,B_y,B_z,C_x,C_y,C_z%1\n")
                .arg(offsets ? QStringLiteral(",offset_group,offset_scale") : QString());
    int rows = 0;
    for (const analysis::LabelledPose& p : used) {
      text += analysis::trialName(p.trial);
      for (const Eigen::Vector3d* v : {&p.points.A, &p.points.B, &p.points.C})
        for (int i = 0; i < 3; ++i) text += QLatin1Char(',') + number((*v)[i]);
      if (offsets)
        text += QStringLiteral(",%1,%2")
                    .arg(p.offsetGroup)
                    .arg(p.offsetGroup >= 0 ? number(p.offsetScale) : QStringLiteral("0"));
      text += QLatin1Char('\n');
      ++rows;
    }
    if (!readError.isEmpty()) {
      printError(command, readError);
      return kExitDataError;
    }
    if (!writeFile(parser.value(poses), text, command)) return kExitDataError;
    if (rows == 0)
      printError(command, QStringLiteral("warning: session %1 has no usable poses").arg(sessionId));
  }
  if (parser.isSet(frames)) {
    QString text = header(patient, *s, pseudonym);
    text += QStringLiteral(
        "# frames: device_seq (unwrapped frame counter), device_time_us (us since device "
        "boot), host_time_ms (ms since 1970-01-01T00:00Z), count_0..6 (ADC counts), imu1/imu2 "
        "accel in m/s^2 and gyro in deg/s, raw_frame (hex bytes as received)\n");
    text += QStringLiteral(
        "trial_id,trial,status,device_seq,device_time_us,host_time_ms,count_0,count_1,count_2,"
        "count_3,count_4,count_5,count_6,imu1_ax_mps2,imu1_ay_mps2,imu1_az_mps2,imu1_gx_dps,"
        "imu1_gy_dps,imu1_gz_dps,imu2_ax_mps2,imu2_ay_mps2,imu2_az_mps2,imu2_gx_dps,imu2_gy_dps,"
        "imu2_gz_dps,raw_frame\n");
    for (const storage::Trial& t : trials) {
      for (const storage::RawSample& r : records.samples(t.id)) {
        text += QStringLiteral("%1,%2,%3,%4,%5,%6")
                    .arg(t.id)
                    .arg(storage::toString(t.kind), storage::toString(t.status))
                    .arg(r.deviceSequence)
                    .arg(r.deviceTime_us)
                    .arg(r.hostTime_ms);
        for (qint32 c : r.counts) text += QLatin1Char(',') + QString::number(c);
        for (const Eigen::Vector3d* v :
             {&r.imu1Accel_mps2, &r.imu1Gyro_dps, &r.imu2Accel_mps2, &r.imu2Gyro_dps})
          for (int i = 0; i < 3; ++i) text += QLatin1Char(',') + number((*v)[i]);
        text += QLatin1Char(',') + QString::fromLatin1(r.rawFrame.toHex()) + QLatin1Char('\n');
      }
    }
    if (!writeFile(parser.value(frames), text, command)) return kExitDataError;
  }
  if (parser.isSet(c3d)) {
    const report::C3dExportOutcome out = report::exportSessionC3d(
        *db, sessionId, trialId, parser.value(c3d), parser.isSet(pseudonymise));
    if (!out.ok) {
      printError(command, out.message);
      return kExitDataError;
    }
  }
  if (parser.isSet(fhir)) {
    report::FhirOptions options;
    options.pseudonymise = parser.isSet(pseudonymise);
    const report::FhirExportOutcome out =
        report::exportSessionFhir(*db, sessionId, options, parser.value(fhir));
    if (!out.ok) {
      printError(command, out.message);
      return kExitDataError;
    }
  }
  if (parser.isSet(osim)) {
    const report::OsimExportOutcome out =
        report::exportSessionOsim(*db, sessionId, parser.value(osimModel), parser.value(osim));
    if (!out.ok) {
      printError(command, out.message);
      return kExitDataError;
    }
  }
  return kExitOk;
}

}  // namespace turmell::cli
