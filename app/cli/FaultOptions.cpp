#include "FaultOptions.h"

#include "CliCommon.h"

namespace turmell::cli {

FaultCliOptions makeFaultOptions(const QString& trials) {
  return FaultCliOptions{
      QCommandLineOption(QStringLiteral("fault"),
                         QStringLiteral("Inject a fault: slack (a wire reads short by a growing "
                                        "amount), snag (a wire reads long for a while) or "
                                        "base_slip (the base slips on the shank)."),
                         QStringLiteral("KIND")),
      QCommandLineOption(QStringLiteral("fault-sensor"),
                         QStringLiteral("The wire of a slack or snag fault: its profile id "
                                        "(l1M1, l2M1, l3M1, l1M2, l2M2, l1M3, l2M3)."),
                         QStringLiteral("ID")),
      QCommandLineOption(QStringLiteral("fault-trial"),
                         QStringLiteral("Where the fault happens: %1.").arg(trials),
                         QStringLiteral("KIND")),
  };
}

std::optional<int> readFaultOptions(const QCommandLineParser& parser, const FaultCliOptions& o,
                                    const QString& command, const device::DeviceProfile& profile,
                                    const QStringList& allowedTrials, FaultChoice* out) {
  *out = FaultChoice{};
  if (!parser.isSet(o.fault)) {
    if (parser.isSet(o.sensor) || parser.isSet(o.trial)) {
      printError(command, QStringLiteral("--fault-sensor and --fault-trial need --fault"));
      return kExitUsage;
    }
    return std::nullopt;
  }
  const auto kind = acquisition::injectedFaultFromName(parser.value(o.fault));
  if (!kind || *kind == acquisition::InjectedFault::None) {
    printError(command, QStringLiteral("--fault \"%1\" is not one of slack, snag, base_slip")
                            .arg(parser.value(o.fault)));
    return kExitUsage;
  }
  out->kind = *kind;
  const bool wire = *kind != acquisition::InjectedFault::BaseSlip;
  if (wire && !parser.isSet(o.sensor)) {
    printError(
        command,
        QStringLiteral("--fault %1 needs --fault-sensor ID (the wire)").arg(parser.value(o.fault)));
    return kExitUsage;
  }
  if (!wire && parser.isSet(o.sensor)) {
    printError(command, QStringLiteral("--fault-sensor applies to slack and snag, not base_slip"));
    return kExitUsage;
  }
  if (wire) {
    const auto index = profile.sensorIndex(parser.value(o.sensor));
    if (!index) {
      QStringList ids;
      for (const device::Sensor& s : profile.sensors) ids << s.id;
      printError(command, QStringLiteral("--fault-sensor \"%1\" is not a sensor of the device (%2)")
                              .arg(parser.value(o.sensor), ids.join(QStringLiteral(", "))));
      return kExitUsage;
    }
    out->sensor = *index;
  }
  if (parser.isSet(o.trial)) {
    out->trial = parser.value(o.trial);
    if (!allowedTrials.contains(out->trial)) {
      printError(command, QStringLiteral("--fault-trial \"%1\" is not one of %2")
                              .arg(out->trial, allowedTrials.join(QStringLiteral(", "))));
      return kExitUsage;
    }
  }
  return std::nullopt;
}

std::optional<int> injectFault(const FaultChoice& choice, double seconds, const QString& command,
                               acquisition::SimulatorOptions* options) {
  if (choice.kind == acquisition::InjectedFault::None) return std::nullopt;
  const auto window = acquisition::faultWindow(
      acquisition::MovementScript::make(options->trial, seconds, options->script), choice.trial);
  if (!window) {
    printError(
        command,
        QStringLiteral("--fault-trial \"%1\": the %2 recording of %3 s has no such movement")
            .arg(choice.trial, QString::fromLatin1(acquisition::trialKindName(options->trial)))
            .arg(seconds));
    return kExitUsage;
  }
  acquisition::FaultInjection& f = options->faults.injected;
  f.kind = choice.kind;
  f.sensor = choice.sensor;
  f.start_s = window->first;
  f.end_s = window->second;
  return std::nullopt;
}

void warnAboutImuCheck(const QString& command, const session::TrialImuSummary& check,
                       const QString& trialKind) {
  if (check.checked && check.faults.empty()) return;
  printError(command, QStringLiteral("warning: trial %1 (%2): %3")
                          .arg(check.trialId)
                          .arg(trialKind, session::describeImuCheck(check)));
}

QJsonArray imuChecksJson(const std::vector<session::TrialImuSummary>& checks) {
  return session::imuCheckToJson(checks).value(QLatin1String("trials")).toArray();
}

}  // namespace turmell::cli
