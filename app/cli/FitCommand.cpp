#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <array>
#include <cmath>

#include "CliCommon.h"
#include "Commands.h"
#include "turmell/analysis/AnatomicalAngles.h"
#include "turmell/analysis/AnatomicalPrior.h"
#include "turmell/analysis/AxisFit.h"
#include "turmell/analysis/PoseGates.h"
#include "turmell/analysis/Poses.h"

namespace turmell::cli {
namespace {

// Limits of one fit (docs/reliability.md): 100 000 samples are over eight minutes at 200 Hz; a
// poses CSV row is about 190 bytes, so 32 MB holds more than that.
constexpr qint64 kMaxFitSamples = 100000;
constexpr qint64 kMaxPosesFileBytes = qint64{32} << 20;

QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }

QJsonObject axisJson(const analysis::AxisEstimate& a) {
  QJsonObject o{{QStringLiteral("direction"), toJson(a.line.direction)},
                {QStringLiteral("point"), toJson(a.line.point_mm)},
                {QStringLiteral("plucker"), toJson(a.plucker.asVector())},
                {QStringLiteral("direction_ci95_deg"), number(a.directionCi95_deg)},
                {QStringLiteral("point_ci95_mm"), number(a.pointCi95_mm)},
                {QStringLiteral("identifiable"), a.identifiable},
                {QStringLiteral("range_deg"), number(a.range_deg)},
                {QStringLiteral("excitation_deg"), number(a.excitation_deg)}};
  if (!a.reason.isEmpty()) o.insert(QStringLiteral("reason"), a.reason);
  if (a.failure != analysis::AxisFailure::None)
    o.insert(QStringLiteral("reason_code"), analysis::axisFailureWord(a.failure));
  return o;
}

QJsonObject gateJson(const analysis::PoseGateReport& g) {
  QJsonArray lines;
  QJsonObject reasons;
  for (const analysis::RejectedPose& r : g.rejected) {
    lines.append(r.sourceLine > 0 ? r.sourceLine : r.index + 1);
    reasons.insert(r.reason, reasons.value(r.reason).toInt() + 1);
  }
  return QJsonObject{{QStringLiteral("excluded"), static_cast<int>(g.rejected.size())},
                     {QStringLiteral("excluded_lines"), lines},
                     {QStringLiteral("reasons"), reasons},
                     {QStringLiteral("platform_sides_mm"),
                      QJsonArray{g.medianSides_mm[0], g.medianSides_mm[1], g.medianSides_mm[2]}}};
}

QString vec(const Eigen::Vector3d& v, int decimals) {
  return QStringLiteral("(%1, %2, %3)")
      .arg(v.x(), 0, 'f', decimals)
      .arg(v.y(), 0, 'f', decimals)
      .arg(v.z(), 0, 'f', decimals);
}

QString ci(double v, const char* unit) {
  return std::isfinite(v) ? QStringLiteral(" ±%1%2").arg(v, 0, 'f', 2).arg(QString::fromUtf8(unit))
                          : QString();
}

// `label` follows every number the anatomical prior affects (" [prior-informed]"), or is empty.
QString axisText(const char* name, const analysis::AxisEstimate& a, const QString& label = {}) {
  QString t =
      QStringLiteral("%1 axis: direction %2%3, sagittal point %4 mm%5%6\n")
          .arg(QString::fromLatin1(name), vec(a.line.direction, 4), ci(a.directionCi95_deg, "°"),
               vec(a.line.point_mm, 2), ci(a.pointCi95_mm, " mm"), label);
  t += a.identifiable
           ? QStringLiteral("  identifiable (range %1°)%2\n").arg(a.range_deg, 0, 'f', 1).arg(label)
           : QStringLiteral("  NOT identifiable: %1%2\n").arg(a.reason, label);
  return t;
}

QJsonObject angleJson(const analysis::AngleValue& v) {
  return QJsonObject{{QStringLiteral("value"), number(v.value_deg)},
                     {QStringLiteral("ci95"), number(v.ci95_deg)}};
}

QJsonObject anatomicalJson(const analysis::AnatomicalAngles& a) {
  return QJsonObject{{QStringLiteral("tc_about_x_deg"), angleJson(a.tcAboutX)},
                     {QStringLiteral("tc_about_z_deg"), angleJson(a.tcAboutZ)},
                     {QStringLiteral("st_about_y_deg"), angleJson(a.stAboutY)},
                     {QStringLiteral("st_about_z_deg"), angleJson(a.stAboutZ)},
                     {QStringLiteral("frame"), analysis::angleFrameName(a.frame)},
                     {QStringLiteral("side"), analysis::ankleSideName(a.side)}};
}

// The four angles with their clinical names and the published means beside them.
QString anatomicalText(const analysis::AnatomicalAngles& a, const QString& label = {}) {
  QString t = QStringLiteral("Anatomical angles (%1 frame, %2 ankle):\n")
                  .arg(analysis::angleFrameName(a.frame), analysis::ankleSideName(a.side));
  const std::array<const analysis::AngleValue*, 4> values{&a.tcAboutX, &a.tcAboutZ, &a.stAboutY,
                                                          &a.stAboutZ};
  const auto table = analysis::publishedAxisAngles();
  const auto priorTable = analysis::anatomicalPriorAngles();
  for (std::size_t k = 0; k < values.size(); ++k) {
    const analysis::PublishedAngle& p = table[k];
    const QString name = QStringLiteral("%1 (%2)").arg(QString::fromUtf8(p.clinicalName),
                                                       QString::fromLatin1(p.key));
    QString published = QStringLiteral("published %1°%2")
                            .arg(p.mean_deg, 0, 'f', 0)
                            .arg(p.spread_deg ? QStringLiteral(" ±%1°").arg(*p.spread_deg)
                                              : QStringLiteral(", mean only"));
    if (!label.isEmpty() && k < priorTable.size()) {
      // A prior-informed result names the prior each angle was pulled towards.
      const analysis::PriorAngle& q = priorTable[k];
      published = std::isfinite(q.sd_deg)
                      ? QStringLiteral("prior %1° ± %2° SD")
                            .arg(q.mean_deg, 0, 'f', 0)
                            .arg(q.sd_deg, 0, 'f', 1)
                      : QStringLiteral("prior %1°, no term (flat)").arg(q.mean_deg, 0, 'f', 0);
    }
    if (!std::isfinite(values[k]->value_deg))
      t += QStringLiteral("  %1 withheld (its axis is not identifiable)%2\n")
               .arg(name, -66)
               .arg(label);
    else
      t += QStringLiteral("  %1 %2°%3  [%4]%5\n")
               .arg(name, -66)
               .arg(values[k]->value_deg, 6, 'f', 1)
               .arg(ci(values[k]->ci95_deg, "°"), published, label);
  }
  return t;
}

QJsonObject romJson(const analysis::RomEstimate& r) {
  return QJsonObject{{QStringLiteral("dorsiflexion_deg"), number(r.dorsiflexion.value_deg)},
                     {QStringLiteral("plantarflexion_deg"), number(r.plantarflexion.value_deg)},
                     {QStringLiteral("inversion_deg"), number(r.inversion.value_deg)},
                     {QStringLiteral("eversion_deg"), number(r.eversion.value_deg)},
                     {QStringLiteral("dorsiflexion_ci95_deg"), number(r.dorsiflexion.ci95_deg)},
                     {QStringLiteral("plantarflexion_ci95_deg"), number(r.plantarflexion.ci95_deg)},
                     {QStringLiteral("inversion_ci95_deg"), number(r.inversion.ci95_deg)},
                     {QStringLiteral("eversion_ci95_deg"), number(r.eversion.ci95_deg)}};
}

// The prior a prior-informed fit used: its weight, and per angle the mean, the SD after the
// spread scale (null: no prior term) and the source.
QJsonObject priorJson(const analysis::PriorReport& p) {
  QJsonObject angles;
  const auto table = analysis::anatomicalPriorAngles();
  for (std::size_t k = 0; k < p.angles.size(); ++k) {
    QJsonObject a{{QStringLiteral("mean_deg"), p.angles[k].mean_deg},
                  {QStringLiteral("sd_deg"), number(p.angles[k].sd_deg)}};
    if (k < table.size()) a.insert(QStringLiteral("source"), QString::fromUtf8(table[k].source));
    angles.insert(p.angles[k].key, a);
  }
  return QJsonObject{
      {QStringLiteral("name"), analysis::fitPriorName(p.prior)},
      {QStringLiteral("side"), p.leftAnkle ? QStringLiteral("left") : QStringLiteral("right")},
      {QStringLiteral("frame"), QStringLiteral("device")},
      {QStringLiteral("spread_scale"), p.spreadScale},
      {QStringLiteral("weight"), p.weight},
      {QStringLiteral("sigma_mm"), p.sigma_mm},
      {QStringLiteral("angles"), angles}};
}

// One line on the prior and its spreads, for the text output.
QString priorText(const analysis::PriorReport& p) {
  QStringList parts;
  for (const analysis::PriorReport::Angle& a : p.angles)
    parts
        << (std::isfinite(a.sd_deg)
                ? QStringLiteral("%1 %2° ± %3°").arg(a.key).arg(a.mean_deg).arg(a.sd_deg, 0, 'f', 1)
                : QStringLiteral("%1 no prior term").arg(a.key));
  return QStringLiteral(
             "PRIOR-INFORMED: MAP fit with the anatomical prior (Isman & Inman 1969, Inman 1976; "
             "%1 ankle, device frame, weight %2): %3. Every number marked [prior-informed] "
             "depends on it; the data-only result follows them.\n")
      .arg(p.leftAnkle ? QStringLiteral("left, mirrored") : QStringLiteral("right"))
      .arg(p.weight, 0, 'g', 3)
      .arg(parts.join(QStringLiteral(", ")));
}

}  // namespace

