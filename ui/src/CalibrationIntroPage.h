#pragma once

#include <QLabel>
#include <QVBoxLayout>
#include <QWizardPage>

#include "WizardParts.h"
#include "turmell/ui/CalibrationWizard.h"
#include "turmell/ui/NumberFormat.h"

// The calibration wizard's first page: what is needed, the device, the simulated jig.
// Private to CalibrationWizard.cpp, the one file that includes it.
namespace turmell::ui {

class CalibrationIntroPage : public QWizardPage {
 public:
  explicit CalibrationIntroPage(CalibrationWizard* wizard) : QWizardPage(wizard) {
    setTitle(CalibrationWizard::tr("Sensor calibration"));
    setSubTitle(
        CalibrationWizard::tr("About 10 minutes. Each of the seven draw wires is pulled "
                              "to known lengths; then the IMUs and the rest pose are "
                              "checked."));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(wizard::wrapped(
        CalibrationWizard::tr(
            "<p>You need:</p><ul><li>the calibration gauge with its marked lengths,</li>"
            "<li>the device on a stable table, the platform in its home (portable) position, "
            "nobody's foot in it,</li><li>about 10 minutes.</li></ul>"
            "<p>For each wire the wizard asks you to pull it to a gauge mark and hold it "
            "still; when the reading is steady, press <b>Record point</b>. The wizard fits the "
            "wire's offset and scale (length = d + counts / s) and refuses a fit whose points "
            "are too few or do not lie on a line, with the reason.</p>"),
        this));
    auto* device = new QLabel(this);
    device->setObjectName(QStringLiteral("calibrationDevice"));
    const QString serial = wizard->source().deviceSerial().isEmpty()
                               ? wizard->profile().serial
                               : wizard->source().deviceSerial();
    device->setText(CalibrationWizard::tr("Device: %1 (%2)").arg(serial, wizard->profile().name));
    layout->addWidget(device);
    if (wizard->source().simulated()) {
      layout->addWidget(
          wizard::wrapped(CalibrationWizard::tr("Simulated device: the wizard moves the "
                                                "simulated gauge jig for you."),
                          this));
    }
    layout->addStretch(1);
  }
};

}  // namespace turmell::ui
