#include <gtest/gtest.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <cmath>
#include <memory>

#include "../cli/CliRunner.h"
#include "ReportFixture.h"
#include "turmell/report/ProgressReport.h"
#include "turmell/report/ReportData.h"
#include "turmell/report/ReportExport.h"
#include "turmell/session/DemoSession.h"
#include "turmell/session/PatientProgress.h"
#include "turmell/storage/AuditLog.h"

// The clinical first page of the session report and the progress report, on a patient measured
// at three visits on both ankles (session::runDemoVisits: the left ankle involved, its ROM
// catching up). The expected numbers come from the stored results through the core's own
// clinical functions, formatted as the report promises (0.1°).
namespace turmell::test {
namespace {

using namespace turmell::report;
using analysis::ClinicalQuantity;

struct VisitsDatabase {
  QTemporaryDir dir;
  std::unique_ptr<storage::Database> db;
  std::unique_ptr<storage::ClinicalRecords> records;
  session::DemoVisitsOutcome visits;
  QString path;
  QString error;

  VisitsDatabase() {
    path = dir.filePath(QStringLiteral("visits.sqlite"));
    auto config = storage::DatabaseConfig::sqlite(path);
    config.actor = QStringLiteral("Progress Test");
    db = storage::Database::open(config);
    if (!db) {
      error = QStringLiteral("cannot open the database");
      return;
    }
    records = std::make_unique<storage::ClinicalRecords>(*db);
    session::DemoVisitsOptions options;
    options.patientName = QStringLiteral("Marta Ibáñez");
    options.visits = 3;
    options.involved = storage::Side::Left;
    // The default catch-up (55 % to 95 % of the other side's ROM): over three visits some
    // changes are beyond measurement error and some are not.
    visits = session::runDemoVisits(*records, options);
    if (!visits.ok()) error = visits.error;
  }

  // The session of visit `visit` (0-based) on `side`.
  qint64 session(int visit, storage::Side side) const {
    return visits.sessions[static_cast<std::size_t>(2 * visit + (side == storage::Side::Left))]
        .sessionId;
  }

  static VisitsDatabase& instance() {
    static VisitsDatabase d;
    return d;
  }
};

VisitsDatabase& visits() {
  VisitsDatabase& d = VisitsDatabase::instance();
  EXPECT_TRUE(d.error.isEmpty()) << d.error.toStdString();
  return d;
}

// A number as the report prints it: fixed decimals, '.' or ',', never "-0.0".
QString fixed(double v, int decimals, QChar mark) {
  QString s = QString::number(v, 'f', decimals);
  if (s.startsWith(QLatin1Char('-')) && s.mid(1).remove(QLatin1Char('0')) == QLatin1String("."))
    s = s.mid(1);
  return s.replace(QLatin1Char('.'), mark);
}

// "12.3° ± 0.4°" (or "± —" without an interval), "+" before a positive value when `sign`.
QString cell(const analysis::ClinicalValue& v, QChar mark, bool sign = false) {
  QString value = fixed(v.value_deg, 1, mark);
  if (sign && v.value_deg > 0 && value != fixed(0.0, 1, mark)) value.prepend(QLatin1Char('+'));
  return value + QStringLiteral("° ± ") +
         (v.hasInterval() ? fixed(v.ci95_deg, 1, mark) + QStringLiteral("°") : QStringLiteral("—"));
}

QChar markOf(Language l) { return l == Language::Spanish ? QLatin1Char(',') : QLatin1Char('.'); }

// The stored clinical summary of a session: its newest result through clinicalSummaryOf.
analysis::ClinicalSummary storedSummary(storage::ClinicalRecords& records, qint64 sessionId) {
  const auto s = records.session(sessionId);
  std::optional<storage::Result> newest;
  for (const storage::Result& r : records.resultsOfSession(sessionId))
    if (!newest || r.computedAt > newest->computedAt ||
        (r.computedAt == newest->computedAt && r.id > newest->id))
      newest = r;
  EXPECT_TRUE(s && newest);
  return session::clinicalSummaryOf(*newest, s->side);
}

QStringList pagesOf(const QString& pdf) {
  return pdfText(pdf).split(QLatin1Char('\f'), Qt::SkipEmptyParts);
}

class ClinicalPage : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(visits().error.isEmpty()); }

