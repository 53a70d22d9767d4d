#pragma once

#include <QWidget>

QT_BEGIN_NAMESPACE
class QTextBrowser;
class QPushButton;
class QComboBox;
class QTextDocument;
QT_END_NAMESPACE

namespace turmell::ui {

// The Report view: a preview of the session's report and its export. The document comes from
// the report area of the core (app/ builds it and hands it over as HTML).
class ReportView : public QWidget {
  Q_OBJECT

 public:
  explicit ReportView(QWidget* parent = nullptr);

  void setPreviewHtml(const QString& html);
  // Shows `document` (e.g. the report's own QTextDocument, images included) and takes it over;
  // the previous one is deleted.
  void setPreviewDocument(QTextDocument* document);
  QString previewText() const;
  // The shown report document's title (empty without one).
  QString previewTitle() const;
  // Back to "no report yet" with the exports disabled (another session is shown).
  void clearPreview();
  bool hasDocument() const { return m_document != nullptr; }
  void setExportEnabled(bool enabled);
  // The report language chosen: "en" or "es".
  QString language() const;
  void setLanguage(const QString& language);
  // What the report holds: "session" (this session's report) or "progress" (every analysed
  // visit of this session's side). The CSV export is the session's only.
  QString contents() const;
  void setContents(const QString& contents);

 signals:
  // format: "pdf" or "csv"; language: "en" or "es".
  void exportRequested(const QString& format, const QString& language);
  // Also emitted when the report language changes, so the preview follows it.
  void refreshRequested();

 private:
  QTextBrowser* m_preview = nullptr;
  QTextDocument* m_document = nullptr;  // the shown report document, owned
  QComboBox* m_language = nullptr;
  QComboBox* m_contents = nullptr;
  QPushButton* m_pdf = nullptr;
  QPushButton* m_csv = nullptr;
};

}  // namespace turmell::ui
