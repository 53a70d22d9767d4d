// The IMU cross-check as the physiotherapist meets it on the capture screen: the window and its
// controller built as main.cpp builds them, the scripted demo session run in process on the
// simulated device with a slack wire injected into every flexion trial (the simulator knows the
// truth: which wire, when). The screen must name that wire while the trial records and when it
// ends, its Accept button must say that the flagged samples are left out, the accepted step
// must keep saying so, and the clean trials must read clean. Then the stored trials, checked again
// as db check and the analysis check them, must say the same, and everything the window wrote
// must match the audit log. A second run slips the base in every inversion trial: the screen
// must say those samples are turned back by the base's rotation, not left out.
#include <gtest/gtest.h>

#include <QApplication>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "SessionController.h"
#include "turmell/acquisition/SimulatedDevice.h"
#include "turmell/device/DeviceProfile.h"
#include "turmell/session/TrialImuCheck.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/ContentCheck.h"
#include "turmell/storage/Database.h"
#include "turmell/storage/DatabaseConfig.h"
#include "turmell/ui/AppSettings.h"
#include "turmell/ui/CaptureView.h"
#include "turmell/ui/MainWindow.h"
#include "turmell/ui/NoticeBar.h"

namespace turmell::app {
namespace {

constexpr int kDemoTimeout_ms = 300000;  // the whole scripted session, shared machine
constexpr int kSlackWire = 2;            // profile order

struct Seen {
  std::set<QString> recording;  // every text of the IMU row while the trial recorded
  QString review;               // the IMU row when the trial ended
  QString accept;               // the Accept button then
  QString state;                // the state line then
};

// The scripted demo session in a window built as main.cpp builds it, with `fault` injected into
// every trial of `faulted`; what the capture screen showed at each step, and the plan's steps at
// the end.
struct WatchedDemo {
  QTemporaryDir dir;  // the records, records.sqlite
  std::optional<storage::DatabaseConfig> config;
  std::map<int, Seen> seen;
  std::vector<ui::CaptureView::Step> steps;
};

void watchDemo(acquisition::InjectedFault fault, int sensor, ui::TrialKind faulted,
               WatchedDemo* out) {
  ASSERT_TRUE(out->dir.isValid());
  QString error;
  out->config = storage::DatabaseConfig::fromString(
      out->dir.filePath(QStringLiteral("records.sqlite")), &error);
  ASSERT_TRUE(out->config.has_value()) << error.toStdString();
  ui::MainWindow window;
  SessionController controller(window, ui::AppSettings{}, *out->config,
                               device::defaultDeviceProfile());
  QString message;
  ASSERT_TRUE(controller.openRecords(&message)) << message.toStdString();
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  controller.setSimulatedFault(fault, sensor, faulted);

  ui::CaptureView* capture = window.captureView();
  auto* imu = capture->findChild<QLabel*>(QStringLiteral("imuCheck"));
  auto* accept = capture->findChild<QPushButton*>(QStringLiteral("acceptTrial"));
  ASSERT_NE(imu, nullptr);
  ASSERT_NE(accept, nullptr);
  auto* stateLine = capture->findChild<QLabel*>(QStringLiteral("captureState"));
  ASSERT_NE(stateLine, nullptr);

  // What the screen showed, step by step (polled: the demo accepts 400 ms after a trial ends).
  std::map<int, Seen>& seen = out->seen;
  QTimer poll;
  poll.setInterval(20);
  QObject::connect(&poll, &QTimer::timeout, [&] {
    const int step = capture->currentStep();
    if (step < 0 || capture->finished()) return;
    const auto state = capture->steps()[static_cast<std::size_t>(step)].state;
    if (state == ui::CaptureView::StepState::Recording) seen[step].recording.insert(imu->text());
    if (state == ui::CaptureView::StepState::Review && seen[step].review.isEmpty()) {
      seen[step].review = imu->text();
      // TURMELL_IMU_SCREENSHOT=<file.png>: the capture screen of the first faulted trial (one
      // file per fault: <file>-<fault>.png).
      QString shot = qEnvironmentVariable("TURMELL_IMU_SCREENSHOT");
      if (!shot.isEmpty())
        shot.replace(
            QStringLiteral(".png"),
            QStringLiteral("-%1.png").arg(QLatin1String(acquisition::injectedFaultName(fault))));
      // Taken 200 ms on, once the layout has settled around the new texts.
      if (!shot.isEmpty() && imu->text().startsWith(QStringLiteral("✖")) && !QFile::exists(shot))
        QTimer::singleShot(200, &window, [&window, shot] { window.grab().save(shot); });
      seen[step].accept = accept->text();
      seen[step].state = stateLine->text();
    }
  });
  poll.start();

  bool finished = false, ok = false;
  QObject::connect(&controller, &SessionController::demoFinished, &window, [&](bool result) {
    finished = true;
    ok = result;
  });
  controller.runDemo();
  ASSERT_TRUE(QTest::qWaitFor([&] { return finished; }, kDemoTimeout_ms));
  poll.stop();
  ASSERT_TRUE(ok) << window.notice()->text().toStdString();
  out->steps = capture->steps();
}

TEST(ImuCheckOnTheCaptureScreen, NamesTheSlackWireAndReSolvesItsSamplesOnlyWhereItIs) {
  const QString wire = device::defaultDeviceProfile().sensors[kSlackWire].id;
  WatchedDemo demo;
  ASSERT_NO_FATAL_FAILURE(
      watchDemo(acquisition::InjectedFault::Slack, kSlackWire, ui::TrialKind::Flexion, &demo));
  const auto& config = demo.config;
  const std::map<int, Seen>& seen = demo.seen;

  const auto& steps = demo.steps;
  int flexion = 0, clean = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Seen& s = seen.at(static_cast<int>(i));
    const std::string where = "step " + std::to_string(i + 1) + " (" +
                              ui::CaptureView::kindName(steps[i].kind).toStdString() + ")";
    ASSERT_FALSE(s.review.isEmpty()) << where << ": never seen in review";
    EXPECT_EQ(steps[i].state, ui::CaptureView::StepState::Accepted) << where;
    if (steps[i].kind == ui::TrialKind::Flexion) {
      ++flexion;
      // At the end: the wire by its id, what it did, and what the analysis does with its
      // samples: the six other wires replace this one (docs/device.md), so they are re-solved
      // without it rather than left out.
      EXPECT_TRUE(s.review.startsWith(QStringLiteral("✖"))) << where << s.review.toStdString();
      EXPECT_TRUE(s.review.contains(QStringLiteral("wire ") + wire)) << s.review.toStdString();
      EXPECT_TRUE(s.review.contains(QStringLiteral("read short"))) << s.review.toStdString();
      EXPECT_TRUE(s.review.contains(QStringLiteral("re-solved without wire ") + wire))
          << s.review.toStdString();
      EXPECT_FALSE(s.review.contains(QStringLiteral("left out of the analysis")))
          << s.review.toStdString();
      EXPECT_TRUE(s.accept.contains(QStringLiteral("re-solved without wire ") + wire))
          << s.accept.toStdString();
      EXPECT_TRUE(s.state.contains(QStringLiteral("IMUs found a fault on wire ") + wire))
          << s.state.toStdString();
      // While it recorded: the same wire, before the trial ended.
      bool named = false;
      for (const QString& t : s.recording)
        named = named || t.contains(QStringLiteral("wire ") + wire);
      EXPECT_TRUE(named) << where << ": the live check never named wire " << wire.toStdString();
      // The accepted step keeps the fault in the plan.
      EXPECT_TRUE(steps[i].summary.contains(QStringLiteral("IMU fault")))
          << steps[i].summary.toStdString();
    } else {
      ++clean;
      EXPECT_TRUE(s.review.startsWith(QStringLiteral("✔ clean")))
          << where << ": " << s.review.toStdString();
      EXPECT_EQ(QString(s.accept).remove(QLatin1Char('&')), QStringLiteral("Accept trial"))
          << where;
      EXPECT_FALSE(steps[i].summary.contains(QStringLiteral("IMU"))) << where;
    }
  }
  EXPECT_GE(flexion, 1);
  EXPECT_GE(clean, 2);

