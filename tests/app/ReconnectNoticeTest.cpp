// The path from a serial device disappearing to the notice in the window and back, end to end:
// the window and its controller built as main.cpp builds them (Turmell::gui_app), connected to
// the simulated device's bytes on a socat pseudo-terminal pair that is taken away and brought
// back at the same path (an unplugged Bluetooth/USB device). Skipped without socat.
#include <gtest/gtest.h>

#include <QApplication>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <memory>

#include "AcquisitionTestUtil.h"
#include "PtyDevice.h"
#include "SessionController.h"
#include "turmell/device/DeviceProfile.h"
#include "turmell/storage/DatabaseConfig.h"
#include "turmell/ui/AppSettings.h"
#include "turmell/ui/CaptureView.h"
#include "turmell/ui/ConnectionDialog.h"
#include "turmell/ui/MainWindow.h"
#include "turmell/ui/NoticeBar.h"
#include "turmell/ui/StatusBanner.h"

namespace turmell::app {
namespace {

using acquisition::test::PtyDevice;
using acquisition::test::PtyPair;

// Generous: the machine is shared by several builds.
constexpr int kTimeout_ms = 30000;
// The simulated device streams 200 frames per second; a link that delivers more than half of
// them is streaming.
constexpr double kStreamingRate_hz = 100.0;

class ReconnectNoticeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!PtyPair::available()) GTEST_SKIP() << "socat is not installed";
    ASSERT_TRUE(m_dir.isValid());
    m_pty = std::make_unique<PtyPair>(m_dir.path());
    ASSERT_TRUE(m_pty->start());
    m_device = std::make_unique<PtyDevice>(m_pty->b());
    ASSERT_TRUE(m_device->open(false));

    // As main.cpp: the settings' defaults, a records database, the built-in prototype.
    QString error;
    const auto config = storage::DatabaseConfig::fromString(
        m_dir.filePath(QStringLiteral("records.sqlite")), &error);
    ASSERT_TRUE(config.has_value()) << error.toStdString();
    m_window = std::make_unique<ui::MainWindow>();
    m_controller = std::make_unique<SessionController>(*m_window, ui::AppSettings{}, *config,
                                                       device::defaultDeviceProfile());
    QString message;
    ASSERT_TRUE(m_controller->openRecords(&message)) << message.toStdString();
    m_window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
  }

  void TearDown() override {
    m_controller.reset();
    m_window.reset();
    m_device.reset();
    m_pty.reset();
  }

  // What `turmell --port <pty> --baud 500000` does at start.
  void connectToThePty() {
    ui::ConnectionRequest request;
    request.kind = ui::LinkKind::Device;
    request.port = m_pty->a();
    request.baud = 500000;
    m_controller->connectTo(request);
  }

  bool streaming() const {
    const ui::LinkStatus& s = m_window->linkStatus();
    return s.kind == ui::LinkKind::Device && !s.reconnecting && s.frameRate_hz > kStreamingRate_hz;
  }
  QString notice() const { return m_window->notice()->text(); }
  QString banner() const { return m_window->banner()->linkText(); }

  QTemporaryDir m_dir;
  std::unique_ptr<PtyPair> m_pty;
  std::unique_ptr<PtyDevice> m_device;
  std::unique_ptr<ui::MainWindow> m_window;
  std::unique_ptr<SessionController> m_controller;
};

