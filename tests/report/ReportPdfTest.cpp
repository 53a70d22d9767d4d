#include <gtest/gtest.h>

#include <QCryptographicHash>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <ctime>

#include "ReportFixture.h"
#include "turmell/report/ReportData.h"
#include "turmell/report/ReportExport.h"
#include "turmell/report/ReportLanguage.h"
#include "turmell/storage/AuditLog.h"

namespace turmell::test {
namespace {

using namespace turmell::report;

// A number as the report prints it: fixed decimals, '.' or ',' as the decimal mark, never "-0".
QString fixed(double v, int decimals, QChar mark = QLatin1Char('.')) {
  QString s = QString::number(v, 'f', decimals);
  if (s.startsWith(QLatin1Char('-')) && s.mid(1).remove(QLatin1Char('0')) == QLatin1String("."))
    s = s.mid(1);
  return s.replace(QLatin1Char('.'), mark);
}

QString vec(const Eigen::Vector3d& v, int decimals, const QString& sep = QStringLiteral(", "),
            QChar mark = QLatin1Char('.')) {
  return QStringLiteral("(%1%4%2%4%3)")
      .arg(fixed(v.x(), decimals, mark), fixed(v.y(), decimals, mark), fixed(v.z(), decimals, mark),
           sep);
}

int countEntries(storage::Database& db, qint64 sessionId) {
  int n = 0;
  for (const storage::AuditEntry& e :
       storage::auditEntries(db, QStringLiteral("sessions"), sessionId))
    if (e.operation == QLatin1String("EXPORT")) ++n;
  return n;
}

class ReportPdf : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(m_dir.isValid());
    DemoDatabase& d = demo();
    ASSERT_TRUE(d.error.isEmpty());
    const auto data = loadReportData(*d.records, d.right.sessionId);
    ASSERT_TRUE(data && data->result);
    m_data = *data;
  }

  // Exports the report in `language` and returns its pdftotext text.
  QString exported(Language language) {
    ReportOptions options;
    options.language = language;
    options.clinicName = QStringLiteral("Clínica Turmell");
    const QString path = m_dir.filePath(languageCode(language) + QStringLiteral(".pdf"));
    const ExportOutcome out = exportReport(*demo().db, m_data, options, ExportFormat::Pdf, path);
    EXPECT_TRUE(out.ok) << out.message.toStdString();
    EXPECT_GT(out.pages, 0);
    m_pages = out.pages;
    m_path = path;
    return pdfText(path);
  }

  QTemporaryDir m_dir;
  ReportData m_data;
  int m_pages = 0;
  QString m_path;
};

TEST_F(ReportPdf, PrintsTheStoredAxesToTheirStatedPrecision) {
  const QString text = collapsed(exported(Language::English));
  ASSERT_FALSE(text.isEmpty());
  const storage::Result& r = *m_data.result;
  for (const storage::AxisResult* a : {&r.tc, &r.st}) {
    EXPECT_TRUE(text.contains(vec(a->direction, 3))) << vec(a->direction, 3).toStdString();
    EXPECT_TRUE(text.contains(vec(a->point_mm, 1) + QStringLiteral(" mm")))
        << vec(a->point_mm, 1).toStdString();
    const Eigen::Vector3d moment = a->point_mm.cross(a->direction);
    EXPECT_TRUE(text.contains(vec(moment, 1) + QStringLiteral(" mm")))
        << vec(moment, 1).toStdString();
    ASSERT_TRUE(a->directionCi95_deg);
    EXPECT_TRUE(text.contains(QStringLiteral("± ") + fixed(*a->directionCi95_deg, 1) +
                              QStringLiteral("°")));
  }
  for (const std::optional<double>* rom :
       {&r.dorsiflexion_deg, &r.plantarflexion_deg, &r.inversion_deg, &r.eversion_deg}) {
    ASSERT_TRUE(rom->has_value());
    EXPECT_TRUE(text.contains(fixed(**rom, 1) + QStringLiteral("°")));
  }
}

