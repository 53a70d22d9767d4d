#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>
#include <cmath>
#include <map>
#include <memory>
#include <tuple>

#include "FiniteDifference.h"
#include "cli/CliRunner.h"
#include "turmell/report/FhirExport.h"
#include "turmell/session/DemoSession.h"
#include "turmell/storage/AuditLog.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Database.h"
#include "turmell/storage/Pseudonym.h"

// The FHIR R4 export of demo sessions: every Observation against the stored result, computed
// here from the stored columns (the angles by Listing 1's inverse written out below, their
// intervals by a finite-difference delta method on the stored direction covariance), the
// codes, laterality per side, the pseudonymised variant, the audit entry, turmell-cli's errors,
// and the verdict of two FHIR validators from the npm registry (tests/fhir) on the files
// written, including a deliberately broken bundle that they must reject.
namespace turmell::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QJsonObject readJson(const QString& path) {
  return QJsonDocument::fromJson(readAll(path)).object();
}

struct Demo {
  QTemporaryDir dir;
  QString path;
  std::unique_ptr<storage::Database> db;
  std::unique_ptr<storage::ClinicalRecords> records;
  session::DemoOutcome right;  // "Zoë Secretname", right ankle
  session::DemoOutcome left;   // another patient, left ankle
  qint64 emptySession = 0;     // a session of the first patient without a result

  Demo() {
    path = dir.filePath(QStringLiteral("clinic.sqlite"));
    storage::DatabaseConfig config = storage::DatabaseConfig::sqlite(path);
    config.actor = QStringLiteral("FHIR Test");
    db = storage::Database::open(config);
    if (!db) return;
    records = std::make_unique<storage::ClinicalRecords>(*db);
    session::DemoOptions options;
    options.patientName = QStringLiteral("Zoë Secretname");
    options.side = storage::Side::Right;
    options.flexionTrials = 1;
    options.inversionTrials = 1;
    options.script.movement_s = 2.0;
    options.script.pause_s = 0.5;
    options.startedAt = QDateTime(QDate(2026, 3, 4), QTime(9, 30), Qt::UTC);
    right = session::runDemoSession(*records, options);
    options.patientName = QStringLiteral("Otto Hiddenname");
    options.side = storage::Side::Left;
    options.seed = 2;
    left = session::runDemoSession(*records, options);
    storage::Session s;
    s.patientId = right.patientId;
    s.side = storage::Side::Left;
    s.startedAt = QDateTime(QDate(2026, 3, 5), QTime(10, 0), Qt::UTC);
    emptySession = records->addSession(s).id;
  }
  static Demo& get() {
    static Demo d;
    return d;
  }
};

Demo& demo() {
  Demo& d = Demo::get();
  EXPECT_TRUE(d.records) << "cannot open the database";
  EXPECT_TRUE(d.right.sessionId > 0) << d.right.error.toStdString();
  EXPECT_TRUE(d.left.sessionId > 0) << d.left.error.toStdString();
  return d;
}

// --- independent expectations from the stored result ----------------------------------------

// Listing 1's inverse for lines, right-ankle convention (docs/axis-estimation.md).
double tcAngle(Eigen::Vector3d v, int which) {
  v.normalize();
  if (v.y() > 0) v = -v;
  return which == 0 ? std::acos(v.z()) * kDeg : std::atan2(v.x(), -v.y()) * kDeg;
}
double stAngle(Eigen::Vector3d v, int which) {
  v.normalize();
  if (v.x() < 0) v = -v;
  return which == 0 ? std::asin(-v.z()) * kDeg : std::atan2(v.y(), v.x()) * kDeg;
}

struct Expected {
  bool known = false;
  double value = 0, ci = 0;
  bool hasCi = false;
};

