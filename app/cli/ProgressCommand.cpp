#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLoggingCategory>
#include <cmath>

#include "CliCommon.h"
#include "Commands.h"
#include "SignIn.h"
#include "turmell/session/PatientProgress.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Database.h"

namespace turmell::cli {
namespace {

using analysis::ClinicalQuantity;
using analysis::ClinicalValue;

QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }

QJsonObject valueJson(const ClinicalValue& v) {
  return {{QStringLiteral("value"), number(v.value_deg)},
          {QStringLiteral("ci95"), number(v.ci95_deg)}};
}

QString key(ClinicalQuantity q) { return analysis::clinicalQuantityKey(q); }

QString isoDate(const QDateTime& t) { return t.toUTC().toString(Qt::ISODateWithMs); }

QJsonObject progressJson(const session::PatientProgress& p) {
  QJsonArray visits;
  for (const session::ProgressVisit& v : p.visits) {
    QJsonObject rom, anatomical;
    for (const ClinicalQuantity q : analysis::kClinicalQuantities)
      (analysis::isRangeOfMotion(q) ? rom : anatomical)[key(q)] = valueJson(v.clinical[q]);
    anatomical[QStringLiteral("frame")] = analysis::angleFrameName(v.clinical.frame);
    anatomical[QStringLiteral("side")] = analysis::ankleSideName(v.clinical.side);
    visits.append(QJsonObject{{QStringLiteral("session"), v.sessionId},
                              {QStringLiteral("date"), isoDate(v.date)},
                              {QStringLiteral("rom"), rom},
                              {QStringLiteral("anatomical"), anatomical}});
  }
  QJsonArray changes;
  for (const analysis::VisitChange& c : p.changes)
    changes.append(QJsonObject{
        {QStringLiteral("from_session"), p.visits[static_cast<std::size_t>(c.from)].sessionId},
        {QStringLiteral("to_session"), p.visits[static_cast<std::size_t>(c.to)].sessionId},
        {QStringLiteral("quantity"), key(c.quantity)},
        {QStringLiteral("delta"), number(c.delta_deg)},
        {QStringLiteral("ci95"), number(c.ci95_deg)},
        {QStringLiteral("beyond_error"), c.beyondError ? QJsonValue(*c.beyondError) : QJsonValue()},
    });
  QJsonArray symmetry;
  for (const session::SymmetryVisit& s : p.symmetry) {
    QJsonArray rows;
    for (const analysis::SymmetryRow& r : s.rows)
      rows.append(QJsonObject{
          {QStringLiteral("quantity"), key(r.quantity)},
          {QStringLiteral("left"), valueJson(r.left)},
          {QStringLiteral("right"), valueJson(r.right)},
          {QStringLiteral("difference"), valueJson(r.difference)},
          {QStringLiteral("lsi"),
           std::isfinite(r.lsi_percent)
               ? QJsonValue(QJsonObject{{QStringLiteral("value"), r.lsi_percent},
                                        {QStringLiteral("ci95"), number(r.lsiCi95_percent)}})
               : QJsonValue()},
          {QStringLiteral("below_threshold"),
           r.belowThreshold ? QJsonValue(*r.belowThreshold) : QJsonValue()},
      });
    symmetry.append(QJsonObject{{QStringLiteral("date"), s.date.toString(Qt::ISODate)},
                                {QStringLiteral("left_session"), s.leftSessionId},
                                {QStringLiteral("right_session"), s.rightSessionId},
                                {QStringLiteral("quantities"), rows}});
  }
  const QJsonValue involved = p.patient.involvedSide
                                  ? QJsonValue(storage::toString(*p.patient.involvedSide))
                                  : QJsonValue();
  return {
      {QStringLiteral("patient"), QJsonObject{{QStringLiteral("id"), p.patient.id},
                                              {QStringLiteral("identifier"), p.patient.identifier},
                                              {QStringLiteral("involved_side"), involved}}},
      {QStringLiteral("side"), storage::toString(p.side)},
      {QStringLiteral("visits"), visits},
      {QStringLiteral("changes"), changes},
      {QStringLiteral("symmetry"), symmetry}};
}

// "12.3 ± 0.4", "12.3 ± —" or "—", degrees.
QString cell(const ClinicalValue& v) {
  if (!v.known()) return QStringLiteral("—");
  return QStringLiteral("%1 ± %2")
      .arg(v.value_deg, 0, 'f', 1)
      .arg(v.hasInterval() ? QString::number(v.ci95_deg, 'f', 1) : QStringLiteral("—"));
}

QString padded(const QString& s, int width) { return s.leftJustified(width); }

QString progressText(const session::PatientProgress& p, const analysis::Repeatability& rep) {
  QString t = QStringLiteral("Patient %1 (%2), %3 ankle%4: %5 visit(s)\n")
                  .arg(p.patient.identifier, p.patient.name, storage::toString(p.side))
                  .arg(p.patient.involvedSide
                           ? (*p.patient.involvedSide == p.side ? QStringLiteral(", involved")
                                                                : QStringLiteral(", uninvolved"))
                           : QString())
                  .arg(p.visits.size());
  t += QStringLiteral(
      "Degrees, value ± 95 % half-width (— not known). Axis angles in the device frame, left "
      "ankles mirrored.\n");
  QString header = padded(QStringLiteral("date"), 12) + padded(QStringLiteral("session"), 9);
  for (const ClinicalQuantity q : analysis::kClinicalQuantities)
    header += padded(key(q).chopped(4), 16);
  t += header.trimmed() + QLatin1Char('\n');
  for (const session::ProgressVisit& v : p.visits) {
    QString line = padded(v.date.toUTC().date().toString(Qt::ISODate), 12) +
                   padded(QString::number(v.sessionId), 9);
    for (const ClinicalQuantity q : analysis::kClinicalQuantities)
      line += padded(cell(v.clinical[q]), 16);
    t += line.trimmed() + QLatin1Char('\n');
  }
  if (!p.changes.empty()) {
    t += QStringLiteral(
             "\nChanges (Δ ± 95 % interval with the between-visit repeatability: ROM σ %1°%2; "
             "* beyond measurement error)\n")
             .arg(rep.rom_deg, 0, 'f', 1)
             .arg(std::isfinite(rep.angle_deg)
                      ? QStringLiteral(", axis angles σ %1°").arg(rep.angle_deg, 0, 'f', 1)
                      : QStringLiteral(", axis angles none: not flagged"));
    for (const analysis::VisitChange& c : p.changes) {
      const session::ProgressVisit& a = p.visits[static_cast<std::size_t>(c.from)];
      const session::ProgressVisit& b = p.visits[static_cast<std::size_t>(c.to)];
      t += QStringLiteral("  %1 → %2  %3 %4 ± %5%6\n")
               .arg(a.date.toUTC().date().toString(Qt::ISODate),
                    b.date.toUTC().date().toString(Qt::ISODate), padded(key(c.quantity), 19))
               .arg(c.delta_deg, 6, 'f', 1)
               .arg(std::isfinite(c.ci95_deg) ? QString::number(c.ci95_deg, 'f', 1)
                                              : QStringLiteral("—"))
               .arg(c.beyondError && *c.beyondError ? QStringLiteral("  *") : QString());
    }
    t += QStringLiteral(
        "  The repeatability is borrowed from goniometry (docs/clinical.md): the Turmell-Meter "
        "has no test-retest study yet.\n");
  }
  if (!p.symmetry.empty()) {
    t += QStringLiteral(
             "\nLeft against right (difference left − right; LSI involved / uninvolved, "
             "! below %1 %)\n")
             .arg(analysis::kLsiThreshold_percent, 0, 'f', 0);
    for (const session::SymmetryVisit& s : p.symmetry) {
      t += QStringLiteral("  %1 (sessions %2 left, %3 right)\n")
               .arg(s.date.toString(Qt::ISODate))
               .arg(s.leftSessionId)
               .arg(s.rightSessionId);
      for (const analysis::SymmetryRow& r : s.rows) {
        QString line = QStringLiteral("    %1 left %2  right %3  difference %4")
                           .arg(padded(key(r.quantity), 19), padded(cell(r.left), 12),
                                padded(cell(r.right), 12), cell(r.difference));
        if (std::isfinite(r.lsi_percent))
          line +=
              QStringLiteral("  LSI %1 %%2")
                  .arg(r.lsi_percent, 0, 'f', 0)
                  .arg(r.belowThreshold && *r.belowThreshold ? QStringLiteral(" !") : QString());
        t += line + QLatin1Char('\n');
      }
    }
  }
  return t;
}

std::optional<int> degreesOption(const QCommandLineParser& parser, const QCommandLineOption& o,
                                 const QString& command, double* value) {
  if (!parser.isSet(o)) return std::nullopt;
  const auto v = parseNumber(parser.value(o));
  if (!v || *v < 0.0 || *v > 45.0) {
    printError(command, QStringLiteral("--%1 \"%2\" is not a number of degrees from 0 to 45")
                            .arg(o.names().constFirst(), parser.value(o)));
    return kExitUsage;
  }
  *value = *v;
  return std::nullopt;
}

}  // namespace

