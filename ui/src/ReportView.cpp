#include "turmell/ui/ReportView.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace turmell::ui {

ReportView::ReportView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("ReportView"));
  auto* layout = new QVBoxLayout(this);
  auto* row = new QHBoxLayout();
  auto* refresh = new QPushButton(tr("Re&fresh preview"), this);
  m_language = new QComboBox(this);
  m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
  m_language->addItem(QStringLiteral("Español"), QStringLiteral("es"));
  auto* languageLabel = new QLabel(tr("Report &language:"), this);
  languageLabel->setBuddy(m_language);
  m_pdf = new QPushButton(tr("Export &PDF…"), this);
  m_csv = new QPushButton(tr("Export &CSV…"), this);
  row->addWidget(refresh);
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
  setPreviewHtml(tr("<p>No report yet: analyse the session first.</p>"));
  setExportEnabled(false);
}

void ReportView::setPreviewHtml(const QString& html) { m_preview->setHtml(html); }
QString ReportView::previewText() const { return m_preview->toPlainText(); }

void ReportView::setExportEnabled(bool enabled) {
  m_pdf->setEnabled(enabled);
  m_csv->setEnabled(enabled);
}

}  // namespace turmell::ui