// One angle and its 1.96 σ half-width: the gradient by central differences on the direction,
// projected on the tangent plane (the covariance lives there), σ² = g Σ gᵀ.
Expected angleExpected(const storage::AxisResult& a, bool tc, int which, bool leftSide) {
  Expected e;
  if (a.identifiable && !*a.identifiable) return e;
  Eigen::Vector3d d = a.direction.normalized();
  if (leftSide) d.y() = -d.y();
  const auto f = [&](const Eigen::Vector3d& v) {
    return tc ? tcAngle(v, which) : stAngle(v, which);
  };
  e.known = true;
  e.value = f(d);
  if (a.directionCovariance_rad2) {
    Eigen::Matrix3d S = *a.directionCovariance_rad2;
    if (leftSide) {
      const Eigen::Matrix3d M = Eigen::Vector3d(1, -1, 1).asDiagonal();
      S = M * S * M;
    }
    Eigen::RowVector3d g =
        test::centralDifferenceJacobianAtZero(
            [&](const Eigen::VectorXd& step) {
              return Eigen::VectorXd::Constant(1, f((d + step).normalized()) / kDeg);
            },
            3, 1e-6)
            .row(0);
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - d * d.transpose();
    g = g * P;
    e.ci = 1.96 * std::sqrt((g * S * g.transpose())(0, 0)) * kDeg;
    e.hasCi = true;
  }
  return e;
}

std::map<QString, Expected> expectedValues(const storage::Result& r, bool leftSide) {
  std::map<QString, Expected> m;
  const auto rom = [](const std::optional<double>& v, const std::optional<double>& ci) {
    Expected e;
    e.known = v.has_value();
    e.value = v.value_or(0);
    e.hasCi = ci.has_value();
    e.ci = ci.value_or(0);
    return e;
  };
  m["dorsiflexion_deg"] = rom(r.dorsiflexion_deg, r.dorsiflexionCi95_deg);
  m["plantarflexion_deg"] = rom(r.plantarflexion_deg, r.plantarflexionCi95_deg);
  m["inversion_deg"] = rom(r.inversion_deg, r.inversionCi95_deg);
  m["eversion_deg"] = rom(r.eversion_deg, r.eversionCi95_deg);
  m["tc_about_x_deg"] = angleExpected(r.tc, true, 0, leftSide);
  m["tc_about_z_deg"] = angleExpected(r.tc, true, 1, leftSide);
  m["st_about_y_deg"] = angleExpected(r.st, false, 0, leftSide);
  m["st_about_z_deg"] = angleExpected(r.st, false, 1, leftSide);
  return m;
}

storage::Result storedResult(Demo& d, qint64 sessionId) {
  const auto results = d.records->resultsOfSession(sessionId);
  EXPECT_FALSE(results.empty());
  return results.empty() ? storage::Result{} : results.back();
}

std::vector<QJsonObject> resourcesOf(const QJsonObject& bundle, const char* type) {
  std::vector<QJsonObject> out;
  for (const QJsonValue& e : bundle[QStringLiteral("entry")].toArray())
    if (e[QStringLiteral("resource")][QStringLiteral("resourceType")].toString() ==
        QLatin1String(type))
      out.push_back(e[QStringLiteral("resource")].toObject());
  return out;
}

QJsonObject firstCoding(const QJsonValue& codeable) {
  return codeable[QStringLiteral("coding")].toArray().at(0).toObject();
}

