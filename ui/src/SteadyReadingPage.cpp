#include "SteadyReadingPage.h"

namespace turmell::ui {

SteadyReadingPage::SteadyReadingPage(QWizard* wizard, CalibrationSource& source)
    : QWizardPage(wizard), m_owner(wizard) {
  connect(&source, &CalibrationSource::readingReady, this,
          [this](const acquisition::SteadyReading& r) {
            if (m_owner->currentPage() != this) return;
            m_reading = r;
            readingChanged();
          });
}

QPushButton* SteadyReadingPage::actionButton(const QString& text, const QString& objectName) {
  auto* b = new QPushButton(text, this);
  b->setObjectName(objectName);
  b->setAutoDefault(false);
  return b;
}

QLabel* SteadyReadingPage::addSteadyRow(QBoxLayout* layout, const QString& labelName,
                                        std::initializer_list<QPushButton*> buttons) {
  auto* row = new QHBoxLayout;
  auto* label = new QLabel(this);
  label->setObjectName(labelName);
  row->addWidget(label, 1);
  for (QPushButton* b : buttons) row->addWidget(b);
  layout->addLayout(row);
  return label;
}

void SteadyReadingPage::showAllWiresSteady(QLabel* label, QPushButton* action) const {
  const bool steady = allWiresSteady();
  label->setText(steady ? tr("● All wires steady") : tr("○ Waiting for all wires to be steady…"));
  label->setStyleSheet(QString::fromLatin1(steady ? kOk : kWait));
  action->setEnabled(steady);
}

}  // namespace turmell::ui