  // The PDF pages of session `sessionId`'s report in `language`.
  QStringList pages(qint64 sessionId, Language language, ReportData* data = nullptr) {
    VisitsDatabase& v = visits();
    QString error;
    const auto d = loadReportData(*v.records, sessionId, &error);
    EXPECT_TRUE(d) << error.toStdString();
    if (!d) return {};
    if (data) *data = *d;
    ReportOptions options;
    options.language = language;
    const QString path =
        m_dir.filePath(QStringLiteral("s%1-%2.pdf").arg(sessionId).arg(languageCode(language)));
    const ExportOutcome out = exportReport(*v.db, *d, options, ExportFormat::Pdf, path);
    EXPECT_TRUE(out.ok) << out.message.toStdString();
    const QStringList p = pagesOf(path);
    EXPECT_EQ(p.size(), out.pages);
    return p;
  }

  QTemporaryDir m_dir;
};

TEST_F(ClinicalPage, PageOneHoldsTheStoredClinicalSummaryAndNotTheDeviceFrameVectors) {
  VisitsDatabase& v = visits();
  const qint64 id = v.session(1, storage::Side::Left);
  for (const Language language : {Language::English, Language::Spanish}) {
    ReportData data;
    const QStringList p = pages(id, language, &data);
    ASSERT_GE(p.size(), 2);
    const QString one = collapsed(p[0]);
    const QString rest = collapsed(p.mid(1).join(QLatin1Char(' ')));
    const analysis::ClinicalSummary expected = storedSummary(*v.records, id);
    for (const ClinicalQuantity q : analysis::kClinicalQuantities) {
      ASSERT_TRUE(expected[q].known());
      EXPECT_TRUE(one.contains(cell(expected[q], markOf(language))))
          << analysis::clinicalQuantityKey(q).toStdString() << " "
          << cell(expected[q], markOf(language)).toStdString();
    }
    // The device-frame directions and Plücker moments are on the technical page only.
    ASSERT_TRUE(data.result);
    const Eigen::Vector3d dir = data.result->tc.direction;
    const QString sep = language == Language::Spanish ? QStringLiteral("; ") : QStringLiteral(", ");
    const QString vector =
        QStringLiteral("(%1%4%2%4%3)")
            .arg(fixed(dir.x(), 3, markOf(language)), fixed(dir.y(), 3, markOf(language)),
                 fixed(dir.z(), 3, markOf(language)), sep);
    EXPECT_FALSE(one.contains(vector)) << vector.toStdString();
    EXPECT_TRUE(rest.contains(vector)) << vector.toStdString();
    EXPECT_FALSE(one.contains(QStringLiteral("Plücker")));
    EXPECT_TRUE(rest.contains(QStringLiteral("Plücker")));
    // The simulated device's mark stays on every page.
    for (const QString& page : p)
      EXPECT_TRUE(collapsed(page).contains(language == Language::Spanish
                                               ? QStringLiteral("SIMULADO")
                                               : QStringLiteral("SIMULATED")));
  }
}

TEST_F(ClinicalPage, ComparesTheSidesOfTheSameVisitWithTheSymmetryIndex) {
  VisitsDatabase& v = visits();
  const qint64 left = v.session(1, storage::Side::Left);
  const qint64 right = v.session(1, storage::Side::Right);
  ReportData data;
  const QString one = collapsed(pages(left, Language::English, &data).value(0));
  ASSERT_TRUE(data.otherSide);
  EXPECT_EQ(data.otherSide->session.id, right);  // the same visit, not the newest right one
  analysis::SymmetryOptions options;
  options.involved = analysis::AnkleSide::Left;
  const auto rows = analysis::compareSides(storedSummary(*v.records, left),
                                           storedSummary(*v.records, right), options);
  for (const analysis::SymmetryRow& r : rows) {
    QString expected = cell(r.right, QLatin1Char('.')) + QLatin1Char(' ') +
                       cell(r.difference, QLatin1Char('.'), true);
    if (std::isfinite(r.lsi_percent)) {
      expected += QStringLiteral(" %1 % ± %2 %")
                      .arg(QString::number(r.lsi_percent, 'f', 0),
                           QString::number(r.lsiCi95_percent, 'f', 0));
      if (*r.belowThreshold) expected += QStringLiteral(" < 90 %");
    }
    EXPECT_TRUE(one.contains(expected)) << expected.toStdString();
  }
  EXPECT_TRUE(one.contains(QStringLiteral("Hamrin Senorski")));
}