// Every Observation against the stored result; `leftSide` as the session.
void expectObservations(const QJsonObject& bundle, const storage::Result& r, bool leftSide,
                        const QString& startedAt) {
  const std::map<QString, Expected> expected = expectedValues(r, leftSide);
  const auto observations = resourcesOf(bundle, "Observation");
  ASSERT_EQ(observations.size(), 8u);
  std::map<QString, int> seen;
  for (const QJsonObject& o : observations) {
    const QJsonObject code = firstCoding(o[QStringLiteral("code")]);
    EXPECT_EQ(code[QStringLiteral("system")].toString(), QStringLiteral("urn:turmell:measurement"));
    const QString key = code[QStringLiteral("code")].toString();
    ++seen[key];
    ASSERT_TRUE(expected.count(key)) << key.toStdString();
    const Expected& e = expected.at(key);
    SCOPED_TRACE(key.toStdString());
    EXPECT_EQ(o[QStringLiteral("status")].toString(), QStringLiteral("final"));
    EXPECT_EQ(o[QStringLiteral("effectiveDateTime")].toString(), startedAt);
    const bool subtalar = key.startsWith(QLatin1String("st_")) ||
                          key.startsWith(QLatin1String("inversion")) ||
                          key.startsWith(QLatin1String("eversion"));
    const QJsonObject site = o[QStringLiteral("bodySite")].toObject();
    EXPECT_EQ(firstCoding(site)[QStringLiteral("system")].toString(),
              QStringLiteral("http://snomed.info/sct"));
    EXPECT_EQ(firstCoding(site)[QStringLiteral("code")].toString(),
              subtalar ? QStringLiteral("127863007") : QStringLiteral("70258002"));
    const QJsonObject ext = site[QStringLiteral("extension")].toArray().at(0).toObject();
    EXPECT_EQ(
        ext[QStringLiteral("url")].toString(),
        QStringLiteral("http://hl7.org/fhir/StructureDefinition/observation-structureLaterality"));
    EXPECT_EQ(
        firstCoding(ext[QStringLiteral("valueCodeableConcept")])[QStringLiteral("code")].toString(),
        leftSide ? QStringLiteral("7771000") : QStringLiteral("24028007"));
    EXPECT_TRUE(o[QStringLiteral("method")].isObject());
    EXPECT_TRUE(o[QStringLiteral("device")][QStringLiteral("reference")].toString().startsWith(
        QLatin1String("urn:uuid:")));
    const QJsonObject range = o[QStringLiteral("referenceRange")].toArray().at(0).toObject();
    EXPECT_EQ(range[QStringLiteral("low")][QStringLiteral("code")].toString(),
              QStringLiteral("deg"));
    EXPECT_FALSE(range[QStringLiteral("text")].toString().isEmpty());
    if (!e.known) {
      EXPECT_FALSE(o.contains(QStringLiteral("valueQuantity")));
      EXPECT_TRUE(o.contains(QStringLiteral("dataAbsentReason")));
      continue;
    }
    const QJsonObject q = o[QStringLiteral("valueQuantity")].toObject();
    EXPECT_EQ(q[QStringLiteral("system")].toString(), QStringLiteral("http://unitsofmeasure.org"));
    EXPECT_EQ(q[QStringLiteral("code")].toString(), QStringLiteral("deg"));
    EXPECT_EQ(q[QStringLiteral("unit")].toString(), QStringLiteral("deg"));
    const double value = q[QStringLiteral("value")].toDouble();
    if (key.endsWith(QLatin1String("flexion_deg")) || key.endsWith(QLatin1String("version_deg"))) {
      // The right ankle's fit has the clinical sense already; the stored value itself.
      if (!leftSide) {
        EXPECT_EQ(value, e.value);
      }
    } else {
      EXPECT_NEAR(value, e.value, 1e-9);
    }
    const QJsonObject c = o[QStringLiteral("component")].toArray().at(0).toObject();
    EXPECT_EQ(firstCoding(c[QStringLiteral("code")])[QStringLiteral("code")].toString(),
              QStringLiteral("ci95"));
    if (e.hasCi) {
      const double low =
          c[QStringLiteral("valueRange")][QStringLiteral("low")][QStringLiteral("value")]
              .toDouble();
      const double high =
          c[QStringLiteral("valueRange")][QStringLiteral("high")][QStringLiteral("value")]
              .toDouble();
      EXPECT_NEAR((low + high) / 2, value, 1e-9);
      const bool rom = !key.contains(QLatin1String("_about_"));
      if (rom && leftSide) {
        // The left ankle's ST (and possibly TC) sense is reversed: a pair's values and their
        // intervals are exchanged together (expectLeftRom checks the values).
        static const std::map<QString, QString> partner{{"dorsiflexion_deg", "plantarflexion_deg"},
                                                        {"plantarflexion_deg", "dorsiflexion_deg"},
                                                        {"inversion_deg", "eversion_deg"},
                                                        {"eversion_deg", "inversion_deg"}};
        const double half = (high - low) / 2;
        EXPECT_TRUE(std::abs(half - e.ci) < 1e-9 ||
                    std::abs(half - expected.at(partner.at(key)).ci) < 1e-9)
            << half;
      } else {
        EXPECT_NEAR((high - low) / 2, e.ci, 1e-3 * e.ci + 1e-9);
      }
    } else {
      EXPECT_TRUE(c.contains(QStringLiteral("dataAbsentReason")));
    }
  }
  EXPECT_EQ(seen.size(), 8u);
}