TEST_F(ReportPdf, SaysWhetherEachAxisIsIdentifiable) {
  const QString text = collapsed(exported(Language::English));
  const storage::Result& r = *m_data.result;
  ASSERT_TRUE(r.tc.identifiable && r.st.identifiable);
  const int notIdentifiable = (*r.tc.identifiable ? 0 : 1) + (*r.st.identifiable ? 0 : 1);
  EXPECT_EQ(text.count(QStringLiteral("not identifiable")), notIdentifiable);
  if (notIdentifiable == 0) {
    EXPECT_TRUE(text.contains(QStringLiteral("Identifiability identifiable identifiable")));
  }
}

TEST_F(ReportPdf, NamesThePatientAndNumbersEveryPage) {
  const QString raw = exported(Language::English);
  const QString text = collapsed(raw);
  EXPECT_TRUE(text.contains(QStringLiteral("José Pérez-Núñez")));
  EXPECT_TRUE(text.contains(QStringLiteral("right ankle")));
  EXPECT_TRUE(text.contains(QStringLiteral("Clínica Turmell")));
  const QStringList pages = raw.split(QLatin1Char('\f'), Qt::SkipEmptyParts);
  ASSERT_EQ(pages.size(), m_pages);
  for (int i = 0; i < m_pages; ++i)
    EXPECT_TRUE(
        collapsed(pages[i]).contains(QStringLiteral("page %1 of %2").arg(i + 1).arg(m_pages)))
        << "page " << i + 1;
}

// The demo is measured on the simulated device: every page says so, in both languages.
TEST_F(ReportPdf, EveryPageOfASimulatedSessionSaysItIsNotAPatientMeasurement) {
  ASSERT_TRUE(m_data.simulated);
  for (const auto& [language, mark] :
       {std::pair{Language::English, QStringLiteral("SIMULATED DEVICE")},
        std::pair{Language::Spanish, QStringLiteral("SIMULADO")}}) {
    const QStringList pages = exported(language).split(QLatin1Char('\f'), Qt::SkipEmptyParts);
    ASSERT_GE(pages.size(), 2);
    for (int i = 0; i < pages.size(); ++i)
      EXPECT_TRUE(collapsed(pages[i]).contains(mark)) << "page " << i + 1;
  }
}

TEST_F(ReportPdf, ComparesTheTwoAnkles) {
  const QString text = collapsed(exported(Language::English));
  ASSERT_TRUE(m_data.otherSide);
  EXPECT_TRUE(text.contains(QStringLiteral("Left and right")));
  const auto& other = m_data.otherSide->result;
  const double diff = *m_data.result->dorsiflexion_deg - *other.dorsiflexion_deg;
  EXPECT_TRUE(text.contains(fixed(*other.dorsiflexion_deg, 1) + QStringLiteral("° ") +
                            fixed(diff, 1) + QStringLiteral("°")));
}

TEST_F(ReportPdf, IsWrittenInSpanishOnRequest) {
  const QString text = collapsed(exported(Language::Spanish));
  EXPECT_TRUE(text.contains(QStringLiteral("Informe de los ejes del tobillo")));
  EXPECT_TRUE(text.contains(QStringLiteral("tobillo derecho")));
  EXPECT_TRUE(text.contains(QStringLiteral("Resumen clínico")));
  EXPECT_TRUE(text.contains(QStringLiteral("Rango articular")));
  EXPECT_TRUE(text.contains(QStringLiteral("página 1 de %1").arg(m_pages)));
  const storage::Result& r = *m_data.result;
  EXPECT_TRUE(text.contains(vec(r.tc.direction, 3, QStringLiteral("; "), QLatin1Char(','))))
      << vec(r.tc.direction, 3, QStringLiteral("; "), QLatin1Char(',')).toStdString();
  EXPECT_TRUE(text.contains(fixed(*r.dorsiflexion_deg, 1, QLatin1Char(',')) + QStringLiteral("°")));
  EXPECT_FALSE(text.contains(QStringLiteral("Range of motion")));
}