TEST_F(ClinicalPage, ShowsTheChangesSinceThePreviousAndTheFirstVisitWithTheirFlags) {
  VisitsDatabase& v = visits();
  const qint64 id = v.session(2, storage::Side::Left);
  ReportData data;
  const QStringList p = pages(id, Language::English, &data);
  ASSERT_TRUE(data.progress);
  ASSERT_EQ(data.progress->visits.size(), 3u);
  const std::vector<analysis::ClinicalSummary> summaries{
      storedSummary(*v.records, v.session(0, storage::Side::Left)),
      storedSummary(*v.records, v.session(1, storage::Side::Left)), storedSummary(*v.records, id)};
  const std::vector<analysis::VisitChange> changes = analysis::changesOverVisits(summaries);
  ASSERT_EQ(data.progress->changes.size(), changes.size());
  const QString one = collapsed(p.value(0));
  int flagged = 0, unflagged = 0;
  for (const ClinicalQuantity q : analysis::kClinicalQuantities) {
    if (!analysis::isRangeOfMotion(q)) continue;
    const analysis::VisitChange* previous = nullptr;
    const analysis::VisitChange* first = nullptr;
    for (const analysis::VisitChange& c : changes) {
      if (c.to != 2 || c.quantity != q) continue;
      (c.from == 1 ? previous : first) = &c;
    }
    ASSERT_TRUE(previous && first);
    auto part = [&](const analysis::VisitChange& c) {
      if (c.beyondError) (*c.beyondError ? flagged : unflagged)++;
      return cell({c.delta_deg, c.ci95_deg}, QLatin1Char('.'), true) + QLatin1Char(' ') +
             (c.beyondError ? (*c.beyondError ? QStringLiteral("yes") : QStringLiteral("no"))
                            : QStringLiteral("—"));
    };
    const QString row =
        QStringLiteral("%1 %2 %3")
            .arg(QString::fromLatin1(q == ClinicalQuantity::Dorsiflexion     ? "Dorsiflexion"
                                     : q == ClinicalQuantity::Plantarflexion ? "Plantarflexion"
                                     : q == ClinicalQuantity::Inversion      ? "Inversion"
                                                                             : "Eversion"),
                 part(*previous), part(*first));
    EXPECT_TRUE(one.contains(row)) << row.toStdString();
  }
  // The demo's catch-up gives both kinds, so the flags are really compared.
  EXPECT_GT(flagged, 0);
  EXPECT_GT(unflagged, 0);
  EXPECT_TRUE(one.contains(QStringLiteral("Progress over visits")));
  EXPECT_TRUE(one.contains(QStringLiteral("no test-retest study")));
  EXPECT_TRUE(one.contains(QStringLiteral("Konor")));
}

TEST_F(ClinicalPage, LeavesOutVisitsAfterTheSessionAndHasNoProgressAtTheFirstVisit) {
  VisitsDatabase& v = visits();
  const auto second = loadReportData(*v.records, v.session(1, storage::Side::Left));
  ASSERT_TRUE(second && second->progress);
  ASSERT_EQ(second->progress->visits.size(), 2u);
  EXPECT_EQ(second->progress->visits.back().sessionId, v.session(1, storage::Side::Left));
  for (const analysis::VisitChange& c : second->progress->changes) EXPECT_LE(c.to, 1);
  for (const session::SymmetryVisit& s : second->progress->symmetry)
    EXPECT_LE(s.date, second->session.startedAt.toUTC().date());

  ReportData first;
  const QStringList p = pages(v.session(0, storage::Side::Left), Language::English, &first);
  EXPECT_FALSE(first.progress);
  const QString all = collapsed(p.join(QLatin1Char(' ')));
  EXPECT_FALSE(all.contains(QStringLiteral("Progress over visits")));
  EXPECT_FALSE(all.contains(QStringLiteral("Beyond error")));
  EXPECT_TRUE(collapsed(p.value(0)).contains(QStringLiteral("Clinical summary")));
}

