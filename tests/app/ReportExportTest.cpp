// The Report view's export, end to end: the window and its controller built as main.cpp builds
// them (Turmell::gui_app), the scripted demo session run in process, then the Export action
// answered in Qt's own save dialog as a user would. The PDF written must carry the stored
// result's numbers (read back with pdftotext), the CSV its rows, and each export an audit entry.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDateTime>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "SessionController.h"
#include "turmell/acquisition/SimulatedDevice.h"
#include "turmell/device/DeviceProfile.h"
#include "turmell/storage/AuditLog.h"
#include "turmell/storage/Backup.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Database.h"
#include "turmell/storage/DatabaseConfig.h"
#include "turmell/storage/Pseudonym.h"
#include "turmell/ui/AppSettings.h"
#include "turmell/ui/MainWindow.h"
#include "turmell/ui/NoticeBar.h"
#include "turmell/ui/ReportView.h"

namespace turmell::app {
namespace {

constexpr int kDemoTimeout_ms = 240000;  // the whole scripted session, shared machine
constexpr int kTimeout_ms = 60000;

// Answers a file dialog with `path` typed into its file name field, as a user would
// (QFileDialog::selectFile leaves the field alone while it has the focus), and accepts it at
// once, before the dialog's background read of the folder can put its proposed name back.
// False (nothing accepted) when the dialog does not take the path.
bool typeAndAccept(QFileDialog* dialog, const QString& path) {
  if (auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit")))
    name->setText(path);
  else
    dialog->selectFile(path);
  if (dialog->selectedFiles().value(0) != path) {
    std::fprintf(stderr, "the file dialog selects %s, not %s; again\n",
                 qPrintable(dialog->selectedFiles().value(0)), qPrintable(path));
    return false;
  }
  QMetaObject::invokeMethod(dialog, "accept", Qt::DirectConnection);
  return true;
}

// The scripted demo runs once for the suite, through a window and controller of its own; each
// test then works on a copy of its records (its own audit entries), reopened in a new window at
// the demo's session, as a user reopening the session would find it.
class ReportExportTest : public ::testing::Test {
 protected:
  static void TearDownTestSuite() {
    delete s_demoDir;
    s_demoDir = nullptr;
  }

  // Runs the GUI demo into s_demoDir once; false (with the reason) when it failed.
  static bool demoRecords(std::string* why) {
    if (s_demoDir) {
      *why = s_demoFailure;
      return s_demoFailure.empty();
    }
    s_demoDir = new QTemporaryDir();
    const QString path = s_demoDir->filePath(QStringLiteral("demo.sqlite"));
    ui::MainWindow window;
    SessionController controller(window, ui::AppSettings{}, storage::DatabaseConfig::sqlite(path),
                                 device::defaultDeviceProfile());
    QString message;
    if (!controller.openRecords(&message)) {
      s_demoFailure = "the records cannot be opened: " + message.toStdString();
    } else {
      window.show();
      bool finished = false, ok = false;
      QObject::connect(&controller, &SessionController::demoFinished, &window, [&](bool result) {
        finished = true;
        ok = result;
      });
      controller.runDemo();
      if (!QTest::qWaitFor([&] { return finished; }, kDemoTimeout_ms))
        s_demoFailure = "the demo did not finish";
      else if (!ok)
        s_demoFailure = "the demo failed: " + window.notice()->text().toStdString();
    }
    *why = s_demoFailure;
    return s_demoFailure.empty();
  }

  void SetUp() override {
    ASSERT_TRUE(m_dir.isValid());
    std::string why;
    ASSERT_TRUE(demoRecords(&why)) << why;
    m_dbPath = m_dir.filePath(QStringLiteral("records.sqlite"));
    const storage::BackupReport copy =
        storage::backupFile(s_demoDir->filePath(QStringLiteral("demo.sqlite")), m_dbPath);
    ASSERT_TRUE(copy.ok) << copy.message.toStdString();
    const std::optional<storage::Result> result = storedResult();
    ASSERT_TRUE(result.has_value());

    m_window = std::make_unique<ui::MainWindow>();
    m_controller = std::make_unique<SessionController>(*m_window, ui::AppSettings{},
                                                       storage::DatabaseConfig::sqlite(m_dbPath),
                                                       device::defaultDeviceProfile());
    QString message;
    ASSERT_TRUE(m_controller->openRecords(&message)) << message.toStdString();
    m_window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
    qint64 shown = 0;
    QObject::connect(m_controller.get(), &SessionController::resultShown, m_window.get(),
                     [&](qint64 r) { shown = r; });
    ASSERT_TRUE(m_controller->openSession(result->sessionId))
        << m_window->notice()->text().toStdString();
    ASSERT_TRUE(QTest::qWaitFor([&] { return shown == result->id; }, kTimeout_ms));
    ASSERT_TRUE(
        QTest::qWaitFor([&] { return m_window->reportView()->hasDocument(); }, kTimeout_ms));
  }

  // Triggers the Report view's export and answers the save dialog with `path`.
  void exportThroughTheDialog(const QString& format, const QString& path) {
    answerTheSaveDialog(
        path, [&] { emit m_window->reportView()->exportRequested(format, QStringLiteral("en")); });
  }

  // Runs `trigger` and answers the save dialog it opens with `path`.
  // *proposed (if given): the file name the dialog proposed.
  template <typename Trigger>
  void answerTheSaveDialog(const QString& path, Trigger trigger, QString* proposed = nullptr) {
    bool answered = false;
    QTimer poll;
    poll.setInterval(50);
    QObject::connect(&poll, &QTimer::timeout, [&] {
      auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
      if (!dialog || dialog->objectName() != QStringLiteral("reportExportDialog")) return;
      if (proposed && proposed->isEmpty() && !dialog->selectedFiles().isEmpty())
        *proposed = QFileInfo(dialog->selectedFiles().constFirst()).fileName();
      if (!typeAndAccept(dialog, path)) return;  // again on the next tick
      answered = true;
      poll.stop();
    });
    poll.start();
    trigger();
    EXPECT_TRUE(answered) << "no save dialog was shown";
  }

  // The records, opened beside the window's own connection (independently of the GUI).
  std::unique_ptr<storage::Database> openRecords() {
    return storage::Database::open(storage::DatabaseConfig::sqlite(m_dbPath));
  }

  // The newest stored result of the demo session, read independently of the GUI.
  std::optional<storage::Result> storedResult() {
    auto db = openRecords();
    if (!db) return std::nullopt;
    storage::ClinicalRecords records(*db);
    for (const storage::Patient& p : records.patients()) {
      for (const storage::Session& s : records.sessionsOfPatient(p.id)) {
        const auto results = records.resultsOfSession(s.id);
        if (!results.empty()) return results.back();
      }
    }
    return std::nullopt;
  }

  static QTemporaryDir* s_demoDir;
  static std::string s_demoFailure;
  QTemporaryDir m_dir;
  QString m_dbPath;
  std::unique_ptr<ui::MainWindow> m_window;
  std::unique_ptr<SessionController> m_controller;
};

QTemporaryDir* ReportExportTest::s_demoDir = nullptr;
std::string ReportExportTest::s_demoFailure;

TEST_F(ReportExportTest, ThePdfExportedFromTheReportViewCarriesTheStoredResult) {
  if (QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty())
    GTEST_SKIP() << "pdftotext (poppler-utils) is not installed";
  const QString path = m_dir.filePath(QStringLiteral("exported.pdf"));
  exportThroughTheDialog(QStringLiteral("pdf"), path);
  ASSERT_TRUE(QTest::qWaitFor([&] { return QFile::exists(path); }, kTimeout_ms));
  EXPECT_TRUE(m_window->notice()->text().contains(QStringLiteral("Exported")))
      << m_window->notice()->text().toStdString();

  QProcess pdftotext;
  pdftotext.start(QStringLiteral("pdftotext"),
                  {QStringLiteral("-layout"), path, QStringLiteral("-")});
  ASSERT_TRUE(pdftotext.waitForFinished(kTimeout_ms));
  const QString text = QString::fromUtf8(pdftotext.readAllStandardOutput());
  EXPECT_TRUE(text.contains(QStringLiteral("Demo Patient"))) << text.left(400).toStdString();

  const std::optional<storage::Result> r = storedResult();
  ASSERT_TRUE(r.has_value());
  // The direction with three decimals, as the report prints it.
  const QString tc = QStringLiteral("(%1, %2, %3)")
                         .arg(r->tc.direction.x(), 0, 'f', 3)
                         .arg(r->tc.direction.y(), 0, 'f', 3)
                         .arg(r->tc.direction.z(), 0, 'f', 3);
  EXPECT_TRUE(text.contains(tc)) << tc.toStdString() << "\n" << text.left(2000).toStdString();
  ASSERT_TRUE(r->dorsiflexion_deg.has_value());
  const QString dorsi = QStringLiteral("%1°").arg(*r->dorsiflexion_deg, 0, 'f', 1);
  EXPECT_TRUE(text.contains(dorsi)) << dorsi.toStdString();
}

TEST_F(ReportExportTest, TheCsvExportedFromTheReportViewHasOneRowPerAxis) {
  const QString path = m_dir.filePath(QStringLiteral("results.csv"));
  exportThroughTheDialog(QStringLiteral("csv"), path);
  ASSERT_TRUE(QTest::qWaitFor([&] { return QFile::exists(path); }, kTimeout_ms));
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
  // Header, then the TC and ST rows of the one analysed session (docs/report.md's columns).
  ASSERT_EQ(lines.size(), 3);
  const QList<QByteArray> header = lines[0].trimmed().split(',');
  const qsizetype axis = header.indexOf("axis");
  const qsizetype dirX = header.indexOf("dir_x");
  ASSERT_GE(axis, 0);
  ASSERT_GE(dirX, 0);
  const QList<QByteArray> tc = lines[1].trimmed().split(',');
  const QList<QByteArray> st = lines[2].trimmed().split(',');
  ASSERT_GT(tc.size(), dirX);
  ASSERT_GT(st.size(), dirX);
  EXPECT_EQ(tc[axis], "tc");
  EXPECT_EQ(st[axis], "st");
  const std::optional<storage::Result> r = storedResult();
  ASSERT_TRUE(r.has_value());
  // Full precision: the CSV value is the stored double.
  EXPECT_EQ(tc[dirX].toDouble(), r->tc.direction.x());
  EXPECT_EQ(st[dirX].toDouble(), r->st.direction.x());
}

TEST_F(ReportExportTest, TheC3dExportedFromTheSessionMenuHoldsEveryUsedPose) {
  QAction* exportC3d = m_window->action(ui::MainWindow::Action::ExportC3d);
  ASSERT_TRUE(exportC3d->isEnabled());
  const QString path = m_dir.filePath(QStringLiteral("session.c3d"));
  answerTheSaveDialog(path, [&] { exportC3d->trigger(); });
  ASSERT_TRUE(QTest::qWaitFor([&] { return QFile::exists(path); }, kTimeout_ms))
      << m_window->notice()->text().toStdString();

  // The frames the file must hold, counted from the records: every pose with status ok of every
  // accepted trial (docs/interoperability.md), independently of the exporter.
  auto db = openRecords();
  ASSERT_TRUE(db);
  storage::ClinicalRecords records(*db);
  qint64 sessionId = -1;
  for (const storage::Patient& p : records.patients())
    for (const storage::Session& s : records.sessionsOfPatient(p.id)) sessionId = s.id;
  ASSERT_GT(sessionId, 0);
  int expectedFrames = 0;
  for (const storage::Trial& t : records.trialsOfSession(sessionId)) {
    if (t.status != storage::TrialStatus::Complete || t.excluded) continue;
    for (const storage::PoseRecord& pose : records.poses(t.id))
      if (pose.status == storage::PoseStatus::Ok) ++expectedFrames;
  }
  ASSERT_GT(expectedFrames, 0);

  // The header block as the C3D specification lays it out (16-bit little-endian words): the
  // parameter section's block, the key 0x50, the point count, the analog samples per frame,
  // the first and the last frame.
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const QByteArray bytes = f.readAll();
  ASSERT_GE(bytes.size(), 512);
  ASSERT_EQ(bytes.size() % 512, 0);
  const auto word = [&](int i) {
    return static_cast<int>(static_cast<unsigned char>(bytes[2 * i])) |
           (static_cast<int>(static_cast<unsigned char>(bytes[2 * i + 1])) << 8);
  };
  EXPECT_EQ(static_cast<unsigned char>(bytes[1]), 0x50);
  EXPECT_EQ(word(1), 4);   // A, B, C, PM
  EXPECT_EQ(word(2), 12);  // both IMUs, one sample per frame
  EXPECT_EQ(word(4) - word(3) + 1, expectedFrames);
  EXPECT_TRUE(m_window->notice()->text().contains(QString::number(expectedFrames)))
      << m_window->notice()->text().toStdString();

  bool audited = false;
  for (const storage::AuditEntry& e : storage::auditEntries(*db, QStringLiteral("sessions")))
    audited = audited || (e.rowId == sessionId && e.operation == QLatin1String("EXPORT") &&
                          e.newValues.contains(QStringLiteral("c3d exported")));
  EXPECT_TRUE(audited) << "no 'c3d exported' entry for session " << sessionId;
}

// The pseudonymised C3D from the same menu: neither the file nor its proposed name carries the
// patient's record number or name; the subject is the database's stable pseudonym.
TEST_F(ReportExportTest, ThePseudonymisedC3dNamesNobody) {
  QAction* exportC3d = m_window->action(ui::MainWindow::Action::ExportC3dPseudonymised);
  ASSERT_TRUE(exportC3d->isEnabled());
  const QString path = m_dir.filePath(QStringLiteral("pseudonymised.c3d"));
  QString proposed;
  answerTheSaveDialog(
      path, [&] { exportC3d->trigger(); }, &proposed);
  ASSERT_TRUE(QTest::qWaitFor([&] { return QFile::exists(path); }, kTimeout_ms))
      << m_window->notice()->text().toStdString();
  EXPECT_TRUE(m_window->notice()->text().contains(QStringLiteral("pseudonymised")))
      << m_window->notice()->text().toStdString();

  auto db = openRecords();
  ASSERT_TRUE(db);
  storage::ClinicalRecords records(*db);
  const auto patients = records.patients();
  ASSERT_EQ(patients.size(), 1u);
  const storage::Patient& patient = patients.front();
  EXPECT_TRUE(proposed.endsWith(QStringLiteral("-pseudonymised.c3d"))) << proposed.toStdString();
  EXPECT_FALSE(proposed.contains(patient.identifier)) << proposed.toStdString();
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const QByteArray bytes = f.readAll();
  EXPECT_FALSE(bytes.contains(patient.identifier.toUtf8()));
  EXPECT_FALSE(bytes.contains(patient.name.toUtf8()));
  const auto pseudonym = storage::patientPseudonym(*db, patient.id);
  ASSERT_TRUE(pseudonym);
  EXPECT_TRUE(bytes.contains(pseudonym->toUtf8()));
  bool audited = false;
  for (const storage::AuditEntry& e : storage::auditEntries(*db, QStringLiteral("sessions")))
    audited = audited || (e.operation == QLatin1String("EXPORT") &&
                          e.newValues.contains(QStringLiteral("c3d exported")) &&
                          e.newValues.contains(QStringLiteral("\"pseudonymised\":true")));
  EXPECT_TRUE(audited) << "no pseudonymised 'c3d exported' entry";
}

// The OpenSim model: the demo's registration (the simulated malleoli), an open dialog for the
// user's model (the gait2392-style fixture), the save dialog for the copy; the copy differs from
// the model (its joints turned about the measured axes, tested in osim_tests) and the export is
// audited.
TEST_F(ReportExportTest, TheOpenSimModelExportedFromTheSessionMenuIsWrittenAndAudited) {
  QAction* exportOsim = m_window->action(ui::MainWindow::Action::ExportOsim);
  ASSERT_TRUE(exportOsim->isEnabled());
  // The demo registers the simulated patient's malleoli, as the wizard would.
  {
    auto db = openRecords();
    ASSERT_TRUE(db);
    storage::ClinicalRecords records(*db);
    const acquisition::SimulatedDevice device{acquisition::SimulatorOptions{}};
    int registrations = 0;
    for (const storage::Patient& p : records.patients()) {
      for (const storage::Session& s : records.sessionsOfPatient(p.id)) {
        for (const storage::Registration& reg : records.registrationsOfSession(s.id)) {
          ++registrations;
          EXPECT_LT((reg.mmp_mm - device.mmp_base()).norm(), 1e-9);
          EXPECT_LT((reg.mlp_mm - device.mlp_base()).norm(), 1e-9);
        }
      }
    }
    ASSERT_EQ(registrations, 1);
  }
  const QString model = QStringLiteral(TURMELL_TEST_DATA_DIR "/opensim/gait2392-ankle.osim");
  const QString path = m_dir.filePath(QStringLiteral("subject.osim"));
  bool opened = false, saved = false;
  QTimer poll;
  poll.setInterval(50);
  QObject::connect(&poll, &QTimer::timeout, [&] {
    auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
    if (!dialog) return;
    if (!opened && dialog->objectName() == QStringLiteral("osimModelDialog")) {
      opened = typeAndAccept(dialog, model);
    } else if (opened && !saved && dialog->objectName() == QStringLiteral("reportExportDialog")) {
      saved = typeAndAccept(dialog, path);
      if (saved) poll.stop();
    }
  });
  poll.start();
  exportOsim->trigger();
  ASSERT_TRUE(opened) << "no dialog asked for the model: "
                      << m_window->notice()->text().toStdString();
  ASSERT_TRUE(saved) << "no save dialog was shown";
  ASSERT_TRUE(QTest::qWaitFor([&] { return QFile::exists(path); }, kTimeout_ms))
      << m_window->notice()->text().toStdString();
  EXPECT_TRUE(m_window->notice()->text().startsWith(QStringLiteral("Wrote")))
      << m_window->notice()->text().toStdString();
  QFile in(model), out(path);
  ASSERT_TRUE(in.open(QIODevice::ReadOnly));
  ASSERT_TRUE(out.open(QIODevice::ReadOnly));
  const QByteArray written = out.readAll();
  EXPECT_NE(written, in.readAll());
  EXPECT_TRUE(written.contains("<CustomJoint name=\"ankle_r\">")) << "the model's joints stay";

  auto db = openRecords();
  ASSERT_TRUE(db);
  bool audited = false;
  for (const storage::AuditEntry& e : storage::auditEntries(*db, QStringLiteral("sessions")))
    audited = audited || (e.operation == QLatin1String("EXPORT") &&
                          e.newValues.contains(QStringLiteral("osim exported")));
  EXPECT_TRUE(audited) << "no 'osim exported' entry";
}

// The HL7 FHIR bundle from the same menu: identified for the health record, then pseudonymised
// for research. Both carry the stored result's values; the pseudonymised one has neither the
// patient's name nor the record number in its bytes; both are audited.
TEST_F(ReportExportTest, TheFhirBundlesExportedFromTheSessionMenuCarryTheResult) {
  const std::optional<storage::Result> r = storedResult();
  ASSERT_TRUE(r.has_value());
  ASSERT_TRUE(r->dorsiflexion_deg.has_value());
  const auto readBundle = [](const QString& path) {
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
    return f.readAll();
  };
  // The Observations' values, read from the JSON independently of the exporter.
  const auto observationValues = [](const QByteArray& bytes) {
    std::vector<double> values;
    const QJsonObject bundle = QJsonDocument::fromJson(bytes).object();
    EXPECT_EQ(bundle.value(QStringLiteral("resourceType")).toString(), QStringLiteral("Bundle"));
    for (const QJsonValue& e : bundle.value(QStringLiteral("entry")).toArray()) {
      const QJsonObject resource = e.toObject().value(QStringLiteral("resource")).toObject();
      if (resource.value(QStringLiteral("resourceType")).toString() !=
          QStringLiteral("Observation"))
        continue;
      const QJsonValue q = resource.value(QStringLiteral("valueQuantity"));
      if (q.isObject()) values.push_back(q.toObject().value(QStringLiteral("value")).toDouble());
    }
    return values;
  };

  QAction* identified = m_window->action(ui::MainWindow::Action::ExportFhir);
  ASSERT_TRUE(identified->isEnabled());
  const QString path = m_dir.filePath(QStringLiteral("record.json"));
  answerTheSaveDialog(path, [&] { identified->trigger(); });
  ASSERT_TRUE(QTest::qWaitFor([&] { return QFile::exists(path); }, kTimeout_ms))
      << m_window->notice()->text().toStdString();
  const QByteArray record = readBundle(path);
  EXPECT_TRUE(record.contains("Demo Patient"));
  EXPECT_TRUE(record.contains("DEMO-0001"));
  const std::vector<double> values = observationValues(record);
  EXPECT_TRUE(std::any_of(values.begin(), values.end(),
                          [&](double v) { return std::abs(v - *r->dorsiflexion_deg) < 1e-6; }))
      << "no Observation holds the stored dorsiflexion " << *r->dorsiflexion_deg;
  EXPECT_TRUE(m_window->notice()->text().contains(QString::number(values.size())))
      << m_window->notice()->text().toStdString();

  QAction* pseudonymised = m_window->action(ui::MainWindow::Action::ExportFhirPseudonymised);
  const QString researchPath = m_dir.filePath(QStringLiteral("research.json"));
  answerTheSaveDialog(researchPath, [&] { pseudonymised->trigger(); });
  ASSERT_TRUE(QTest::qWaitFor([&] { return QFile::exists(researchPath); }, kTimeout_ms))
      << m_window->notice()->text().toStdString();
  const QByteArray research = readBundle(researchPath);
  EXPECT_FALSE(research.contains("Demo Patient"));
  EXPECT_FALSE(research.contains("DEMO-0001"));
  EXPECT_TRUE(research.contains("urn:turmell:pseudonym"));
  EXPECT_EQ(observationValues(research), values) << "the same values, without the identity";

  auto db = openRecords();
  ASSERT_TRUE(db);
  int audited = 0;
  for (const storage::AuditEntry& e : storage::auditEntries(*db, QStringLiteral("sessions")))
    audited += e.operation == QLatin1String("EXPORT") &&
                       e.newValues.contains(QStringLiteral("fhir exported"))
                   ? 1
                   : 0;
  EXPECT_EQ(audited, 2) << "one 'fhir exported' entry per bundle";
}

}  // namespace
}  // namespace turmell::app
