#include "turmell/acquisition/SerialTransport.h"

#include <gtest/gtest.h>

#include <QTemporaryDir>

#include "AcquisitionTestUtil.h"
#include "PtyDevice.h"
#include "turmell/acquisition/DeviceLink.h"
#include "turmell/acquisition/SimulatedDevice.h"

namespace turmell::acquisition {
namespace {

using test::PtyDevice;
using test::PtyPair;
using test::waitFor;

class SerialTransportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!PtyPair::available()) GTEST_SKIP() << "socat is not installed";
    ASSERT_TRUE(m_dir.isValid());
    m_pty = std::make_unique<PtyPair>(m_dir.path());
    ASSERT_TRUE(m_pty->start());
  }

  QTemporaryDir m_dir;
  std::unique_ptr<PtyPair> m_pty;
};

TEST_F(SerialTransportTest, StreamsFromADeviceOnAPseudoTerminal) {
  PtyDevice dev(m_pty->b());
  ASSERT_TRUE(dev.open(false));
  SerialOptions so;
  so.portPath = m_pty->a();
  so.expectedSerial = dev.device().options().deviceSerial;
  SerialTransport transport(so);
  DeviceLink link(dev.device().options().profile);
  std::vector<Sample> samples;
  QObject::connect(&link, &DeviceLink::sampleReady,
                   [&samples](const Sample& s) { samples.push_back(s); });
  link.setTransport(&transport);
  link.startStreaming();
  transport.open();
  ASSERT_TRUE(waitFor([&] { return transport.state() == TransportState::Connected; }));
  EXPECT_EQ(transport.deviceSerial(), so.expectedSerial);
  ASSERT_TRUE(waitFor([&] { return samples.size() >= 100; }));
  EXPECT_EQ(link.counters().decoder.framesBad(), 0u);
  EXPECT_EQ(link.counters().posesFailed, 0u);
  transport.close();
  EXPECT_EQ(transport.state(), TransportState::Closed);
}

TEST_F(SerialTransportTest, ReconnectsAfterThePortDisappearsAndRecordsTheGap) {
  PtyDevice dev(m_pty->b());
  ASSERT_TRUE(dev.open(false));
  SerialOptions so;
  so.portPath = m_pty->a();
  SerialTransport transport(so);
  DeviceLink link(dev.device().options().profile);
  std::vector<Sample> samples;
  QObject::connect(&link, &DeviceLink::sampleReady,
                   [&samples](const Sample& s) { samples.push_back(s); });
  std::vector<ConnectionGap> gaps;
  QObject::connect(&transport, &Transport::gapRecorded,
                   [&gaps](ConnectionGap g) { gaps.push_back(g); });
  link.setTransport(&transport);
  link.startStreaming();
  transport.open();
  ASSERT_TRUE(waitFor([&] { return samples.size() >= 50; }));
  const std::uint16_t firstBoot = samples.back().bootId;

  m_pty->stop();  // unplugged
  ASSERT_TRUE(waitFor([&] { return transport.state() == TransportState::Reconnecting; }));

  ASSERT_TRUE(m_pty->start());  // plugged in again
  ASSERT_TRUE(waitFor([&] { return dev.open(true); }));
  ASSERT_TRUE(waitFor([&] { return transport.state() == TransportState::Connected; }));
  // The gap arrives as a queued signal from the port's thread, possibly after the state change.
  ASSERT_TRUE(waitFor([&] { return !gaps.empty(); }));
  ASSERT_EQ(gaps.size(), 1u);
  EXPECT_GT(gaps[0].restored_us, gaps[0].lost_us);
  // The link restarted streaming on the new boot.
  ASSERT_TRUE(waitFor([&] {
    return std::count_if(samples.begin(), samples.end(),
                         [&](const Sample& s) { return s.bootId != firstBoot; }) >= 50;
  }));
  EXPECT_EQ(transport.gaps().size(), 1u);
  EXPECT_GE(link.counters().decoder.reboots, 1u);
}

TEST_F(SerialTransportTest, RefusesADeviceWithAnotherSerial) {
  PtyDevice dev(m_pty->b());
  ASSERT_TRUE(dev.open(false));
  SerialOptions so;
  so.portPath = m_pty->a();
  so.expectedSerial = dev.device().options().deviceSerial + 1;
  SerialTransport transport(so);
  QStringList errors;
  QObject::connect(&transport, &Transport::errorOccurred,
                   [&errors](const QString& m) { errors << m; });
  transport.open();
  ASSERT_TRUE(waitFor([&] { return transport.state() == TransportState::Failed; }));
  ASSERT_FALSE(errors.isEmpty());
  EXPECT_TRUE(errors.back().contains(QStringLiteral("not the expected")));
}

TEST(SerialTransport, ReportsAMissingPortOnceAndKeepsTrying) {
  QTemporaryDir dir;
  SerialOptions so;
  so.portPath = dir.filePath(QStringLiteral("no-such-tty"));
  so.retryInterval_ms = 20;
  SerialTransport transport(so);
  QStringList errors;
  QObject::connect(&transport, &Transport::errorOccurred,
                   [&errors](const QString& m) { errors << m; });
  transport.open();
  ASSERT_TRUE(waitFor([&] { return transport.state() == TransportState::Reconnecting; }));
  waitFor([] { return false; }, 300);  // several retries
  ASSERT_EQ(errors.size(), 1);
  EXPECT_TRUE(errors[0].contains(so.portPath));

  so.reconnect = false;
  SerialTransport once(so);
  once.open();
  ASSERT_TRUE(waitFor([&] { return once.state() == TransportState::Failed; }));
  EXPECT_TRUE(transport.description().contains(QString::number(kDefaultBaud)));
}

}  // namespace
}  // namespace turmell::acquisition