int runFit(const QStringList& arguments) {
  const QString command = QStringLiteral("fit");
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Estimates the talocrural (TC) and subtalar (ST) axes and the range of motion from labelled "
      "platform poses (paper §2.5.2). Input CSV columns: trial,A_x,A_y,A_z,B_x,B_y,B_z,C_x,C_y,C_z "
      "with trial neutral, flexion or inversion; base frame, mm. Axis points are the "
      "intersections with the sagittal plane y = 0; confidences are 95 %. The anatomical angles "
      "are the anthropometry keys of 'fk --anthropometry' (tc_about_x_deg, tc_about_z_deg, "
      "st_about_y_deg, st_about_z_deg), read in the device (base) frame: fit takes no "
      "registration."));
  const QCommandLineOption poses(QStringLiteral("poses"),
                                 QStringLiteral("CSV file of labelled poses ('-' for stdin)."),
                                 QStringLiteral("FILE"));
  const QCommandLineOption method(QStringLiteral("method"),
                                  QStringLiteral("poe (default) or circles."),
                                  QStringLiteral("METHOD"), QStringLiteral("poe"));
  const QCommandLineOption robust(
      QStringLiteral("robust"),
      QStringLiteral("Down-weight outlier samples (Cauchy loss; the default, kept for scripts)."));
  const QCommandLineOption plain(
      QStringLiteral("plain"),
      QStringLiteral("Plain least squares without the robust loss (exact maximum likelihood for "
                     "Gaussian noise; a few displaced samples can move the axes)."));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
  const QCommandLineOption deviceOption(
      QStringLiteral("device"),
      QStringLiteral("Device profile (JSON) whose platform triangle every pose must have."),
      QStringLiteral("FILE"));
  const QCommandLineOption axes(
      QStringLiteral("axes"),
      QStringLiteral("Axes that must be identifiable for exit code 0: tc,st (default), tc, st."),
      QStringLiteral("LIST"), QStringLiteral("tc,st"));
  const QCommandLineOption side(
      QStringLiteral("side"),
      QStringLiteral("right (default) or left. A left ankle is mirrored (y -> -y) into the "
                     "right-ankle convention before its anatomical angles are computed; the "
                     "directions stay unmirrored."),
      QStringLiteral("SIDE"), QStringLiteral("right"));
  const QCommandLineOption prior(
      QStringLiteral("prior"),
      QStringLiteral("none (default: the data alone) or anatomical: a MAP fit with the population "
                     "prior on the four axis angles (published anatomical means and SDs, "
                     "mirrored for --side left). The output is marked prior-informed and keeps "
                     "the data-only result beside it. PoE only."),
      QStringLiteral("PRIOR"), QStringLiteral("none"));
  const QCommandLineOption priorScale(
      QStringLiteral("prior-spread-scale"),
      QStringLiteral("Multiplies every SD of the anatomical prior (default 1; 2 gives the prior a "
                     "quarter of its weight)."),
      QStringLiteral("X"), QStringLiteral("1"));
  parser.addOptions(
      {poses, method, robust, plain, json, deviceOption, axes, side, prior, priorScale});
  if (auto exit = parseOptionsOrExit(parser, arguments, command)) return *exit;
  if (auto exit = requireOptions(parser, {&poses}, command)) return *exit;
  const auto fitMethod = analysis::parseFitMethod(parser.value(method));
  if (!fitMethod) {
    printError(command,
               QStringLiteral("--method \"%1\" is not poe or circles").arg(parser.value(method)));
    return kExitUsage;
  }

  const auto ankleSide = analysis::parseAnkleSide(parser.value(side));
  if (!ankleSide) {
    printError(command,
               QStringLiteral("--side \"%1\" is not left or right").arg(parser.value(side)));
    return kExitUsage;
  }

  const auto fitPrior = analysis::parseFitPrior(parser.value(prior));
  if (!fitPrior) {
    printError(command,
               QStringLiteral("--prior \"%1\" is not none or anatomical").arg(parser.value(prior)));
    return kExitUsage;
  }
  if (*fitPrior != analysis::FitPrior::None && *fitMethod != analysis::FitMethod::Poe) {
    printError(command, QStringLiteral("--prior anatomical needs --method poe"));
    return kExitUsage;
  }
  bool scaleOk = false;
  const double spreadScale = parser.value(priorScale).toDouble(&scaleOk);
  if (!scaleOk || !(spreadScale > 0.0) || !std::isfinite(spreadScale)) {
    printError(command, QStringLiteral("--prior-spread-scale \"%1\" is not a positive number")
                            .arg(parser.value(priorScale)));
    return kExitUsage;
  }

  const QStringList wanted = parser.value(axes).split(QLatin1Char(','), Qt::SkipEmptyParts);
  for (const QString& a : wanted) {
    if (a != QLatin1String("tc") && a != QLatin1String("st")) {
      printError(command,
                 QStringLiteral("--axes \"%1\" is not tc,st, tc or st").arg(parser.value(axes)));
      return kExitUsage;
    }
  }
  analysis::PoseGateOptions gateOptions;
  if (parser.isSet(deviceOption)) {
    device::DeviceProfile profile;
    if (auto exit = deviceProfileOption(parser, deviceOption, command, &profile)) return *exit;
    gateOptions.platform = profile.platform_platform;
  }

  // Bounded work: a file beyond the limits is refused before it is read (docs/reliability.md).
  const auto tooLarge = [&](const QString& what) {
    printError(command, QStringLiteral("%1 is larger than %2 MB, the limit of a poses file (about "
                                       "%3 samples): split the trials")
                            .arg(what)
                            .arg(kMaxPosesFileBytes >> 20)
                            .arg(kMaxFitSamples));
    return kExitDataError;
  };
  std::variant<std::vector<analysis::LabelledPose>, QString> loaded;
  if (parser.value(poses) == QLatin1String("-")) {
    QFile in;
    if (!in.open(stdin, QIODevice::ReadOnly)) {
      printError(command, QStringLiteral("cannot read standard input"));
      return kExitDataError;
    }
    const QByteArray bytes = in.read(kMaxPosesFileBytes + 1);
    if (bytes.size() > kMaxPosesFileBytes) return tooLarge(QStringLiteral("standard input"));
    loaded = analysis::parsePosesCsv(bytes);
    if (auto* m = std::get_if<QString>(&loaded)) *m = QStringLiteral("stdin: ") + *m;
  } else {
    if (QFileInfo(parser.value(poses)).size() > kMaxPosesFileBytes)
      return tooLarge(parser.value(poses));
    loaded = analysis::loadPosesCsv(parser.value(poses));
  }
  if (auto* message = std::get_if<QString>(&loaded)) {
    printError(command, *message);
    return kExitDataError;
  }
  const auto& input = std::get<std::vector<analysis::LabelledPose>>(loaded);
  if (static_cast<qint64>(input.size()) > kMaxFitSamples) {
    printError(command, QStringLiteral("%1 samples exceed the limit of %2 for one fit")
                            .arg(input.size())
                            .arg(kMaxFitSamples));
    return kExitDataError;
  }

  // The plausibility gates: a file in the wrong unit, of non-rigid or implausibly rotated
  // platforms, or with swapped trial labels is refused; single implausible samples are excluded.
  const analysis::PoseGateReport gate = analysis::gatePoses(input, gateOptions);
  if (!gate.ok()) {
    printError(command, QStringLiteral("%1 (%2)").arg(gate.message, gate.reason));
    return kExitDataError;
  }
  const auto& samples = gate.accepted;

  analysis::FitOptions options;
  options.method = *fitMethod;
  if (parser.isSet(robust) && parser.isSet(plain)) {
    printError(command, QStringLiteral("--robust and --plain exclude each other"));
    return kExitUsage;
  }
  options.robustLoss = !parser.isSet(plain);
  options.prior = *fitPrior;
  options.priorLeftAnkle = *ankleSide == analysis::AnkleSide::Left;
  options.priorSpreadScale = spreadScale;
  const analysis::FitResult r = analysis::fitAnkleAxes(samples, options);
  if (!r.ok()) {
    printError(command, r.message);
    return kExitDataError;
  }

  // Exit code 1 when an axis the caller asked for is not identifiable; the output says why.
  QString notIdentifiable;
  for (const QString& a : wanted) {
    const analysis::AxisEstimate& e = a == QLatin1String("tc") ? r.tc : r.st;
    if (!e.identifiable && notIdentifiable.isEmpty())
      notIdentifiable =
          QStringLiteral("the %1 axis is not identifiable: %2")
              .arg(a.toUpper(), e.reason.isEmpty() ? QStringLiteral("no reason given") : e.reason);
  }
  const int exitCode = notIdentifiable.isEmpty() ? kExitOk : kExitDataError;
  auto finish = [&] {
    if (!notIdentifiable.isEmpty()) printError(command, notIdentifiable);
    return exitCode;
  };

  analysis::AnatomicalOptions anatomicalOptions;
  anatomicalOptions.side = *ankleSide;
  const analysis::AnatomicalAngles anatomical = analysis::anatomicalAngles(r, anatomicalOptions);

  // Samples the robust loss down-weights, by their line in the input (sample number on stdin).
  const analysis::FitDiagnostics& d = r.diagnostics;
  QJsonArray downweighted;
  QStringList downweightedText;
  for (int i : d.downweighted) {
    const analysis::LabelledPose& p = samples[static_cast<std::size_t>(i)];
    const int line = p.sourceLine > 0 ? p.sourceLine : i + 1;
    downweighted.append(line);
    downweightedText.append(QString::number(line));
  }

  if (parser.isSet(json)) {
    QJsonObject out{{QStringLiteral("tc"), axisJson(r.tc)},
                    {QStringLiteral("st"), axisJson(r.st)},
                    {QStringLiteral("rom"), romJson(r.rom)},
                    {QStringLiteral("anatomical"), anatomicalJson(anatomical)},
                    {QStringLiteral("rms_mm"), r.rms_mm},
                    {QStringLiteral("method"), analysis::fitMethodName(r.method)},
                    {QStringLiteral("samples"), static_cast<int>(samples.size())},
                    {QStringLiteral("gates"), gateJson(gate)},
                    {QStringLiteral("converged"), r.solver.converged},
                    {QStringLiteral("robust_loss"), d.robustScale_mm > 0.0},
                    {QStringLiteral("robust_scale_mm"), number(d.robustScale_mm)},
                    {QStringLiteral("downweighted_count"), static_cast<int>(downweighted.size())},
                    {QStringLiteral("downweighted_lines"), downweighted},
                    {QStringLiteral("residual_flagged"), d.residualFlagged},
                    {QStringLiteral("residual_warning"), d.residualWarning},
                    {QStringLiteral("axis_separation_deg"), d.axisSeparation_deg},
                    {QStringLiteral("angle_correlation"), d.angleCorrelation},
                    {QStringLiteral("serial_correlation"), d.serialCorrelation},
                    {QStringLiteral("two_explanations"), d.ambiguous},
                    {QStringLiteral("prior_informed"), r.priorInformed}};
    // A slipped base's translation, fitted per offset group of the input (Poses.h).
    if (!r.offsets_mm.empty()) {
      QJsonArray offsets;
      for (const auto& [group, offset] : r.offsets_mm)
        offsets.append(QJsonObject{
            {QStringLiteral("group"), group},
            {QStringLiteral("offset_mm"), QJsonArray{offset.x(), offset.y(), offset.z()}}});
      out.insert(QStringLiteral("offsets"), offsets);
    }
    if (r.priorInformed && r.dataOnly) {
      // The prior never replaces the data-only result silently: its axes, verdicts, ROM and
      // angles stay beside the prior-informed ones.
      const analysis::FitResult& dataOnly = *r.dataOnly;
      out.insert(QStringLiteral("prior"), priorJson(r.prior));
      out.insert(
          QStringLiteral("data_only"),
          QJsonObject{
              {QStringLiteral("tc"), axisJson(dataOnly.tc)},
              {QStringLiteral("st"), axisJson(dataOnly.st)},
              {QStringLiteral("rom"), romJson(dataOnly.rom)},
              {QStringLiteral("anatomical"),
               anatomicalJson(analysis::anatomicalAngles(dataOnly, anatomicalOptions))},
              {QStringLiteral("rms_mm"), dataOnly.rms_mm},
              {QStringLiteral("axis_separation_deg"), dataOnly.diagnostics.axisSeparation_deg},
              {QStringLiteral("two_explanations"), dataOnly.diagnostics.ambiguous}});
    }
    printOut(QJsonDocument(out).toJson(QJsonDocument::Indented));
    return finish();
  }

  QString text = QStringLiteral("%1 fit of %2 samples (base frame, mm), RMS %3 mm\n")
                     .arg(analysis::fitMethodName(r.method))
                     .arg(samples.size())
                     .arg(r.rms_mm, 0, 'f', 3);
  if (!gate.rejected.empty()) {
    QStringList lines;
    for (const analysis::RejectedPose& p : gate.rejected)
      lines << QStringLiteral("%1 (%2)")
                   .arg(p.sourceLine > 0 ? p.sourceLine : p.index + 1)
                   .arg(p.reason);
    text += QStringLiteral("excluded %1 implausible samples, lines %2\n")
                .arg(gate.rejected.size())
                .arg(lines.join(QStringLiteral(", ")));
  }
  text += d.robustScale_mm > 0.0
              ? QStringLiteral("Robust loss (Cauchy, scale %1 mm): %2 samples down-weighted%3\n")
                    .arg(d.robustScale_mm, 0, 'f', 2)
                    .arg(static_cast<int>(d.downweighted.size()))
                    .arg(downweightedText.isEmpty()
                             ? QString()
                             : QStringLiteral(" (lines %1)").arg(downweightedText.join(", ")))
              : QStringLiteral("Plain least squares (no robust loss)\n");
  if (d.residualFlagged) text += QStringLiteral("WARNING: %1\n").arg(d.residualWarning);
  const QString label = r.priorInformed ? QStringLiteral(" [prior-informed]") : QString();
  if (r.priorInformed) text += priorText(r.prior);
  text += axisText("TC", r.tc, label);
  text += axisText("ST", r.st, label);
  text += anatomicalText(anatomical, label);
  auto romLine = [&label](const char* name, const analysis::RomValue& v) {
    if (!std::isfinite(v.value_deg))
      return QStringLiteral("  %1 withheld (its axis is not identifiable)%2\n")
          .arg(QString::fromLatin1(name), -15)
          .arg(label);
    return QStringLiteral("  %1 %2°%3%4\n")
        .arg(QString::fromLatin1(name), -15)
        .arg(v.value_deg, 0, 'f', 1)
        .arg(ci(v.ci95_deg, "°"), label);
  };
  auto romText = [&](const analysis::RomEstimate& rom) {
    return romLine("dorsiflexion", rom.dorsiflexion) +
           romLine("plantarflexion", rom.plantarflexion) + romLine("inversion", rom.inversion) +
           romLine("eversion", rom.eversion);
  };
  text += QStringLiteral("Range of motion:%1\n").arg(label);
  text += romText(r.rom);
  if (r.priorInformed && r.dataOnly) {
    const analysis::FitResult& dataOnly = *r.dataOnly;
    text +=
        QStringLiteral("Data-only result (no prior), RMS %1 mm:\n").arg(dataOnly.rms_mm, 0, 'f', 3);
    text += axisText("TC", dataOnly.tc);
    text += axisText("ST", dataOnly.st);
    text += anatomicalText(analysis::anatomicalAngles(dataOnly, anatomicalOptions));
    auto plain = [&](const char* name, const analysis::RomValue& v) {
      if (!std::isfinite(v.value_deg))
        return QStringLiteral("  %1 withheld (its axis is not identifiable)\n")
            .arg(QString::fromLatin1(name), -15);
      return QStringLiteral("  %1 %2°%3\n")
          .arg(QString::fromLatin1(name), -15)
          .arg(v.value_deg, 0, 'f', 1)
          .arg(ci(v.ci95_deg, "°"));
    };
    text += QStringLiteral("Range of motion (data only):\n") +
            plain("dorsiflexion", dataOnly.rom.dorsiflexion) +
            plain("plantarflexion", dataOnly.rom.plantarflexion) +
            plain("inversion", dataOnly.rom.inversion) + plain("eversion", dataOnly.rom.eversion);
  }
  printOut(text);
  return finish();
}

}  // namespace turmell::cli