TEST_F(ReportPdf, RecordsTheExportInTheAuditChain) {
  storage::Database& db = *demo().db;
  const int before = countEntries(db, m_data.session.id);
  exported(Language::English);
  const auto entries = storage::auditEntries(db, QStringLiteral("sessions"), m_data.session.id);
  ASSERT_EQ(countEntries(db, m_data.session.id), before + 1);
  const storage::AuditEntry& e = entries.back();
  EXPECT_EQ(e.operation, QStringLiteral("EXPORT"));
  EXPECT_TRUE(e.who.startsWith(QStringLiteral("Report Test"))) << e.who.toStdString();
  EXPECT_TRUE(e.chainSeq.has_value());
  const QJsonObject v = QJsonDocument::fromJson(e.newValues.toUtf8()).object();
  EXPECT_EQ(v.value("event").toString(), QStringLiteral("report exported"));
  EXPECT_EQ(v.value("format").toString(), QStringLiteral("pdf"));
  EXPECT_EQ(v.value("pages").toInt(), m_pages);
  EXPECT_EQ(v.value("result_id").toInteger(), m_data.result->id);
  QFile f(m_path);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  EXPECT_EQ(v.value("sha256").toString(),
            QString::fromLatin1(
                QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex()));
  EXPECT_TRUE(storage::verifyAuditChain(db).ok);
}

TEST_F(ReportPdf, AnUnwritablePathGivesAMessageAndLeavesNothing) {
  storage::Database& db = *demo().db;
  const int before = countEntries(db, m_data.session.id);
  const QString path = m_dir.filePath(QStringLiteral("no-such-folder/report.pdf"));
  const ExportOutcome out = exportReport(db, m_data, {}, ExportFormat::Pdf, path);
  EXPECT_FALSE(out.ok);
  EXPECT_TRUE(out.message.startsWith(QStringLiteral("cannot write "))) << out.message.toStdString();
  EXPECT_TRUE(out.message.contains(QStringLiteral("no-such-folder")));
  EXPECT_FALSE(QFile::exists(path));
  EXPECT_EQ(countEntries(db, m_data.session.id), before);  // nothing exported, nothing recorded
}

}  // namespace
}  // namespace turmell::test

namespace turmell::report {
namespace {

// What the report's numbers and times look like, in both languages: a value that rounds to zero
// is "0.000", never "-0.000"; a stored UTC instant is printed in the local time zone and names it.
TEST(ReportText, NoNegativeZeroAndLocalTimesWithTheirZone) {
  const ReportText en(Language::English);
  const ReportText es(Language::Spanish);
  EXPECT_EQ(en.number(-0.0004, 3), QStringLiteral("0.000"));
  EXPECT_EQ(en.number(-0.0006, 3), QStringLiteral("-0.001"));
  EXPECT_EQ(es.number(-0.04, 1), QStringLiteral("0,0"));
  EXPECT_EQ(en.vector(-0.0001, 0.984, -0.00004, 3), QStringLiteral("(0.000, 0.984, 0.000)"));
  EXPECT_EQ(es.vector(-0.0001, 0.984, 0.5, 1), QStringLiteral("(0,0; 1,0; 0,5)"));

  const QByteArray tz = qgetenv("TZ");
  qputenv("TZ", "Europe/Madrid");
  ::tzset();
  const QDateTime utc(QDate(2026, 12, 20), QTime(17, 45), Qt::UTC);
  EXPECT_EQ(en.dateTime(utc), QStringLiteral("2026-12-20 18:45 CET"));
  const QDateTime summer(QDate(2026, 7, 1), QTime(8, 0), Qt::UTC);
  EXPECT_EQ(en.dateTime(summer), QStringLiteral("2026-07-01 10:00 CEST"));
  if (tz.isNull())
    qunsetenv("TZ");
  else
    qputenv("TZ", tz);
  ::tzset();
  EXPECT_EQ(en.dateTime(QDateTime()), QStringLiteral("—"));
}

}  // namespace
}  // namespace turmell::report