// The ROM of a left ankle: the stored values, exchanged within a pair where the fit's sense is
// reversed (docs/clinical.md); each exported value is one of its pair's stored values.
void expectLeftRom(const QJsonObject& bundle, const storage::Result& r) {
  std::map<QString, double> v;
  for (const QJsonObject& o : resourcesOf(bundle, "Observation"))
    if (o.contains(QStringLiteral("valueQuantity")))
      v[firstCoding(o[QStringLiteral("code")])[QStringLiteral("code")].toString()] =
          o[QStringLiteral("valueQuantity")][QStringLiteral("value")].toDouble();
  const auto pair = [&](const char* a, const char* b, const std::optional<double>& sa,
                        const std::optional<double>& sb) {
    ASSERT_TRUE(sa && sb);
    const double ea = v[QLatin1String(a)], eb = v[QLatin1String(b)];
    EXPECT_TRUE((ea == *sa && eb == *sb) || (ea == *sb && eb == *sa)) << a;
  };
  pair("dorsiflexion_deg", "plantarflexion_deg", r.dorsiflexion_deg, r.plantarflexion_deg);
  pair("inversion_deg", "eversion_deg", r.inversion_deg, r.eversion_deg);
}

// --- the validators ---------------------------------------------------------------------------

struct Verdict {
  bool valid = false;
  QStringList errors;
};

// node tests/fhir/validate-fhir.js on each file; exit status 2 (not installed) fails the test.
std::map<QString, Verdict> validate(const QStringList& files) {
  std::map<QString, Verdict> out;
  QProcess p;
  p.start(QString::fromLocal8Bit(qgetenv("TURMELL_NODE")),
          QStringList{QString::fromLocal8Bit(qgetenv("TURMELL_FHIR_VALIDATOR")),
                      QString::fromLocal8Bit(qgetenv("TURMELL_FHIR_MODULES"))} +
              files);
  EXPECT_TRUE(p.waitForFinished(120000));
  EXPECT_NE(p.exitCode(), 2) << p.readAllStandardError().toStdString();
  for (const QByteArray& line : p.readAllStandardOutput().split('\n')) {
    const QJsonObject o = QJsonDocument::fromJson(line).object();
    if (o.isEmpty()) continue;
    Verdict v;
    v.valid = o[QStringLiteral("valid")].toBool();
    for (const QJsonValue& e : o[QStringLiteral("errors")].toArray()) v.errors << e.toString();
    out[o[QStringLiteral("file")].toString()] = v;
  }
  return out;
}

TEST(FhirExport, ObservationsAreTheStoredResultWithCodesAndLaterality) {
  Demo& d = demo();
  ASSERT_TRUE(d.right.sessionId > 0 && d.left.sessionId > 0);
  const QString file = d.dir.filePath(QStringLiteral("right.json"));
  const report::FhirExportOutcome o = report::exportSessionFhir(*d.db, d.right.sessionId, {}, file);
  ASSERT_TRUE(o.ok) << o.message.toStdString();
  EXPECT_EQ(o.observations, 8);
  const QJsonObject b = readJson(file);
  EXPECT_EQ(b[QStringLiteral("resourceType")].toString(), QStringLiteral("Bundle"));
  EXPECT_EQ(b[QStringLiteral("type")].toString(), QStringLiteral("collection"));
  expectObservations(b, storedResult(d, d.right.sessionId), false,
                     QStringLiteral("2026-03-04T09:30:00.000Z"));

  const auto patients = resourcesOf(b, "Patient");
  ASSERT_EQ(patients.size(), 1u);
  const auto patient = d.records->patient(d.right.patientId);
  EXPECT_EQ(patients[0][QStringLiteral("name")].toArray().at(0)[QStringLiteral("text")].toString(),
            QStringLiteral("Zoë Secretname"));
  EXPECT_EQ(
      patients[0][QStringLiteral("identifier")].toArray().at(0)[QStringLiteral("value")].toString(),
      patient->identifier);
  const auto practitioners = resourcesOf(b, "Practitioner");
  ASSERT_EQ(practitioners.size(), 1u);
  EXPECT_EQ(
      practitioners[0][QStringLiteral("name")].toArray().at(0)[QStringLiteral("text")].toString(),
      QStringLiteral("Demo examiner"));
  const auto devices = resourcesOf(b, "Device");
  ASSERT_EQ(devices.size(), 1u);
  QString serial;
  for (const storage::Device& dev : d.records->devices())
    if (dev.id == d.right.deviceId) serial = dev.serial;
  EXPECT_EQ(devices[0][QStringLiteral("serialNumber")].toString(), serial);

  // References resolve inside the bundle.
  QStringList urls;
  for (const QJsonValue& e : b[QStringLiteral("entry")].toArray())
    urls << e[QStringLiteral("fullUrl")].toString();
  for (const QJsonObject& ob : resourcesOf(b, "Observation")) {
    EXPECT_TRUE(
        urls.contains(ob[QStringLiteral("subject")][QStringLiteral("reference")].toString()));
    EXPECT_TRUE(
        urls.contains(ob[QStringLiteral("device")][QStringLiteral("reference")].toString()));
  }
  EXPECT_EQ(urls.size(), static_cast<int>(QSet<QString>(urls.begin(), urls.end()).size()));

  // The same database gives the same bytes.
  const QString again = d.dir.filePath(QStringLiteral("right-again.json"));
  ASSERT_TRUE(report::exportSessionFhir(*d.db, d.right.sessionId, {}, again).ok);
  EXPECT_EQ(readAll(file), readAll(again));

  // The audit entry.
  const auto entries = storage::auditEntries(*d.db, QStringLiteral("sessions"), d.right.sessionId);
  ASSERT_FALSE(entries.empty());
  const QJsonObject last = QJsonDocument::fromJson(entries.back().newValues.toUtf8()).object();
  EXPECT_EQ(entries.back().operation, QStringLiteral("EXPORT"));
  EXPECT_EQ(last[QStringLiteral("event")].toString(), QStringLiteral("fhir exported"));
  EXPECT_EQ(last[QStringLiteral("sha256")].toString(), o.sha256);
  EXPECT_EQ(last[QStringLiteral("observations")].toInt(), 8);
  EXPECT_FALSE(last[QStringLiteral("pseudonymised")].toBool());
}