int runProgress(const QStringList& arguments) {
  QLoggingCategory::setFilterRules(
      QStringLiteral("turmell.storage.info=false\nturmell.storage.warning=false"));
  const QString command = QStringLiteral("progress");
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "One patient's stored results of one ankle over visits: ROM and axis angles (device frame, "
      "left ankles mirrored) with 95 % intervals, the change since the previous and the first "
      "visit flagged when it is beyond measurement error, and left against right (difference "
      "and limb symmetry index) on the days both were measured. See docs/clinical.md."));
  const QCommandLineOption database(QStringLiteral("database"),
                                    QStringLiteral("SQLite file or postgresql:... settings."),
                                    QStringLiteral("DB"));
  const QCommandLineOption patient(
      QStringLiteral("patient"),
      QStringLiteral("The patient: the clinic's identifier, or the record id."),
      QStringLiteral("ID"));
  const QCommandLineOption side(
      QStringLiteral("side"),
      QStringLiteral("left or right (default: the patient's involved side, else the side of "
                     "the newest visit)."),
      QStringLiteral("SIDE"));
  const QCommandLineOption romRepeatability(
      QStringLiteral("repeatability-rom"),
      QStringLiteral("Between-visit σ of a ROM value, degrees (default %1, see docs/clinical.md).")
          .arg(analysis::kDefaultRomRepeatability_deg),
      QStringLiteral("DEG"));
  const QCommandLineOption angleRepeatability(
      QStringLiteral("repeatability-angle"),
      QStringLiteral("Between-visit σ of an axis angle, degrees (default: none, angle changes "
                     "are not flagged)."),
      QStringLiteral("DEG"));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
  parser.addOptions({database, patient, side, romRepeatability, angleRepeatability, json});
  const SignInOptions signInOptions = signInOptionSpecs();
  parser.addOptions({signInOptions.user, signInOptions.passwordFile});
  if (auto exit = parseOptionsOrExit(parser, arguments, command)) return *exit;
  if (auto exit = requireOptions(parser, {&database, &patient}, command)) return *exit;

  session::ProgressOptions options;
  if (parser.isSet(side)) {
    const auto s = storage::sideFromString(parser.value(side));
    if (!s) {
      printError(command,
                 QStringLiteral("--side \"%1\" is not left or right").arg(parser.value(side)));
      return kExitUsage;
    }
    options.side = *s;
  }
  if (auto exit = degreesOption(parser, romRepeatability, command, &options.repeatability.rom_deg))
    return *exit;
  if (auto exit =
          degreesOption(parser, angleRepeatability, command, &options.repeatability.angle_deg))
    return *exit;
  const QString who = parser.value(patient).trimmed();
  if (who.isEmpty()) {
    printError(command, QStringLiteral("--patient: the identifier is empty"));
    return kExitUsage;
  }

  storage::DatabaseConfig config;
  if (auto exit = databaseOption(parser, database, command, DatabaseFile::MustExist, &config))
    return *exit;
  config.actor = QStringLiteral("turmell-cli progress");
  storage::OpenReport report;
  auto db = storage::Database::open(config, &report);
  if (!db) {
    printError(command, report.message);
    return kExitDataError;
  }
  if (auto exit =
          signIn(parser, signInOptions, *db, command, storage::Permission::ReadIdentifiable))
    return *exit;
  storage::ClinicalRecords records(*db);
  QString error;
  const std::optional<storage::Patient> found = findPatient(records, who, &error);
  if (!found) {
    printError(command, error);
    return kExitDataError;
  }
  const session::PatientProgress progress = session::patientProgress(records, found->id, options);
  if (!progress.ok()) {
    printError(command, progress.error);
    return kExitDataError;
  }
  if (parser.isSet(json))
    printOut(QJsonDocument(progressJson(progress)).toJson(QJsonDocument::Indented));
  else
    printOut(progressText(progress, options.repeatability));
  return kExitOk;
}

}  // namespace turmell::cli
