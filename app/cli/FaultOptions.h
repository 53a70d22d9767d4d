#pragma once

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QJsonArray>
#include <QString>
#include <QStringList>
#include <optional>

#include "turmell/acquisition/SimulatedDevice.h"
#include "turmell/device/DeviceProfile.h"
#include "turmell/session/SessionAnalysis.h"

// --fault, --fault-sensor and --fault-trial of `simulate`, `demo` and `capture --simulate`: a
// slack or snagged wire
// or a slipping base injected into one trial (acquisition::FaultInjection).
namespace turmell::cli {

struct FaultCliOptions {
  QCommandLineOption fault;
  QCommandLineOption sensor;
  QCommandLineOption trial;
};

// `trials` names what --fault-trial may take, for the help text.
FaultCliOptions makeFaultOptions(const QString& trials);

struct FaultChoice {
  acquisition::InjectedFault kind = acquisition::InjectedFault::None;
  int sensor = 0;  // profile order
  QString trial;   // as given; empty when --fault-trial was not set
};

// Reads the three options. A bad value prints a one-line error naming it and returns
// kExitUsage: an unknown fault, a wire fault without --fault-sensor or with a sensor id the
// profile does not have, --fault-sensor with base_slip, --fault-sensor or --fault-trial without
// --fault, a --fault-trial outside `allowedTrials`.
std::optional<int> readFaultOptions(const QCommandLineParser& parser, const FaultCliOptions& o,
                                    const QString& command, const device::DeviceProfile& profile,
                                    const QStringList& allowedTrials, FaultChoice* out);

// Puts the chosen fault (none: nothing) into the simulator's options, over the movement window
// of its script (--fault-trial, or the script's first movement; a neutral script's middle 60 %).
// A --fault-trial the script of `seconds` does not have prints a one-line error and returns
// kExitUsage.
std::optional<int> injectFault(const FaultChoice& choice, double seconds, const QString& command,
                               acquisition::SimulatorOptions* options);

// A stored trial with a named fault is not accepted silently: prints one warning line on stderr
// naming the trial, the fault, the wire and how many samples the axis fit leaves out; a trial
// the IMUs could not check gets a line saying it is used whole. Nothing for a clean trial.
void warnAboutImuCheck(const QString& command, const session::TrialImuSummary& check,
                       const QString& trialKind);

// The "imu_check" JSON of trials (session::imuCheckToJson's "trials" entries).
QJsonArray imuChecksJson(const std::vector<session::TrialImuSummary>& checks);

}  // namespace turmell::cli
