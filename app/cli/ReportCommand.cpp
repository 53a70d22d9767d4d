#include <QFileInfo>
#include <QImage>
#include <QLoggingCategory>
#include <QSettings>

#include "CliCommon.h"
#include "Commands.h"
#include "turmell/Version.h"
#include "turmell/report/ReportData.h"
#include "turmell/report/ReportExport.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Database.h"

namespace turmell::cli {
namespace {

// The desktop application's settings (ui::AppSettings keeps them in this store): its language
// and the clinic's name and logo for the report header.
QSettings guiSettings() {
  return QSettings(QString::fromLatin1(kOrganizationName), QString::fromLatin1(kApplicationName));
}

}  // namespace

int runReport(const QStringList& arguments) {
  QLoggingCategory::setFilterRules(
      QStringLiteral("turmell.storage.info=false\nturmell.storage.warning=false\n"
                     "turmell.report.info=false\nturmell.report.warning=false"));
  const QString command = QStringLiteral("report");
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Writes a session's report from its stored result: the PDF (A4, English or Spanish), the "
      "results CSV (one row per axis) or, with --samples, the per-sample CSV (poses and θ1/θ2). "
      "The file is written whole or not at all, and the export is recorded in the audit log. "
      "Columns and contents: docs/report.md."));
  const QCommandLineOption database(QStringLiteral("database"),
                                    QStringLiteral("SQLite file or postgresql:... settings."),
                                    QStringLiteral("DB"));
  const QCommandLineOption session(QStringLiteral("session"), QStringLiteral("Session id."),
                                   QStringLiteral("ID"));
  const QCommandLineOption format(QStringLiteral("format"), QStringLiteral("pdf (default) or csv."),
                                  QStringLiteral("FORMAT"), QStringLiteral("pdf"));
  const QCommandLineOption language(
      QStringLiteral("lang"),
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
  parser.addOptions({database, session, format, language, samples, out, clinic, logo});
  if (auto exit = parseOptionsOrExit(parser, arguments, command)) return *exit;
  if (auto exit = requireOptions(parser, {&database, &session, &out}, command)) return *exit;

  qint64 sessionId = 0;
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
  storage::ClinicalRecords records(*db);
  QString error;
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