TEST(FhirExport, LeftAnkleCarriesLeftLaterality) {
  Demo& d = demo();
  ASSERT_TRUE(d.left.sessionId > 0);
  const QString file = d.dir.filePath(QStringLiteral("left.json"));
  ASSERT_TRUE(report::exportSessionFhir(*d.db, d.left.sessionId, {}, file).ok);
  const QJsonObject b = readJson(file);
  const storage::Result r = storedResult(d, d.left.sessionId);
  expectObservations(b, r, true, QStringLiteral("2026-03-04T09:30:00.000Z"));
  expectLeftRom(b, r);
}

TEST(FhirExport, PseudonymisedBundleHasNoNameAndAStablePseudonym) {
  Demo& d = demo();
  report::FhirOptions pseudo;
  pseudo.pseudonymise = true;
  const QString a = d.dir.filePath(QStringLiteral("pseudo-a.json"));
  const QString b = d.dir.filePath(QStringLiteral("pseudo-b.json"));
  const QString other = d.dir.filePath(QStringLiteral("pseudo-other.json"));
  ASSERT_TRUE(report::exportSessionFhir(*d.db, d.right.sessionId, pseudo, a).ok);
  ASSERT_TRUE(report::exportSessionFhir(*d.db, d.right.sessionId, pseudo, b).ok);
  ASSERT_TRUE(report::exportSessionFhir(*d.db, d.left.sessionId, pseudo, other).ok);
  const QByteArray bytes = readAll(a);
  const auto patient = d.records->patient(d.right.patientId);
  for (const QByteArray& secret : {QByteArray("Secretname"), QByteArray("Zo\xc3\xab"),
                                   patient->identifier.toUtf8(), QByteArray("SECRETNAME")})
    EXPECT_FALSE(bytes.contains(secret)) << secret.toStdString();
  EXPECT_FALSE(readAll(other).contains("Hiddenname"));
  const auto pseudonymOf = [](const QString& path) {
    const QJsonObject p = resourcesOf(readJson(path), "Patient").at(0);
    EXPECT_FALSE(p.contains(QStringLiteral("name")));
    EXPECT_FALSE(p.contains(QStringLiteral("birthDate")));
    const QJsonObject id = p[QStringLiteral("identifier")].toArray().at(0).toObject();
    EXPECT_EQ(id[QStringLiteral("system")].toString(), QStringLiteral("urn:turmell:pseudonym"));
    return id[QStringLiteral("value")].toString();
  };
  const QString pa = pseudonymOf(a);
  EXPECT_TRUE(pa.startsWith(QLatin1String("P-")));
  EXPECT_EQ(pa.size(), 34);
  EXPECT_EQ(pa, pseudonymOf(b));
  EXPECT_NE(pa, pseudonymOf(other));
  EXPECT_EQ(bytes, readAll(b));
  // The values are those of the identified export.
  expectObservations(readJson(a), storedResult(d, d.right.sessionId), false,
                     QStringLiteral("2026-03-04T09:30:00.000Z"));
  const auto entries = storage::auditEntries(*d.db, QStringLiteral("sessions"), d.left.sessionId);
  ASSERT_FALSE(entries.empty());
  EXPECT_TRUE(QJsonDocument::fromJson(entries.back().newValues.toUtf8())
                  .object()[QStringLiteral("pseudonymised")]
                  .toBool());

  // Another database: another key, another pseudonym for a patient with the same row id.
  QTemporaryDir dir;
  auto db2 = storage::Database::open(
      storage::DatabaseConfig::sqlite(dir.filePath(QStringLiteral("other.sqlite"))));
  ASSERT_TRUE(db2);
  storage::ClinicalRecords records2(*db2);
  storage::Patient p;
  p.identifier = patient->identifier;
  p.name = patient->name;
  const qint64 id2 = records2.addPatient(p).id;
  ASSERT_EQ(id2, d.right.patientId);
  const auto p1 = storage::patientPseudonym(*d.db, d.right.patientId);
  const auto p2 = storage::patientPseudonym(*db2, id2);
  ASSERT_TRUE(p1 && p2);
  EXPECT_EQ(*p1, pa);
  EXPECT_NE(*p1, *p2);
}

