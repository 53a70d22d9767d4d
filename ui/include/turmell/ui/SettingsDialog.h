#pragma once

#include <QDialog>

#include "turmell/ui/AppSettings.h"

QT_BEGIN_NAMESPACE
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;
class QLineEdit;
QT_END_NAMESPACE

namespace turmell::ui {

// Edits AppSettings. The language takes effect at the next start.
class SettingsDialog : public QDialog {
  Q_OBJECT

 public:
  explicit SettingsDialog(const AppSettings& settings, QWidget* parent = nullptr);
  AppSettings settings() const;

 private:
  AppSettings m_base;
  QComboBox* m_language = nullptr;
  QDoubleSpinBox* m_threshold = nullptr;
  QSpinBox* m_hold = nullptr;
  QSpinBox* m_trials = nullptr;
  QSpinBox* m_neutral = nullptr;
  QSpinBox* m_maxAge = nullptr;
  QSpinBox* m_idleLock = nullptr;
  QDoubleSpinBox* m_window = nullptr;
  QDoubleSpinBox* m_repeatability = nullptr;
  QLineEdit* m_profile = nullptr;
  QLineEdit* m_database = nullptr;
};

}  // namespace turmell::ui