  // The stored trials, checked again from what the capture stored (as `db check` and the
  // analysis do): the same verdicts. The trigger starts a trial in motion, so this check has no
  // leading rest to measure the gyro biases from and must take the calibration's.
  auto db = storage::Database::open(*config);
  ASSERT_NE(db, nullptr);
  storage::ClinicalRecords records(*db);
  int storedFaulty = 0, storedClean = 0;
  for (const storage::Patient& p : records.patients()) {
    for (const storage::Session& session : records.sessionsOfPatient(p.id)) {
      for (const storage::Trial& t : records.trialsOfSession(session.id)) {
        if (t.status != storage::TrialStatus::Complete) continue;
        const session::StoredTrialCheck check = session::checkStoredTrial(records, t.id);
        ASSERT_TRUE(check.available) << "trial " << t.id << ": " << check.reason.toStdString();
        if (t.kind == storage::TrialKind::Flexion) {
          ++storedFaulty;
          ASSERT_EQ(check.faults.size(), 1u) << "trial " << t.id;
          EXPECT_EQ(check.faults[0].kind, device::ImuFaultKind::WireSlack);
          EXPECT_EQ(check.faults[0].sensor, kSlackWire);
          // The analysis re-solves it without that wire, as the capture screen said.
          EXPECT_EQ(check.repairedWithout, kSlackWire) << "trial " << t.id;
          EXPECT_FALSE(check.repairedPoses.empty()) << "trial " << t.id;
        } else {
          ++storedClean;
          EXPECT_TRUE(check.faults.empty())
              << "trial " << t.id << " (" << storage::toString(t.kind).toStdString()
              << "): " << device::faultKindWord(check.faults[0].kind);
        }
      }
    }
  }
  EXPECT_EQ(storedFaulty, flexion);
  EXPECT_EQ(storedClean, clean);
  // Everything the window wrote matches the audit log, and no write bypassed the application.
  const storage::ContentReport content = storage::checkContent(*db);
  EXPECT_TRUE(content.ok) << content.mismatches.size() << " mismatches, "
                          << content.directSql.size() << " direct SQL changes";
  EXPECT_EQ(content.trialsSealed, storedFaulty + storedClean);
}

// A base that slips in every inversion trial: the screen says the base moved, that the analysis
// turns those samples back by the base's rotation (nothing is left out), and the stored trials
// checked again say the same.
TEST(ImuCheckOnTheCaptureScreen, SaysASlippedBaseIsTurnedBackRatherThanLeftOut) {
  WatchedDemo demo;
  ASSERT_NO_FATAL_FAILURE(
      watchDemo(acquisition::InjectedFault::BaseSlip, -1, ui::TrialKind::Inversion, &demo));
  const auto& config = demo.config;
  int slipped = 0;
  for (std::size_t i = 0; i < demo.steps.size(); ++i) {
    const Seen& s = demo.seen.at(static_cast<int>(i));
    if (demo.steps[i].kind != ui::TrialKind::Inversion) continue;
    ++slipped;
    EXPECT_TRUE(s.review.startsWith(QStringLiteral("✖"))) << s.review.toStdString();
    EXPECT_TRUE(s.review.contains(QStringLiteral("the base moved on the shank")))
        << s.review.toStdString();
    EXPECT_TRUE(s.review.contains(QStringLiteral("turned back by the base's")))
        << s.review.toStdString();
    EXPECT_FALSE(s.review.contains(QStringLiteral("left out"))) << s.review.toStdString();
    EXPECT_TRUE(s.accept.contains(QStringLiteral("turned back by the base's rotation")))
        << s.accept.toStdString();
    EXPECT_TRUE(s.state.contains(QStringLiteral("base slipped on the shank")))
        << s.state.toStdString();
    EXPECT_TRUE(demo.steps[i].summary.contains(QStringLiteral("turned back")))
        << demo.steps[i].summary.toStdString();
  }
  EXPECT_GE(slipped, 1);
  auto db = storage::Database::open(*config);
  ASSERT_NE(db, nullptr);
  storage::ClinicalRecords records(*db);
  int stored = 0;
  for (const storage::Patient& p : records.patients())
    for (const storage::Session& session : records.sessionsOfPatient(p.id))
      for (const storage::Trial& t : records.trialsOfSession(session.id)) {
        if (t.status != storage::TrialStatus::Complete || t.kind != storage::TrialKind::Inversion)
          continue;
        const session::StoredTrialCheck check = session::checkStoredTrial(records, t.id);
        ++stored;
        EXPECT_FALSE(check.reframedPoses.empty())
            << "trial " << t.id << ": " << check.reframeRefused.toStdString();
        EXPECT_TRUE(check.excludedSequences.empty()) << "trial " << t.id;
      }
  EXPECT_EQ(stored, slipped);
}

}  // namespace
}  // namespace turmell::app
