#include "turmell/ui/SettingsDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace turmell::ui {

namespace {

QWidget* withBrowse(QLineEdit* edit, QWidget* parent, const QString& title, bool save) {
  auto* box = new QWidget(parent);
  auto* row = new QHBoxLayout(box);
  row->setContentsMargins(0, 0, 0, 0);
  auto* browse = new QPushButton(QObject::tr("Browse…"), box);
  row->addWidget(edit, 1);
  row->addWidget(browse);
  QObject::connect(browse, &QPushButton::clicked, box, [edit, parent, title, save] {
    const QString path =
        save ? QFileDialog::getSaveFileName(parent, title, edit->text(), {}, nullptr,
                                            QFileDialog::DontConfirmOverwrite)
             : QFileDialog::getOpenFileName(parent, title, edit->text());
    if (!path.isEmpty()) edit->setText(path);
  });
  return box;
}

}  // namespace

SettingsDialog::SettingsDialog(const AppSettings& s, QWidget* parent) : QDialog(parent), m_base(s) {
  setObjectName(QStringLiteral("SettingsDialog"));
  setWindowTitle(tr("Settings"));
  auto* form = new QFormLayout();

  m_language = new QComboBox(this);
  m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
  m_language->addItem(QStringLiteral("Español"), QStringLiteral("es"));
  m_language->setCurrentIndex(s.language == QLatin1String("es") ? 1 : 0);
  form->addRow(tr("&Language (after restart):"), m_language);

  m_threshold = new QDoubleSpinBox(this);
  m_threshold->setRange(0.01, 20.0);
  m_threshold->setDecimals(2);
  m_threshold->setSingleStep(0.05);
  m_threshold->setSuffix(tr(" g/s"));
  m_threshold->setValue(s.jerkThreshold);
  form->addRow(tr("&Jerk threshold:"), m_threshold);

  m_hold = new QSpinBox(this);
  m_hold->setRange(0, 5000);
  m_hold->setSingleStep(50);
  m_hold->setSuffix(tr(" ms"));
  m_hold->setValue(s.jerkHold_ms);
  form->addRow(tr("Trial ends after &quiet for:"), m_hold);

  m_neutral = new QSpinBox(this);
  m_neutral->setRange(1, 5);
  m_neutral->setValue(s.neutralTrials);
  form->addRow(tr("&Neutral trials:"), m_neutral);

  m_trials = new QSpinBox(this);
  m_trials->setRange(1, 10);
  m_trials->setValue(s.trialsPerKind);
  form->addRow(tr("&Flexion and inversion trials each:"), m_trials);

  m_maxAge = new QSpinBox(this);
  m_maxAge->setRange(1, 3650);
  m_maxAge->setSuffix(tr(" days"));
  m_maxAge->setValue(s.calibrationMaxAgeDays);
  form->addRow(tr("Warn when the calibration is older than:"), m_maxAge);

  m_window = new QDoubleSpinBox(this);
  m_window->setRange(2.0, 120.0);
  m_window->setDecimals(0);
  m_window->setSuffix(tr(" s"));
  m_window->setValue(s.plotWindow_s);
  form->addRow(tr("Live plot &window:"), m_window);

  m_repeatability = new QDoubleSpinBox(this);
  m_repeatability->setObjectName(QStringLiteral("romRepeatability"));
  m_repeatability->setRange(0.0, 20.0);
  m_repeatability->setDecimals(1);
  m_repeatability->setSingleStep(0.1);
  m_repeatability->setSuffix(tr("°"));
  m_repeatability->setValue(s.romRepeatability_deg);
  m_repeatability->setToolTip(
      tr("σ per visit added to a ROM change before it is called beyond measurement error (0: "
         "none). The default 2.8° is borrowed from goniometry (Konor et al. 2012) until the "
         "Turmell-Meter has a test-retest study of its own."));
  form->addRow(tr("Between-visit &repeatability of ROM:"), m_repeatability);

  m_idleLock = new QSpinBox(this);
  m_idleLock->setObjectName(QStringLiteral("idleLock"));
  m_idleLock->setRange(0, 240);
  m_idleLock->setSuffix(tr(" min"));
  m_idleLock->setSpecialValueText(tr("never"));
  m_idleLock->setValue(s.idleLockMinutes);
  m_idleLock->setToolTip(
      tr("On records with accounts, Turmell hides them after this long "
         "without use until the password is typed again."));
  form->addRow(tr("&Lock when unused for:"), m_idleLock);

  m_profile = new QLineEdit(s.deviceProfilePath, this);
  m_profile->setPlaceholderText(tr("built-in prototype"));
  form->addRow(tr("Device &profile:"), withBrowse(m_profile, this, tr("Device profile"), false));

  m_database = new QLineEdit(s.databasePath, this);
  m_database->setPlaceholderText(tr("default location"));
  form->addRow(tr("&Database:"), withBrowse(m_database, this, tr("Database"), true));

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(buttons);
}

AppSettings SettingsDialog::settings() const {
  AppSettings s = m_base;
  s.language = m_language->currentData().toString();
  s.jerkThreshold = m_threshold->value();
  s.jerkHold_ms = m_hold->value();
  s.neutralTrials = m_neutral->value();
  s.trialsPerKind = m_trials->value();
  s.calibrationMaxAgeDays = m_maxAge->value();
  s.plotWindow_s = m_window->value();
  s.romRepeatability_deg = m_repeatability->value();
  s.idleLockMinutes = m_idleLock->value();
  s.deviceProfilePath = m_profile->text().trimmed();
  s.databasePath = m_database->text().trimmed();
  return s;
}

}  // namespace turmell::ui