class ProgressReport : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(visits().error.isEmpty()); }
  QTemporaryDir m_dir;
};

TEST_F(ProgressReport, ListsEveryVisitWithTheNumbersOfPatientProgress) {
  VisitsDatabase& v = visits();
  QString error;
  const auto data =
      loadProgressReportData(*v.records, v.visits.patientId, storage::Side::Left, &error);
  ASSERT_TRUE(data) << error.toStdString();
  EXPECT_TRUE(data->simulated);
  session::ProgressOptions options;
  options.side = storage::Side::Left;
  const session::PatientProgress expected =
      session::patientProgress(*v.records, v.visits.patientId, options);
  ASSERT_EQ(expected.visits.size(), 3u);
  ASSERT_EQ(data->progress.visits.size(), 3u);

  for (const Language language : {Language::English, Language::Spanish}) {
    ReportOptions o;
    o.language = language;
    const QString path = m_dir.filePath(languageCode(language) + QStringLiteral(".pdf"));
    const ExportOutcome out = exportProgressReport(*v.db, *data, o, path);
    ASSERT_TRUE(out.ok) << out.message.toStdString();
    const QStringList pages = pagesOf(path);
    ASSERT_EQ(pages.size(), out.pages);
    const QString text = collapsed(pages.join(QLatin1Char(' ')));
    const QChar mark = markOf(language);
    for (const session::ProgressVisit& visit : expected.visits) {
      const QString head = visit.date.toLocalTime().date().toString(Qt::ISODate) +
                           QLatin1Char(' ') + QString::number(visit.sessionId);
      QString rom = head, angles = head;
      for (const ClinicalQuantity q : analysis::kClinicalQuantities)
        (analysis::isRangeOfMotion(q) ? rom : angles) +=
            QLatin1Char(' ') + cell(visit.clinical[q], mark);
      EXPECT_TRUE(text.contains(rom)) << rom.toStdString();
      EXPECT_TRUE(text.contains(angles)) << angles.toStdString();
    }
    for (const analysis::VisitChange& c : expected.changes)
      EXPECT_TRUE(text.contains(cell({c.delta_deg, c.ci95_deg}, mark, true)))
          << analysis::clinicalQuantityKey(c.quantity).toStdString();
    ASSERT_EQ(expected.symmetry.size(), 3u);
    for (const session::SymmetryVisit& s : expected.symmetry)
      for (const analysis::SymmetryRow& r : s.rows)
        EXPECT_TRUE(text.contains(cell(r.left, mark) + QLatin1Char(' ') + cell(r.right, mark) +
                                  QLatin1Char(' ') + cell(r.difference, mark, true)));
    EXPECT_TRUE(text.contains(language == Language::English
                                  ? QStringLiteral("no test-retest study")
                                  : QStringLiteral("no tiene todavía un estudio test-retest")));
    for (const QString& page : pages)
      EXPECT_TRUE(collapsed(page).contains(language == Language::Spanish
                                               ? QStringLiteral("SIMULADO")
                                               : QStringLiteral("SIMULATED")));
  }
}

TEST_F(ProgressReport, IsAuditedOnThePatientsRow) {
  VisitsDatabase& v = visits();
  const auto data = loadProgressReportData(*v.records, v.visits.patientId, storage::Side::Right);
  ASSERT_TRUE(data);
  EXPECT_EQ(data->side, storage::Side::Right);
  const auto count = [&] {
    return storage::auditEntries(*v.db, QStringLiteral("patients"), v.visits.patientId).size();
  };
  const std::size_t before = count();
  const QString path = m_dir.filePath(QStringLiteral("right.pdf"));
  const ExportOutcome out = exportProgressReport(*v.db, *data, {}, path);
  ASSERT_TRUE(out.ok) << out.message.toStdString();
  const auto entries = storage::auditEntries(*v.db, QStringLiteral("patients"), v.visits.patientId);
  ASSERT_EQ(entries.size(), before + 1);
  const QJsonObject e = QJsonDocument::fromJson(entries.back().newValues.toUtf8()).object();
  EXPECT_EQ(entries.back().operation, QStringLiteral("EXPORT"));
  EXPECT_EQ(e.value("event").toString(), QStringLiteral("progress report exported"));
  EXPECT_EQ(e.value("side").toString(), QStringLiteral("right"));
  EXPECT_EQ(e.value("sessions").toArray().size(), 3);
  EXPECT_EQ(e.value("sha256").toString(), out.sha256);
  EXPECT_TRUE(storage::verifyAuditChain(*v.db).ok);

  // An unwritable path: no file, no entry.
  const QString bad = m_dir.filePath(QStringLiteral("no-such-folder/p.pdf"));
  EXPECT_FALSE(exportProgressReport(*v.db, *data, {}, bad).ok);
  EXPECT_FALSE(QFile::exists(bad));
  EXPECT_EQ(count(), before + 1);
}