TEST(FhirExport, ErrorsWriteNothing) {
  Demo& d = demo();
  const QString file = d.dir.filePath(QStringLiteral("never.json"));
  auto o = report::exportSessionFhir(*d.db, 9999, {}, file);
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.message, QStringLiteral("session 9999 does not exist"));
  o = report::exportSessionFhir(*d.db, d.emptySession, {}, file);
  EXPECT_EQ(
      o.message,
      QStringLiteral("session %1 has no stored result: analyse it first").arg(d.emptySession));
  o = report::exportSessionFhir(*d.db, d.right.sessionId, {}, d.dir.path());
  EXPECT_FALSE(o.ok);
  EXPECT_FALSE(o.message.isEmpty());
  EXPECT_FALSE(QFile::exists(file));
}

TEST(FhirExport, CommandLineWritesTheSameBundleAndOneLineErrors) {
  Demo& d = demo();
  const QString file = d.dir.filePath(QStringLiteral("cli.json"));
  const QString session = QString::number(d.right.sessionId);
  CliResult r =
      runCli({QStringLiteral("export"), QStringLiteral("--fhir"), file,
              QStringLiteral("--database"), d.path, QStringLiteral("--session"), session});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  EXPECT_TRUE(r.err.isEmpty()) << r.errLine().toStdString();
  const QString lib = d.dir.filePath(QStringLiteral("lib.json"));
  ASSERT_TRUE(report::exportSessionFhir(*d.db, d.right.sessionId, {}, lib).ok);
  EXPECT_EQ(readAll(file), readAll(lib));

  const QString pseudo = d.dir.filePath(QStringLiteral("cli-pseudo.json"));
  r = runCli({QStringLiteral("export"), QStringLiteral("--fhir"), pseudo,
              QStringLiteral("--pseudonymise"), QStringLiteral("--database"), d.path,
              QStringLiteral("--session"), session});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  EXPECT_FALSE(readAll(pseudo).contains("Secretname"));

  const QString never = d.dir.filePath(QStringLiteral("cli-never.json"));
  r = runCli({QStringLiteral("export"), QStringLiteral("--fhir"), never,
              QStringLiteral("--database"), d.path, QStringLiteral("--session"),
              QStringLiteral("9999")});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.errLine(), QStringLiteral("turmell-cli export: session 9999 does not exist"));
  r = runCli({QStringLiteral("export"), QStringLiteral("--fhir"), never,
              QStringLiteral("--database"), d.path, QStringLiteral("--session"),
              QString::number(d.emptySession)});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.errLine(),
            QStringLiteral("turmell-cli export: session %1 has no stored result: analyse it first")
                .arg(d.emptySession));
  // --pseudonymise holds for every file written: the poses CSV's header names the pseudonym.
  const QString poses = d.dir.filePath(QStringLiteral("cli-pseudonymised-poses.csv"));
  r = runCli({QStringLiteral("export"), QStringLiteral("--pseudonymise"), QStringLiteral("--poses"),
              poses, QStringLiteral("--database"), d.path, QStringLiteral("--session"), session});
  EXPECT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  EXPECT_FALSE(readAll(poses).contains("Secretname"));
  EXPECT_TRUE(readAll(poses).contains("(pseudonymised)"));
  // A file that cannot be written: a folder in its place, and a missing parent folder.
  r = runCli({QStringLiteral("export"), QStringLiteral("--fhir"), d.dir.path(),
              QStringLiteral("--database"), d.path, QStringLiteral("--session"), session});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err.count('\n'), 1) << r.errLine().toStdString();
  r = runCli({QStringLiteral("export"), QStringLiteral("--fhir"),
              d.dir.filePath(QStringLiteral("no/such/folder/x.json")), QStringLiteral("--database"),
              d.path, QStringLiteral("--session"), session});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err.count('\n'), 1) << r.errLine().toStdString();
  EXPECT_FALSE(QFile::exists(never));
}

