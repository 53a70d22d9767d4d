// The controller's reports: the Report view's preview, printing and export of the open session's
// report or of the progress of its side, and the Progress view's progress report of a side.
#include <QDir>
#include <QFutureWatcher>
#include <QPageLayout>
#include <QPageSize>
#include <QPrintPreviewDialog>
#include <QPrinter>
#include <QSettings>
#include <QTextDocument>
#include <QThread>
#include <QtConcurrent>
#include <variant>

#include "EnumMapping.h"
#include "SaveDialog.h"
#include "SessionController.h"
#include "WorkerPriority.h"
#include "turmell/report/ProgressReport.h"
#include "turmell/report/ReportData.h"
#include "turmell/report/ReportDocument.h"
#include "turmell/report/ReportExport.h"
#include "turmell/ui/LiveView.h"
#include "turmell/ui/NoticeBar.h"
#include "turmell/ui/PlatformView.h"
#include "turmell/ui/ReportView.h"

namespace turmell::app {
namespace {

// The report's options in the GUI: the Report view's language, the clinic's name and logo from
// the settings (report/clinic_name, report/logo), and the live 3D view as the snapshot when it is
// on screen (Qt3D renders only exposed windows; else the report paints its own view).
report::ReportOptions reportOptions(ui::MainWindow& window) {
  report::ReportOptions o;
  o.language =
      report::parseLanguage(window.reportView()->language()).value_or(report::Language::English);
  QSettings settings;
  o.clinicName = settings.value(QStringLiteral("report/clinic_name")).toString();
  const QString logo = settings.value(QStringLiteral("report/logo")).toString();
  if (!logo.isEmpty()) o.logo = QImage(logo);
  ui::PlatformView* view = window.liveView()->platformView();
  if (view->rendering() && view->isVisible()) o.snapshot = view->renderToImage(1500);
  return o;
}

report::ReportContent build(const LoadedReport& loaded, const report::ReportOptions& options) {
  if (const auto* s = std::get_if<report::ReportData>(&loaded))
    return report::buildReport(*s, options);
  return report::buildProgressReport(std::get<report::ProgressReportData>(loaded), options);
}

// A file name that says whose report it is.
QString fileStem(const LoadedReport& loaded) {
  if (const auto* s = std::get_if<report::ReportData>(&loaded))
    return sessionFileStem(s->patient.identifier, storage::toString(s->session.side),
                           s->session.id);
  const auto& p = std::get<report::ProgressReportData>(loaded);
  return QStringLiteral("%1-%2-progress").arg(p.patient.identifier, storage::toString(p.side));
}

// A save dialog for a PDF or a CSV file.
QString askSavePath(QWidget* parent, const QString& title, bool pdf, const QString& stem) {
  return app::askSavePath(parent, title,
                          pdf ? SessionController::tr("PDF documents (*.pdf)")
                              : SessionController::tr("CSV files (*.csv)"),
                          pdf ? QStringLiteral("pdf") : QStringLiteral("csv"), stem);
}

// The export's outcome in the notice bar: the file written, or why nothing was.
void announceExport(ui::MainWindow& window, const report::ExportOutcome& out, const QString& path) {
  if (out.ok)
    window.notice()->showNotice(
        SessionController::tr("Exported %1.").arg(QDir::toNativeSeparators(path)),
        ui::NoticeBar::Level::Info);
  else
    window.notice()->showNotice(out.message, ui::NoticeBar::Level::Error);
}

}  // namespace

std::optional<report::ProgressReportData> SessionController::loadProgressReport(qint64 patientId,
                                                                                storage::Side side,
                                                                                QString* error) {
  // The verdicts with the repeatability of the settings, as the Progress view shows them.
  analysis::Repeatability repeatability;
  repeatability.rom_deg = m_settings.romRepeatability_deg;
  return report::loadProgressReportData(*m_records, patientId, side, error, repeatability);
}

std::optional<LoadedReport> SessionController::loadReportOfView(QString* problem,
                                                                bool* nothingYet) {
  *nothingYet = false;
  if (!m_records || !m_workspace) return std::nullopt;
  QString error;
  if (m_window.reportView()->contents() == QLatin1String("progress")) {
    std::optional<report::ProgressReportData> data =
        loadProgressReport(m_workspace->patient.id, m_workspace->session.side, &error);
    if (!data) {
      *problem = error;
      *nothingYet = m_records->patient(m_workspace->patient.id).has_value();  // no result yet
      return std::nullopt;
    }
    return LoadedReport(std::move(*data));
  }
  std::optional<report::ReportData> data =
      report::loadReportData(*m_records, m_workspace->session.id, &error);
  if (!data || !data->result) {
    *problem = data ? tr("The session has no stored result: analyse it first.") : error;
    *nothingYet = data.has_value();
    return std::nullopt;
  }
  return LoadedReport(std::move(*data));
}

void SessionController::exportFromReportView(const QString& format, const QString& language) {
  QString problem;
  bool nothingYet = false;
  const std::optional<LoadedReport> loaded = loadReportOfView(&problem, &nothingYet);
  if (!loaded) {
    if (!problem.isEmpty()) m_window.notice()->showNotice(problem, ui::NoticeBar::Level::Error);
    return;
  }
  const bool pdf = format == QLatin1String("pdf");
  const bool progress = std::holds_alternative<report::ProgressReportData>(*loaded);
  if (progress && !pdf) return;  // the view offers the CSV for a session only
  const QString path = askSavePath(&m_window,
                                   progress ? tr("Export the progress report as PDF")
                                   : pdf    ? tr("Export the report as PDF")
                                            : tr("Export the results as CSV"),
                                   pdf, fileStem(*loaded));
  if (path.isEmpty()) return;
  report::ReportOptions options = reportOptions(m_window);
  options.language = report::parseLanguage(language).value_or(options.language);
  const report::ExportOutcome out =
      progress
          ? report::exportProgressReport(
                m_records->database(), std::get<report::ProgressReportData>(*loaded), options, path)
          : report::exportReport(
                m_records->database(), std::get<report::ReportData>(*loaded), options,
                pdf ? report::ExportFormat::Pdf : report::ExportFormat::ResultsCsv, path);
  announceExport(m_window, out, path);
}

void SessionController::exportProgressReport(ui::Side side) {
  if (!m_records || !m_patient) return;
  QString error;
  const std::optional<report::ProgressReportData> data =
      loadProgressReport(m_patient->id, toStorage(side), &error);
  if (!data) {
    m_window.notice()->showNotice(error, ui::NoticeBar::Level::Error);
    return;
  }
  const QString path = askSavePath(&m_window, tr("Export the progress report as PDF"), true,
                                   fileStem(LoadedReport(*data)));
  if (path.isEmpty()) return;
  const report::ExportOutcome out =
      report::exportProgressReport(m_records->database(), *data, reportOptions(m_window), path);
  announceExport(m_window, out, path);
}

void SessionController::printReport() {
  QString problem;
  bool nothingYet = false;
  const std::optional<LoadedReport> loaded = loadReportOfView(&problem, &nothingYet);
  if (!loaded) {
    if (!problem.isEmpty()) m_window.notice()->showNotice(problem, ui::NoticeBar::Level::Error);
    return;
  }
  const report::ReportContent content = build(*loaded, reportOptions(m_window));
  QPrinter printer(QPrinter::HighResolution);
  printer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                    QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter));
  printer.setFullPage(true);
  printer.setDocName(content.title);
  QPrintPreviewDialog preview(&printer, &m_window);
  preview.setObjectName(QStringLiteral("printPreview"));
  preview.setWindowTitle(tr("Print the report"));
  connect(&preview, &QPrintPreviewDialog::paintRequested, this,
          [&content](QPrinter* p) { report::paintReport(content, *p); });
  preview.exec();
}

