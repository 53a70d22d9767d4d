#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>

#include "CliCommon.h"
#include "Commands.h"
#include "FaultOptions.h"
#include "turmell/acquisition/SimulatedDevice.h"
#include "turmell/io/SafeFile.h"

namespace turmell::cli {
namespace {

QJsonObject lineJson(const geometry::Line& l) {
  return QJsonObject{{QStringLiteral("point_mm"), toJson(l.point_mm)},
                     {QStringLiteral("direction"), toJson(l.direction)}};
}

// The injected fault (none: kind "none" only); the wire by its profile id.
QJsonObject faultJson(const acquisition::SimulatorOptions& o) {
  const acquisition::FaultInjection& f = o.faults.injected;
  QJsonObject j{
      {QStringLiteral("kind"), QString::fromLatin1(acquisition::injectedFaultName(f.kind))}};
  if (f.kind == acquisition::InjectedFault::None) return j;
  j.insert(QStringLiteral("start_s"), f.start_s);
  j.insert(QStringLiteral("end_s"), f.end_s);
  if (f.kind == acquisition::InjectedFault::BaseSlip) {
    j.insert(QStringLiteral("rotation_deg"), f.slipRotation_deg);
    j.insert(QStringLiteral("axis_base"), toJson(Eigen::Vector3d(f.slipAxis_base.normalized())));
    j.insert(QStringLiteral("shift_base_mm"), toJson(f.slipShift_base));
  } else {
    j.insert(QStringLiteral("sensor"), o.profile.sensors[static_cast<std::size_t>(f.sensor)].id);
    j.insert(QStringLiteral("offset_mm"),
             f.kind == acquisition::InjectedFault::Slack ? -f.slack_mm : f.snag_mm);
  }
  return j;
}

QJsonObject truthJson(const acquisition::SimulatedRecording& r,
                      const acquisition::SimulatorOptions& o, double seconds) {
  const acquisition::SimulatedDevice geometry(o);
  QJsonArray movements;
  for (const auto& m : r.movements) {
    movements.append(QJsonObject{
        {QStringLiteral("label"), m.label},
        {QStringLiteral("start_s"), m.start_s},
        {QStringLiteral("end_s"), m.end_s},
        {QStringLiteral("peak_theta1_deg"), m.peak.theta1_deg},
        {QStringLiteral("peak_theta2_deg"), m.peak.theta2_deg},
    });
  }
  QJsonArray samples;
  for (const auto& t : r.truth) {
    samples.append(QJsonArray{t.time_s, t.bootId, t.sequence, static_cast<double>(t.deviceTime_us),
                              t.angles.theta1_deg, t.angles.theta2_deg, t.sent, t.faulty});
  }
  return QJsonObject{
      {QStringLiteral("format"), QStringLiteral("turmell-simulation-truth")},
      {QStringLiteral("version"), 2},
      {QStringLiteral("trial"), QString::fromLatin1(acquisition::trialKindName(o.trial))},
      {QStringLiteral("seconds"), seconds},
      {QStringLiteral("rate_hz"), o.rate_hz},
      {QStringLiteral("seed"), static_cast<double>(o.seed)},
      {QStringLiteral("noise_mm"), o.wireNoise_mm},
      {QStringLiteral("frame"), QStringLiteral("base")},
      {QStringLiteral("tc_axis"), lineJson(geometry.tcAxis_base())},
      {QStringLiteral("st_axis_neutral"), lineJson(geometry.stAxis_base(0.0))},
      {QStringLiteral("movements"), movements},
      {QStringLiteral("sample_columns"),
       QJsonArray{QStringLiteral("time_s"), QStringLiteral("boot_id"), QStringLiteral("sequence"),
                  QStringLiteral("device_time_us"), QStringLiteral("theta1_deg"),
                  QStringLiteral("theta2_deg"), QStringLiteral("sent"), QStringLiteral("faulty")}},
      {QStringLiteral("fault"), faultJson(o)},
      {QStringLiteral("samples"), samples},
  };
}

bool writeFile(const QString& command, const QString& path, const QByteArray& bytes) {
  if (auto error = io::writeFileAtomically(path, bytes)) {
    printError(command, *error);
    return false;
  }
  return true;
}

}  // namespace

int runSimulate(const QStringList& arguments) {
  const QString command = QStringLiteral("simulate");
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Writes the exact byte stream the Turmell-Meter firmware would send for a scripted ankle "
      "movement of the simulated device (the prototype's profile, the ankle model's TC axis "
      "through (0, 0, -50) mm of the base frame). The device powers on, the host starts "
      "streaming at once."));
  const QCommandLineOption trial(QStringLiteral("trial"),
                                 QStringLiteral("neutral, flexion, inversion, coupled or session."),
                                 QStringLiteral("KIND"));
  const QCommandLineOption seconds(QStringLiteral("seconds"),
                                   QStringLiteral("Length of the recording in seconds."),
                                   QStringLiteral("N"));
  const QCommandLineOption rate(QStringLiteral("rate"),
                                QStringLiteral("Sample rate in Hz (default 200)."),
                                QStringLiteral("HZ"));
  const QCommandLineOption seed(QStringLiteral("seed"),
                                QStringLiteral("Seed of the noise (default 1)."),
                                QStringLiteral("K"));
  const QCommandLineOption noise(QStringLiteral("noise-mm"),
                                 QStringLiteral("Wire-length noise, standard deviation in mm "
                                                "(default 0.2)."),
                                 QStringLiteral("S"));
  const QCommandLineOption drop(QStringLiteral("drop"),
                                QStringLiteral("Probability that a frame is lost (default 0)."),
                                QStringLiteral("P"));
  const QCommandLineOption corrupt(
      QStringLiteral("corrupt"),
      QStringLiteral("Probability that a frame has a changed byte (default 0)."),
      QStringLiteral("P"));
  const QCommandLineOption disconnect(
      QStringLiteral("disconnect-at"),
      QStringLiteral("Drop the link for one second at this time (s); the device then reboots."),
      QStringLiteral("S"));
  const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("Output byte stream file."),
                               QStringLiteral("FILE"));
  const QCommandLineOption truth(QStringLiteral("truth"),
                                 QStringLiteral("Write the movement windows and true angles as "
                                                "JSON to this file."),
                                 QStringLiteral("FILE"));
  const FaultCliOptions fault = makeFaultOptions(QStringLiteral(
      "the movement of the script (flexion, inversion or coupled; default the first) or, for a "
      "neutral trial, neutral (the middle 60 % of it)"));
  parser.addOptions({trial, seconds, rate, seed, noise, drop, corrupt, disconnect, out, truth,
                     fault.fault, fault.sensor, fault.trial});
  if (auto exit = parseOptionsOrExit(parser, arguments, command)) return *exit;
  if (auto exit = requireOptions(parser, {&trial, &seconds, &out}, command)) return *exit;

  acquisition::SimulatorOptions o;
  const auto kind = acquisition::trialKindFromName(parser.value(trial));
  if (!kind) {
    printError(command,
               QStringLiteral("--trial \"%1\" is not one of neutral, flexion, inversion, coupled, "
                              "session")
                   .arg(parser.value(trial)));
    return kExitUsage;
  }
  o.trial = *kind;

  // A number option within [lo, hi]; false after printing the error.
  auto number = [&](const QCommandLineOption& option, double lo, double hi, double* value) {
    if (!parser.isSet(option)) return true;
    const auto v = parseNumber(parser.value(option));
    if (!v || *v < lo || *v > hi) {
      printError(command, QStringLiteral("--%1 \"%2\" must be a number in [%3, %4]")
                              .arg(option.names().first(), parser.value(option))
                              .arg(lo)
                              .arg(hi));
      return false;
    }
    *value = *v;
    return true;
  };
  double secondsValue = 0.0, rateValue = protocol::kDefaultRate_hz, seedValue = 1.0;
  double noiseValue = o.wireNoise_mm, dropValue = 0.0, corruptValue = 0.0, disconnectValue = -1.0;
  if (!number(seconds, 0.0, 24 * 3600.0, &secondsValue) ||
      !number(rate, protocol::kMinRate_hz, protocol::kMaxRate_hz, &rateValue) ||
      !number(seed, 0.0, 9007199254740991.0, &seedValue) ||
      !number(noise, 0.0, 100.0, &noiseValue) || !number(drop, 0.0, 1.0, &dropValue) ||
      !number(corrupt, 0.0, 1.0, &corruptValue) ||
      !number(disconnect, 0.0, 24 * 3600.0, &disconnectValue)) {
    return kExitUsage;
  }
  if (rateValue != std::floor(rateValue) || seedValue != std::floor(seedValue)) {
    printError(command, QStringLiteral("--rate and --seed take whole numbers"));
    return kExitUsage;
  }
  o.rate_hz = static_cast<std::uint16_t>(rateValue);
  o.seed = static_cast<std::uint64_t>(seedValue);
  o.wireNoise_mm = noiseValue;
  o.faults.dropProbability = dropValue;
  o.faults.corruptProbability = corruptValue;
  FaultChoice faultChoice;
  if (auto exit = readFaultOptions(parser, fault, command, o.profile,
                                   {QStringLiteral("neutral"), QStringLiteral("flexion"),
                                    QStringLiteral("inversion"), QStringLiteral("coupled")},
                                   &faultChoice))
    return *exit;
  if (auto exit = injectFault(faultChoice, secondsValue, command, &o)) return *exit;

  std::optional<double> disconnectAt;
  if (parser.isSet(disconnect)) disconnectAt = disconnectValue;
  const acquisition::SimulatedRecording r =
      acquisition::simulateRecording(o, secondsValue, disconnectAt);
  // Both outputs are checked before either is written; a failed --truth takes a new --out with it.
  for (const QCommandLineOption* file : {&out, &truth}) {
    if (!parser.isSet(*file)) continue;
    if (auto refused = io::checkOutputPath(parser.value(*file))) {
      printError(command, *refused);
      return kExitDataError;
    }
  }
  const bool outExisted = QFile::exists(parser.value(out));
  if (!writeFile(command, parser.value(out),
                 QByteArray(reinterpret_cast<const char*>(r.bytes.data()),
                            static_cast<qsizetype>(r.bytes.size())))) {
    return kExitDataError;
  }
  if (parser.isSet(truth)) {
    o.scriptSeconds = secondsValue;
    const QByteArray json =
        QJsonDocument(truthJson(r, o, secondsValue)).toJson(QJsonDocument::Compact);
    if (!writeFile(command, parser.value(truth), json)) {
      if (!outExisted) QFile::remove(parser.value(out));
      return kExitDataError;
    }
  }
  printOut(QStringLiteral("%1: %2 bytes, %3 samples, %4 movements\n")
               .arg(parser.value(out))
               .arg(r.bytes.size())
               .arg(r.truth.size())
               .arg(r.movements.size()));
  return kExitOk;
}

}  // namespace turmell::cli
