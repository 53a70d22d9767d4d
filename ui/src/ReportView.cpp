#include "turmell/ui/ReportView.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTextBrowser>
#include <QTextDocument>
#include <QVBoxLayout>

namespace turmell::ui {

ReportView::ReportView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("ReportView"));
  auto* layout = new QVBoxLayout(this);
  auto* row = new QHBoxLayout();
  auto* refresh = new QPushButton(tr("Re&fresh preview"), this);
  m_contents = new QComboBox(this);
  m_contents->setObjectName(QStringLiteral("reportContents"));
  m_contents->addItem(tr("This session"), QStringLiteral("session"));
  m_contents->addItem(tr("Progress: every visit of this side"), QStringLiteral("progress"));
  m_contents->setToolTip(
      tr("The session's report, or the progress report of every analysed "
         "visit of this session's ankle"));
  auto* contentsLabel = new QLabel(tr("Re&port of:"), this);
  contentsLabel->setBuddy(m_contents);
  m_language = new QComboBox(this);
  m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
  m_language->addItem(QStringLiteral("Español"), QStringLiteral("es"));
  auto* languageLabel = new QLabel(tr("Report &language:"), this);
  languageLabel->setBuddy(m_language);
  m_pdf = new QPushButton(tr("Export &PDF…"), this);
  m_csv = new QPushButton(tr("Export &CSV…"), this);
  m_pdf->setObjectName(QStringLiteral("exportPdf"));
  m_csv->setObjectName(QStringLiteral("exportCsv"));
  row->addWidget(refresh);
  row->addWidget(contentsLabel);
  row->addWidget(m_contents);
  row->addStretch(1);
  row->addWidget(languageLabel);
  row->addWidget(m_language);
  row->addWidget(m_pdf);
  row->addWidget(m_csv);
  layout->addLayout(row);
  m_preview = new QTextBrowser(this);
  m_preview->setObjectName(QStringLiteral("reportPreview"));
  layout->addWidget(m_preview, 1);
  connect(refresh, &QPushButton::clicked, this, &ReportView::refreshRequested);
  connect(m_pdf, &QPushButton::clicked, this, [this] {
    emit exportRequested(QStringLiteral("pdf"), m_language->currentData().toString());
  });
  connect(m_csv, &QPushButton::clicked, this, [this] {
    emit exportRequested(QStringLiteral("csv"), m_language->currentData().toString());
  });
  // The report's language starts as the application's (main sets the default locale with it).
  if (QLocale().language() == QLocale::Spanish) setLanguage(QStringLiteral("es"));
  connect(m_language, &QComboBox::currentIndexChanged, this, &ReportView::refreshRequested);
  connect(m_contents, &QComboBox::currentIndexChanged, this, [this] {
    setExportEnabled(m_pdf->isEnabled());  // the CSV is the session's only
    emit refreshRequested();
  });
  clearPreview();
}

void ReportView::clearPreview() {
  setPreviewHtml(contents() == QLatin1String("progress")
                     ? tr("<p>No progress report yet: this side has no analysed visit.</p>")
                     : tr("<p>No report yet: analyse the session first.</p>"));
  setExportEnabled(false);
}

void ReportView::setPreviewHtml(const QString& html) {
  if (m_document) {
    m_preview->setDocument(new QTextDocument(m_preview));
    delete m_document;
    m_document = nullptr;
  }
  m_preview->setHtml(html);
}

void ReportView::setPreviewDocument(QTextDocument* document) {
  document->setParent(this);
  m_preview->setDocument(document);
  delete m_document;
  m_document = document;
}

QString ReportView::language() const { return m_language->currentData().toString(); }

void ReportView::setLanguage(const QString& language) {
  const int i = m_language->findData(language);
  if (i >= 0) m_language->setCurrentIndex(i);
}
QString ReportView::previewText() const { return m_preview->toPlainText(); }

QString ReportView::previewTitle() const {
  return m_document ? m_document->metaInformation(QTextDocument::DocumentTitle) : QString();
}

void ReportView::setExportEnabled(bool enabled) {
  m_pdf->setEnabled(enabled);
  m_csv->setEnabled(enabled && contents() == QLatin1String("session"));
}

QString ReportView::contents() const { return m_contents->currentData().toString(); }

void ReportView::setContents(const QString& contents) {
  const int i = m_contents->findData(contents);
  if (i >= 0) m_contents->setCurrentIndex(i);
}

}  // namespace turmell::ui