void SessionController::showReportPreview() {
  if (!m_records || !m_workspace) return;
  // Whatever is still being built for the view is superseded, also when nothing replaces it.
  const int request = ++m_previewRequest;
  QString problem;
  bool nothingYet = false;
  const std::optional<LoadedReport> loaded = loadReportOfView(&problem, &nothingYet);
  if (!loaded) {
    // Nothing to show yet: the view says so ("analyse the session first", "no analysed visit");
    // a records problem is said in the notice bar.
    m_window.reportView()->clearPreview();
    if (!nothingYet) m_window.notice()->showNotice(problem, ui::NoticeBar::Level::Error);
    return;
  }
  m_window.reportView()->setExportEnabled(true);
  // The report's pictures (QPainter on QImage) and the document's layout are built on a worker;
  // the document is moved to the GUI thread before it is handed over.
  const quint64 generation = m_generation;
  QThread* gui = thread();
  auto* watcher = new QFutureWatcher<QTextDocument*>(this);
  connect(watcher, &QFutureWatcher<QTextDocument*>::finished, this,
          [this, watcher, request, generation] {
            QTextDocument* document = watcher->result();
            watcher->deleteLater();
            if (request == m_previewRequest && generation == m_generation)
              m_window.reportView()->setPreviewDocument(document);
            else
              delete document;  // superseded by a newer preview or another session
          });
  const QFuture<QTextDocument*> task =
      QtConcurrent::run(&m_background, [loaded = *loaded, options = reportOptions(m_window), gui] {
        runBelowGuiPriority();
        QTextDocument* document = report::makeDocument(build(loaded, options));
        document->moveToThread(gui);
        return document;
      });
  m_previewTasks.addFuture(task);
  watcher->setFuture(task);
}

}  // namespace turmell::app