TEST_F(ProgressReport, NamesAMissingPatientAndASideWithoutResults) {
  VisitsDatabase& v = visits();
  QString error;
  EXPECT_FALSE(loadProgressReportData(*v.records, 987654, storage::Side::Left, &error));
  EXPECT_FALSE(error.isEmpty());
  storage::Patient p;
  p.identifier = QStringLiteral("P-NONE");
  p.name = QStringLiteral("Nobody Measured");
  const storage::WriteResult added = v.records->addPatient(p);
  ASSERT_TRUE(added.ok()) << added.error.toStdString();
  error.clear();
  EXPECT_FALSE(loadProgressReportData(*v.records, added.id, storage::Side::Right, &error));
  EXPECT_FALSE(error.isEmpty());
  EXPECT_FALSE(error.contains(QLatin1Char('\n')));
}

TEST_F(ProgressReport, TheCliWritesItAndRefusesWhatItCannotReport) {
  VisitsDatabase& v = visits();
  const QString identifier = session::demoPatientIdentifier(QStringLiteral("Marta Ibáñez"));
  const QString out = m_dir.filePath(QStringLiteral("cli.pdf"));
  // The default side is the involved one, as 'turmell-cli progress' chooses.
  const CliResult ok =
      runCli({QStringLiteral("report"), QStringLiteral("--progress"), QStringLiteral("--patient"),
              identifier, QStringLiteral("--database"), v.path, QStringLiteral("--out"), out,
              QStringLiteral("--language"), QStringLiteral("es")});
  ASSERT_EQ(ok.exitCode, 0) << ok.errLine().toStdString();
  const QString text = collapsed(pdfText(out));
  EXPECT_TRUE(text.contains(QStringLiteral("tobillo izquierdo"))) << text.left(400).toStdString();
  EXPECT_TRUE(text.contains(QString::number(v.session(2, storage::Side::Left))));

  const QString none = m_dir.filePath(QStringLiteral("none.pdf"));
  const CliResult unknown =
      runCli({QStringLiteral("report"), QStringLiteral("--progress"), QStringLiteral("--patient"),
              QStringLiteral("NO-SUCH"), QStringLiteral("--database"), v.path,
              QStringLiteral("--out"), none});
  EXPECT_EQ(unknown.exitCode, 1);
  EXPECT_TRUE(unknown.errLine().contains(QStringLiteral("no patient \"NO-SUCH\"")))
      << unknown.errLine().toStdString();
  const CliResult empty =
      runCli({QStringLiteral("report"), QStringLiteral("--progress"), QStringLiteral("--patient"),
              QStringLiteral("P-NONE"), QStringLiteral("--side"), QStringLiteral("left"),
              QStringLiteral("--database"), v.path, QStringLiteral("--out"), none});
  EXPECT_EQ(empty.exitCode, 1);
  EXPECT_FALSE(empty.errLine().isEmpty());
  const CliResult mixed =
      runCli({QStringLiteral("report"), QStringLiteral("--progress"), QStringLiteral("--session"),
              QStringLiteral("1"), QStringLiteral("--patient"), identifier,
              QStringLiteral("--database"), v.path, QStringLiteral("--out"), none});
  EXPECT_EQ(mixed.exitCode, 2);
  EXPECT_FALSE(QFile::exists(none));
}

}  // namespace
}  // namespace turmell::test