TEST_F(ReconnectNoticeTest, ALostDeviceIsANonModalNoticeAndTheLinkComesBackByItself) {
  connectToThePty();
  ASSERT_TRUE(QTest::qWaitFor([&] { return streaming(); }, kTimeout_ms)) << banner().toStdString();
  // The banner names the device's port and its frame rate.
  EXPECT_TRUE(banner().contains(m_pty->a())) << banner().toStdString();
  EXPECT_TRUE(banner().contains(QStringLiteral("Hz"))) << banner().toStdString();
  EXPECT_FALSE(notice().contains(QStringLiteral("lost")));

  m_pty->stop();  // the device disappears

  ASSERT_TRUE(
      QTest::qWaitFor([&] { return notice().contains(QStringLiteral("lost")); }, kTimeout_ms))
      << notice().toStdString();
  EXPECT_TRUE(notice().contains(QStringLiteral("reconnecting automatically")))
      << notice().toStdString();
  EXPECT_TRUE(m_window->notice()->isVisible());
  // The banner follows with the link's next status (published every few tens of ms).
  ASSERT_TRUE(QTest::qWaitFor([&] { return m_window->linkStatus().reconnecting; }, kTimeout_ms))
      << banner().toStdString();
  EXPECT_EQ(m_window->linkStatus().kind, ui::LinkKind::Disconnected);
  EXPECT_TRUE(banner().contains(QStringLiteral("reconnecting"))) << banner().toStdString();
  // Nothing modal: the user can go on working while the link recovers.
  EXPECT_EQ(QApplication::activeModalWidget(), nullptr);
  // The window still answers: it switches views and the event loop runs a timer.
  m_window->showView(ui::MainWindow::View::Results);
  bool timerRan = false;
  QTimer::singleShot(0, m_window.get(), [&] { timerRan = true; });
  ASSERT_TRUE(QTest::qWaitFor([&] { return timerRan; }, kTimeout_ms));
  m_window->showView(ui::MainWindow::View::Live);
  // No frames arrive while it is gone: the rate falls to nothing.
  ASSERT_TRUE(
      QTest::qWaitFor([&] { return m_window->linkStatus().frameRate_hz < 1.0; }, kTimeout_ms))
      << m_window->linkStatus().frameRate_hz;
  EXPECT_TRUE(m_window->linkStatus().reconnecting);

  ASSERT_TRUE(m_pty->start());  // plugged in again, at the same path
  ASSERT_TRUE(QTest::qWaitFor([&] { return m_device->open(true); }, kTimeout_ms));

  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return notice() == QStringLiteral("The device link is back."); }, kTimeout_ms))
      << notice().toStdString();
  ASSERT_TRUE(QTest::qWaitFor([&] { return streaming(); }, kTimeout_ms)) << banner().toStdString();
  EXPECT_TRUE(banner().contains(m_pty->a())) << banner().toStdString();
  EXPECT_FALSE(banner().contains(QStringLiteral("reconnecting"))) << banner().toStdString();
  EXPECT_EQ(QApplication::activeModalWidget(), nullptr);
}

TEST_F(ReconnectNoticeTest, ATrialBeingRecordedWhenTheDeviceDisappearsIsInterrupted) {
  // One flexion and one inversion trial; the device is at rest, so the trigger never ends a
  // manually started trial: it is still recording when the device goes.
  ui::CaptureView* capture = m_window->captureView();
  capture->setPlan(0, 1);
  connectToThePty();
  ASSERT_TRUE(QTest::qWaitFor([&] { return streaming(); }, kTimeout_ms)) << banner().toStdString();
  capture->begin();
  ASSERT_EQ(capture->currentStep(), 0);
  ASSERT_EQ(capture->steps()[0].kind, ui::TrialKind::Flexion);
  // The manual start waits until the link has armed the trial.
  ASSERT_TRUE(QTest::qWaitFor(
      [&] {
        emit capture->manualStartRequested();
        return capture->steps()[0].state == ui::CaptureView::StepState::Recording;
      },
      kTimeout_ms));

  m_pty->stop();  // the device disappears mid-trial

  ASSERT_TRUE(
      QTest::qWaitFor([&] { return notice().contains(QStringLiteral("lost")); }, kTimeout_ms))
      << notice().toStdString();
  // Back to waiting for the same step: the interrupted trial is not kept for acceptance.
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return capture->steps()[0].state == ui::CaptureView::StepState::Waiting; },
      kTimeout_ms));
  EXPECT_EQ(capture->currentStep(), 0);
  EXPECT_EQ(capture->acceptedCount(), 0);
  EXPECT_EQ(QApplication::activeModalWidget(), nullptr);
}

TEST_F(ReconnectNoticeTest, APortThatNeverOpensSaysWhyAndWhichPortIsRetried) {
  // A wrong or absent port is not a lost device: the notice says the port cannot be opened and
  // why, and the banner names the port it keeps retrying.
  const QString missing = m_dir.filePath(QStringLiteral("no-such-port"));
  ui::ConnectionRequest request;
  request.kind = ui::LinkKind::Device;
  request.port = missing;
  request.baud = 500000;
  m_controller->connectTo(request);
  ASSERT_TRUE(QTest::qWaitFor([&] { return notice().contains(QStringLiteral("Cannot open")); },
                              kTimeout_ms))
      << notice().toStdString();
  EXPECT_TRUE(notice().contains(missing)) << notice().toStdString();
  EXPECT_FALSE(notice().contains(QStringLiteral("lost"))) << notice().toStdString();
  ASSERT_TRUE(QTest::qWaitFor([&] { return banner().contains(missing); }, kTimeout_ms))
      << banner().toStdString();
  EXPECT_TRUE(m_window->linkStatus().reconnecting);
  EXPECT_EQ(QApplication::activeModalWidget(), nullptr);
}

}  // namespace
}  // namespace turmell::app
