#pragma once

#include <QBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QWizard>
#include <QWizardPage>
#include <initializer_list>
#include <optional>

#include "turmell/acquisition/SteadyReading.h"
#include "turmell/ui/CalibrationSource.h"

// The pages of the calibration and registration wizards that act on the device's steady
// readings.
namespace turmell::ui {

// Style sheets of the wizards' status texts: passed, refused, still waiting.
inline constexpr const char* kOk = "color: #1b5e20; font-weight: bold;";
inline constexpr const char* kBad = "color: #b71c1c; font-weight: bold;";
inline constexpr const char* kWait = "color: #8a5a00;";

// A wizard page that keeps the latest steady reading of `source` while it is the wizard's
// current page, and calls readingChanged() after each one. Its steadiness label stands in one row
// with the page's action buttons (addSteadyRow).
class SteadyReadingPage : public QWizardPage {
  Q_OBJECT

 public:
  SteadyReadingPage(QWizard* wizard, CalibrationSource& source);

 protected:
  // A new reading arrived while this page is current; reading() holds it.
  virtual void readingChanged() = 0;

  // The latest reading, none before the first one or since forgetReading().
  const std::optional<acquisition::SteadyReading>& reading() const { return m_reading; }
  void forgetReading() { m_reading.reset(); }
  bool allWiresSteady() const { return m_reading && m_reading->allSteady(); }

  // A button of the page that Enter does not press (Enter stays with the wizard's Next).
  QPushButton* actionButton(const QString& text, const QString& objectName);
  // Adds a row to `layout`: the steadiness label, named `labelName`, taking the free width, then
  // `buttons`. Returns the label.
  QLabel* addSteadyRow(QBoxLayout* layout, const QString& labelName,
                       std::initializer_list<QPushButton*> buttons);
  // For a page that needs every wire steady: says in `label` whether they all are, and enables
  // `action` only then.
  void showAllWiresSteady(QLabel* label, QPushButton* action) const;

 private:
  QWizard* m_owner;
  std::optional<acquisition::SteadyReading> m_reading;
};

}  // namespace turmell::ui
