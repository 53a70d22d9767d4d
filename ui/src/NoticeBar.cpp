#include "turmell/ui/NoticeBar.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>

namespace turmell::ui {

NoticeBar::NoticeBar(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("NoticeBar"));
  setAttribute(Qt::WA_StyledBackground, true);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(8, 4, 4, 4);
  m_text = new QLabel(this);
  m_text->setWordWrap(true);
  m_text->setTextFormat(Qt::PlainText);
  m_close = new QToolButton(this);
  m_close->setText(tr("Dismiss"));
  m_close->setAutoRaise(true);
  layout->addWidget(m_text, 1);
  layout->addWidget(m_close);
  connect(m_close, &QToolButton::clicked, this, &NoticeBar::clearNotice);
  hide();
}

void NoticeBar::showNotice(const QString& text, Level level) {
  const char* colours[] = {"#e3f2fd", "#fff4ce", "#fde7e9"};
  const char* borders[] = {"#90caf9", "#e6a100", "#c62828"};
  const int i = static_cast<int>(level);
  setStyleSheet(QStringLiteral("#NoticeBar { background: %1; border: 1px solid %2; }")
                    .arg(QLatin1String(colours[i]), QLatin1String(borders[i])));
  m_text->setText(text);
  show();
}

void NoticeBar::clearNotice() {
  m_text->clear();
  hide();
}

QString NoticeBar::text() const { return m_text->text(); }

}  // namespace turmell::ui
