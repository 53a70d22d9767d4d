#pragma once

#include <QWidget>

QT_BEGIN_NAMESPACE
class QTextBrowser;
class QPushButton;
class QComboBox;
QT_END_NAMESPACE

namespace turmell::ui {

// The Report view: a preview of the session's report and its export. The document comes from
// the report area of the core (app/ builds it and hands it over as HTML).
class ReportView : public QWidget {
  Q_OBJECT

 public:
  explicit ReportView(QWidget* parent = nullptr);

  void setPreviewHtml(const QString& html);
  QString previewText() const;
  void setExportEnabled(bool enabled);

 signals:
  // format: "pdf" or "csv"; language: "en" or "es".
  void exportRequested(const QString& format, const QString& language);
  void refreshRequested();

 private:
  QTextBrowser* m_preview = nullptr;
  QComboBox* m_language = nullptr;
  QPushButton* m_pdf = nullptr;
  QPushButton* m_csv = nullptr;
};

}  // namespace turmell::ui
