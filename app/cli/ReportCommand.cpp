#include <QFileInfo>
#include <QImage>
#include <QLoggingCategory>
#include <QSettings>

#include "CliCommon.h"
#include "Commands.h"
#include "SignIn.h"
#include "turmell/Version.h"
#include "turmell/report/ProgressReport.h"
#include "turmell/report/ReportData.h"
#include "turmell/report/ReportExport.h"
#include "turmell/session/PatientProgress.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Database.h"

namespace turmell::cli {
namespace {

// The desktop application's settings (ui::AppSettings keeps them in this store): its language
// and the clinic's name and logo for the report header.
QSettings guiSettings() {
  return QSettings(QString::fromLatin1(kOrganizationName), QString::fromLatin1(kApplicationName));
}

// The progress report of `who`'s ankle (`side`, or the one 'turmell-cli progress' chooses).
int writeProgressReport(storage::Database& db, storage::ClinicalRecords& records,
                        const QString& who, std::optional<storage::Side> side,
                        const report::ReportOptions& options, const QString& path) {
  const QString command = QStringLiteral("report");
  QString error;
  const std::optional<storage::Patient> patient = findPatient(records, who, &error);
  if (!patient) {
    printError(command, error);
    return kExitDataError;
  }
  if (!side) side = session::patientProgress(records, patient->id).side;
  const auto data = report::loadProgressReportData(records, patient->id, *side, &error);
  if (!data) {
    printError(command, error);
    return kExitDataError;
  }
  const report::ExportOutcome outcome = report::exportProgressReport(db, *data, options, path);
  if (!outcome.ok) {
    printError(command, outcome.message);
    return kExitDataError;
  }
  return kExitOk;
}

}  // namespace

int runReport(const QStringList& arguments) {
  QLoggingCategory::setFilterRules(
      QStringLiteral("turmell.storage.info=false\nturmell.storage.warning=false\n"
                     "turmell.report.info=false\nturmell.report.warning=false"));
  const QString command = QStringLiteral("report");
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Writes a session's report from its stored result: the PDF (A4, English or Spanish; page 1 "
      "the clinical summary, then the technical pages), the results CSV (one row per axis) or, "
      "with --samples, the per-sample CSV (poses and θ1/θ2). With --progress --patient, the "
      "progress report PDF instead: every visit of one ankle, the changes between visits and "
      "left against right. The file is written whole or not at all, and the export is recorded "
      "in the audit log. Columns and contents: docs/report.md."));
  const QCommandLineOption database(QStringLiteral("database"),
                                    QStringLiteral("SQLite file or postgresql:... settings."),
                                    QStringLiteral("DB"));
  const QCommandLineOption session(QStringLiteral("session"), QStringLiteral("Session id."),
                                   QStringLiteral("ID"));
  const QCommandLineOption format(QStringLiteral("format"), QStringLiteral("pdf (default) or csv."),
                                  QStringLiteral("FORMAT"), QStringLiteral("pdf"));
  const QCommandLineOption progress(
      QStringLiteral("progress"),
      QStringLiteral("The progress report of one patient's ankle (PDF) instead of a session's "
                     "report; needs --patient."));
  const QCommandLineOption patient(
      QStringLiteral("patient"),
      QStringLiteral("With --progress: the patient, the clinic's identifier or the record id."),
      QStringLiteral("ID"));
  const QCommandLineOption side(
      QStringLiteral("side"),
      QStringLiteral("With --progress: left or right (default: the patient's involved side, else "
                     "the side of the newest visit, as 'turmell-cli progress')."),
      QStringLiteral("SIDE"));
  const QCommandLineOption language(
      QStringList{QStringLiteral("lang"), QStringLiteral("language")},
      QStringLiteral("Report language, en or es (default: the application's language setting, "
                     "else English)."),
      QStringLiteral("LANG"));
  const QCommandLineOption samples(
      QStringLiteral("samples"),
      QStringLiteral("With --format csv: one row per stored pose instead of the results."));
  const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("The file to write."),
                               QStringLiteral("FILE"));
  const QCommandLineOption clinic(
      QStringLiteral("clinic"),
      QStringLiteral("Clinic name for the header (default: the application's setting)."),
      QStringLiteral("NAME"));
  const QCommandLineOption logo(
      QStringLiteral("logo"),
      QStringLiteral("Logo image (PNG, JPEG) for the header (default: the application's "
                     "setting)."),
      QStringLiteral("FILE"));
  parser.addOptions(
      {database, session, progress, patient, side, format, language, samples, out, clinic, logo});
  const SignInOptions signInOptions = signInOptionSpecs();
  parser.addOptions({signInOptions.user, signInOptions.passwordFile});
  if (auto exit = parseOptionsOrExit(parser, arguments, command)) return *exit;
  const bool progressReport = parser.isSet(progress);
  if (progressReport) {
    if (auto exit = requireOptions(parser, {&database, &patient, &out}, command)) return *exit;
    for (const QCommandLineOption* o : {&session, &samples})
      if (parser.isSet(*o)) {
        printError(command,
                   QStringLiteral("--%1 does not go with --progress").arg(o->names().constFirst()));
        return kExitUsage;
      }
    if (parser.value(format) != QLatin1String("pdf")) {
      printError(command, QStringLiteral("the progress report is a PDF (--format pdf)"));
      return kExitUsage;
    }
  } else {
    if (auto exit = requireOptions(parser, {&database, &session, &out}, command)) return *exit;
    for (const QCommandLineOption* o : {&patient, &side})
      if (parser.isSet(*o)) {
        printError(command, QStringLiteral("--%1 needs --progress").arg(o->names().constFirst()));
        return kExitUsage;
      }
  }
  std::optional<storage::Side> chosenSide;
  if (parser.isSet(side)) {
    chosenSide = storage::sideFromString(parser.value(side));
    if (!chosenSide) {
      printError(command,
                 QStringLiteral("--side \"%1\" is not left or right").arg(parser.value(side)));
      return kExitUsage;
    }
  }

  qint64 sessionId = 0;
  if (!progressReport)
    if (auto exit = sessionOption(parser, session, command, &sessionId)) return *exit;
  const QString formatText = parser.value(format);
  if (formatText != QLatin1String("pdf") && formatText != QLatin1String("csv")) {
    printError(command, QStringLiteral("--format \"%1\" is not pdf or csv").arg(formatText));
    return kExitUsage;
  }
  if (parser.isSet(samples) && formatText != QLatin1String("csv")) {
    printError(command, QStringLiteral("--samples needs --format csv"));
    return kExitUsage;
  }
  const report::ExportFormat exportFormat =
      formatText == QLatin1String("pdf") ? report::ExportFormat::Pdf
      : parser.isSet(samples)            ? report::ExportFormat::SamplesCsv
                                         : report::ExportFormat::ResultsCsv;

  QSettings settings = guiSettings();
  report::ReportOptions options;
  if (parser.isSet(language)) {
    const auto l = report::parseLanguage(parser.value(language));
    if (!l) {
      printError(command,
                 QStringLiteral("--lang \"%1\" is not en or es").arg(parser.value(language)));
      return kExitUsage;
    }
    options.language = *l;
  } else {
    options.language =
        report::parseLanguage(settings.value(QStringLiteral("ui/language")).toString())
            .value_or(report::Language::English);
  }
  options.clinicName = parser.isSet(clinic)
                           ? parser.value(clinic)
                           : settings.value(QStringLiteral("report/clinic_name")).toString();
  const QString logoPath = parser.isSet(logo)
                               ? parser.value(logo)
                               : settings.value(QStringLiteral("report/logo")).toString();
  if (!logoPath.isEmpty()) {
    options.logo = QImage(logoPath);
    if (options.logo.isNull()) {
      printError(command, QStringLiteral("cannot read the logo image %1").arg(logoPath));
      return kExitDataError;
    }
  }

  storage::DatabaseConfig config;
  if (auto exit = databaseOption(parser, database, command, DatabaseFile::MustExist, &config))
    return *exit;
  config.actor = QStringLiteral("turmell-cli report");
  storage::OpenReport openReport;
  auto db = storage::Database::open(config, &openReport);
  if (!db) {
    printError(command, openReport.message);
    return kExitDataError;
  }
  if (auto exit =
          signIn(parser, signInOptions, *db, command, storage::Permission::ReadIdentifiable))
    return *exit;
  storage::ClinicalRecords records(*db);
  QString error;
  if (progressReport)
    return writeProgressReport(*db, records, parser.value(patient).trimmed(), chosenSide, options,
                               parser.value(out));
  const auto data = report::loadReportData(records, sessionId, &error);
  if (!data) {
    printError(command, error);
    return kExitDataError;
  }
  if (!data->result && exportFormat != report::ExportFormat::SamplesCsv) {
    printError(command,
               QStringLiteral("session %1 has no stored result (analyse it first)").arg(sessionId));
    return kExitDataError;
  }
  const report::ExportOutcome outcome =
      report::exportReport(*db, *data, options, exportFormat, parser.value(out));
  if (!outcome.ok) {
    printError(command, outcome.message);
    return kExitDataError;
  }
  return kExitOk;
}

}  // namespace turmell::cli
