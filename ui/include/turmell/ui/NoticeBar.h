#pragma once

#include <QWidget>

QT_BEGIN_NAMESPACE
class QLabel;
class QToolButton;
QT_END_NAMESPACE

namespace turmell::ui {

// A non-modal notice across the window (disconnects, storage problems): it never blocks the
// work, says what happened and disappears when dismissed or cleared.
class NoticeBar : public QWidget {
  Q_OBJECT

 public:
  enum class Level { Info, Warning, Error };

  explicit NoticeBar(QWidget* parent = nullptr);

  void showNotice(const QString& text, Level level = Level::Warning);
  void clearNotice();
  QString text() const;

 private:
  QLabel* m_text = nullptr;
  QToolButton* m_close = nullptr;
};

}  // namespace turmell::ui