TEST(FhirValidator, AcceptsTheBundlesWrittenAndRejectsABrokenOne) {
  Demo& d = demo();
  QStringList files;
  report::FhirOptions pseudo;
  pseudo.pseudonymise = true;
  for (const auto& [name, sessionId, options] :
       {std::tuple{"v-right.json", d.right.sessionId, report::FhirOptions{}},
        std::tuple{"v-left.json", d.left.sessionId, report::FhirOptions{}},
        std::tuple{"v-pseudo.json", d.right.sessionId, pseudo}}) {
    const QString f = d.dir.filePath(QLatin1String(name));
    ASSERT_TRUE(report::exportSessionFhir(*d.db, sessionId, options, f).ok);
    files << f;
  }
  // Broken copies: an Observation without its required status and code, a status outside its
  // required value set, and a property R4 does not define.
  QJsonObject b = readJson(files[0]);
  QJsonArray entries = b[QStringLiteral("entry")].toArray();
  for (int i = 0; i < entries.size(); ++i) {
    QJsonObject e = entries[i].toObject();
    QJsonObject r = e[QStringLiteral("resource")].toObject();
    if (r[QStringLiteral("resourceType")] != QLatin1String("Observation")) continue;
    r.remove(QStringLiteral("status"));
    r.remove(QStringLiteral("code"));
    e[QStringLiteral("resource")] = r;
    entries[i] = e;
    break;
  }
  b[QStringLiteral("entry")] = entries;
  const QString missing = d.dir.filePath(QStringLiteral("broken-missing.json"));
  QFile f1(missing);
  ASSERT_TRUE(f1.open(QIODevice::WriteOnly));
  f1.write(QJsonDocument(b).toJson());
  f1.close();
  QByteArray text = readAll(files[1]);
  text.replace("\"final\"", "\"finished\"");
  const QString badCode = d.dir.filePath(QStringLiteral("broken-code.json"));
  QFile f2(badCode);
  ASSERT_TRUE(f2.open(QIODevice::WriteOnly));
  f2.write(text);
  f2.close();
  text = readAll(files[2]);
  text.replace("\"effectiveDateTime\"", "\"effectiveWhen\"");
  const QString unknown = d.dir.filePath(QStringLiteral("broken-unknown.json"));
  QFile f3(unknown);
  ASSERT_TRUE(f3.open(QIODevice::WriteOnly));
  f3.write(text);
  f3.close();

  const auto verdicts = validate(files + QStringList{missing, badCode, unknown});
  ASSERT_EQ(verdicts.size(), 6u);
  for (const QString& f : files) {
    const Verdict& v = verdicts.at(f);
    EXPECT_TRUE(v.valid) << f.toStdString() << ": "
                         << v.errors.join(QLatin1String("; ")).toStdString();
  }
  for (const QString& f : {missing, badCode, unknown}) {
    const Verdict& v = verdicts.at(f);
    EXPECT_FALSE(v.valid) << f.toStdString();
    EXPECT_FALSE(v.errors.isEmpty()) << f.toStdString();
  }
}

}  // namespace
}  // namespace turmell::test
