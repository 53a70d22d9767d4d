#pragma once

#include <QSettings>
#include <QString>

#include "turmell/analysis/ClinicalComparison.h"

namespace turmell::ui {

// The persistent settings of the desktop application (QSettings, the platform's native store).
struct AppSettings {
  QString language = QStringLiteral("en");  // "en" or "es"
  double jerkThreshold = 0.12;              // g/s: a trial starts when the jerk rises above it
  int jerkHold_ms = 400;                    // ... and ends after this long below it
  int trialsPerKind = 2;                    // flexion and inversion trials of a capture
  int neutralTrials = 1;
  int calibrationMaxAgeDays = 30;
  QString deviceProfilePath;  // empty: the built-in prototype
  QString databasePath;       // empty: the default location
  QString lastPort;
  int lastBaud = 500000;
  double plotWindow_s = 10.0;
  // The between-visit repeatability σ of a ROM value that the Progress view adds before it calls
  // a change beyond measurement error (0: none). The default is borrowed from goniometry
  // (analysis::kDefaultRomRepeatability_deg, docs/clinical.md) until the device has its own
  // test-retest study.
  double romRepeatability_deg = analysis::kDefaultRomRepeatability_deg;
  // On a database with accounts, the window locks after this many minutes without a key press or
  // a mouse movement (0: never; docs/security.md).
  int idleLockMinutes = 10;

  static AppSettings load(QSettings& settings);
  void save(QSettings& settings) const;
};

}  // namespace turmell::ui
