#include <gtest/gtest.h>

#include <QFile>
#include <QTemporaryDir>

#include "AcquisitionTestUtil.h"
#include "turmell/acquisition/DeviceLink.h"
#include "turmell/acquisition/Recorder.h"
#include "turmell/acquisition/ReplayTransport.h"
#include "turmell/acquisition/SimulatedTransport.h"

namespace turmell::acquisition {
namespace {

using test::Bytes;
using test::waitFor;

struct Collected {
  std::vector<Sample> samples;
  std::vector<TrialWindow> trials;
  std::vector<protocol::IdentifyPayload> identities;
  std::vector<protocol::ReplyPayload> replies;
  std::vector<quint16> reboots;
};

void collect(DeviceLink& link, Collected& c) {
  QObject::connect(&link, &DeviceLink::sampleReady,
                   [&c](const Sample& s) { c.samples.push_back(s); });
  QObject::connect(&link, &DeviceLink::trialEnded,
                   [&c](const TrialWindow& t) { c.trials.push_back(t); });
  QObject::connect(&link, &DeviceLink::identified,
                   [&c](const protocol::IdentifyPayload& i) { c.identities.push_back(i); });
  QObject::connect(&link, &DeviceLink::replyReceived,
                   [&c](const protocol::ReplyPayload& r) { c.replies.push_back(r); });
  QObject::connect(&link, &DeviceLink::deviceRebooted, [&c](quint16 b) { c.reboots.push_back(b); });
}

SimulatedTransportOptions fast(double stopAt_s) {
  SimulatedTransportOptions t;
  t.realTime = false;
  t.stopAt_s = stopAt_s;
  return t;
}

TEST(SimulatedTransport, DrivesTheWholePipelineThroughTheDeviceLink) {
  SimulatorOptions o;
  o.trial = TrialKind::Session;
  o.scriptSeconds = 20.0;
  SimulatedTransport transport(o, fast(20.0));
  DeviceLink link(o.profile);
  Collected c;
  collect(link, c);
  link.setTransport(&transport);
  link.startStreaming();  // remembered until the transport connects
  transport.open();
  ASSERT_TRUE(waitFor([&] { return transport.state() == TransportState::Finished; }, 60000));
  ASSERT_FALSE(c.identities.empty());
  EXPECT_EQ(c.identities.back().deviceSerial, o.deviceSerial);
  EXPECT_NEAR(static_cast<double>(c.samples.size()), 20.0 * o.rate_hz, 2.0);
  EXPECT_EQ(link.counters().posesFailed, 0u);
  EXPECT_EQ(link.counters().decoder.framesBad(), 0u);
  EXPECT_EQ(c.trials.size(), transport.device().script().movements().size());
}

TEST(SimulatedTransport, ADisconnectIsAGapAfterWhichTheLinkRestartsStreaming) {
  SimulatorOptions o;
  o.trial = TrialKind::Flexion;
  SimulatedTransportOptions t = fast(6.0);
  t.disconnectAt_s = 2.0;
  t.disconnectFor_s = 1.0;
  SimulatedTransport transport(o, t);
  DeviceLink link(o.profile);
  Collected c;
  collect(link, c);
  std::vector<ConnectionGap> gaps;
  QObject::connect(&transport, &Transport::gapRecorded,
                   [&gaps](ConnectionGap g) { gaps.push_back(g); });
  int errors = 0;
  QObject::connect(&transport, &Transport::errorOccurred, [&errors] { ++errors; });
  std::vector<TransportState> states;
  QObject::connect(&transport, &Transport::stateChanged,
                   [&states](TransportState s) { states.push_back(s); });
  link.setTransport(&transport);
  link.startStreaming();
  transport.open();
  ASSERT_TRUE(waitFor([&] { return transport.state() == TransportState::Finished; }, 60000));
  ASSERT_EQ(gaps.size(), 1u);
  const ConnectionGap gap = gaps[0];
  EXPECT_NEAR((gap.restored_us - gap.lost_us) * 1e-6, 1.0, 0.01);
  EXPECT_EQ(errors, 1);
  EXPECT_NE(std::find(states.begin(), states.end(), TransportState::Reconnecting), states.end());
  ASSERT_EQ(c.reboots.size(), 2u);  // the first boot and the one after the reconnect
  EXPECT_EQ(c.reboots[1], o.firstBootId + 1);
  // Streaming resumed after the reboot: samples of the second boot up to the end.
  const auto second = std::count_if(c.samples.begin(), c.samples.end(),
                                    [&](const Sample& s) { return s.bootId == c.reboots[1]; });
  EXPECT_NEAR(static_cast<double>(second), 3.0 * o.rate_hz, 3.0);
}

TEST(SimulatedTransport, AnswersCommandsSentThroughTheLink) {
  SimulatorOptions o;
  SimulatedTransport transport(o, fast(1.0));
  DeviceLink link(o.profile);
  Collected c;
  collect(link, c);
  std::vector<protocol::StatusPayload> status;
  QObject::connect(&link, &DeviceLink::statusReceived,
                   [&status](const protocol::StatusPayload& p) { status.push_back(p); });
  link.setTransport(&transport);
  transport.open();
  link.setRate(100);
  link.setFilterAlpha(0);  // out of range
  link.requestStatus();
  link.startStreaming();
  ASSERT_TRUE(waitFor([&] { return transport.state() == TransportState::Finished; }, 30000));
  ASSERT_GE(c.replies.size(), 3u);
  EXPECT_EQ(c.replies[0].result, protocol::CommandResult::Ok);
  EXPECT_EQ(c.replies[1].result, protocol::CommandResult::BadArgument);
  ASSERT_GE(status.size(), 2u);  // at boot, and the one asked for
  EXPECT_EQ(status[0].rate_hz, protocol::kDefaultRate_hz);
  EXPECT_EQ(status[1].rate_hz, 100);
  EXPECT_NEAR(static_cast<double>(c.samples.size()), 100.0, 2.0);
}

TEST(SimulatedTransport, RealTimeModeDeliversInSmallChunks) {
  SimulatorOptions o;
  SimulatedTransport transport(o);  // real time
  DeviceLink link(o.profile);
  Collected c;
  collect(link, c);
  int chunks = 0;
  QObject::connect(&transport, &Transport::bytesReceived, [&chunks] { ++chunks; });
  link.setTransport(&transport);
  link.startStreaming();
  transport.open();
  ASSERT_TRUE(waitFor([&] { return c.samples.size() >= 40; }, 20000));
  transport.close();
  EXPECT_EQ(transport.state(), TransportState::Closed);
  EXPECT_GT(chunks, 5);
}

TEST(Recorder, ReplayOfARecordingGivesTheSameSamples) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("session.turmraw"));
  SimulatorOptions o;
  o.trial = TrialKind::Inversion;
  o.faults.corruptProbability = 0.01;
  Collected live;
  {
    SimulatedTransport transport(o, fast(5.0));
    Recorder recorder;
    ASSERT_TRUE(recorder.start(&transport, path).isEmpty());
    DeviceLink link(o.profile);
    collect(link, live);
    link.setTransport(&transport);
    link.startStreaming();
    transport.open();
    ASSERT_TRUE(waitFor([&] { return transport.state() == TransportState::Finished; }, 60000));
    recorder.stop();
  }
  const RawStream s = readRawStream(path);
  ASSERT_EQ(s.status, RawStreamStatus::Ok) << s.message.toStdString();
  EXPECT_TRUE(s.description.startsWith(QStringLiteral("simulated device")));
  const bool hasCommands = std::any_of(s.records.begin(), s.records.end(), [](const RawRecord& r) {
    return r.kind == RecordKind::HostBytes;
  });
  EXPECT_TRUE(hasCommands);

  for (bool realTime : {false, true}) {
    ReplayOptions ro;
    ro.realTime = realTime;
    ro.speed = 20.0;
    ReplayTransport replay(path, ro);
    DeviceLink link(o.profile);
    Collected again;
    collect(link, again);
    link.setTransport(&replay);
    replay.open();
    ASSERT_TRUE(waitFor([&] { return replay.state() == TransportState::Finished; }, 60000));
    ASSERT_EQ(again.samples.size(), live.samples.size());
    for (std::size_t i = 0; i < live.samples.size(); ++i) {
      ASSERT_EQ(again.samples[i].sequence, live.samples[i].sequence);
      ASSERT_EQ(again.samples[i].hostTime_us, live.samples[i].hostTime_us);
      ASSERT_EQ(again.samples[i].lengths_mm, live.samples[i].lengths_mm);
    }
  }
}

TEST(ReplayTransport, PlaysABareByteStreamAndReportsBadFiles) {
  QTemporaryDir dir;
  SimulatorOptions o;
  o.trial = TrialKind::Flexion;
  const SimulatedRecording r = simulateRecording(o, 3.0);
  const QString raw = dir.filePath(QStringLiteral("stream.bin"));
  {
    QFile f(raw);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(test::toQt(r.bytes));
  }
  ReplayTransport replay(raw);
  DeviceLink link(o.profile);
  Collected c;
  collect(link, c);
  link.setTransport(&replay);
  replay.open();
  ASSERT_TRUE(waitFor([&] { return replay.state() == TransportState::Finished; }));
  ASSERT_EQ(c.samples.size(), r.truth.size());
  // Host times follow the device clock of the samples.
  EXPECT_EQ(c.samples.back().hostTime_us - c.samples.front().hostTime_us,
            static_cast<qint64>(c.samples.back().deviceTime_us - c.samples.front().deviceTime_us));
  EXPECT_EQ(c.trials.size(), 1u);  // the trigger ran, and the end of the replay flushed it

  ReplayTransport missing(dir.filePath(QStringLiteral("nope.turmraw")));
  QStringList errors;
  QObject::connect(&missing, &Transport::errorOccurred,
                   [&errors](const QString& m) { errors << m; });
  missing.open();
  EXPECT_EQ(missing.state(), TransportState::Failed);
  ASSERT_EQ(errors.size(), 1);
  EXPECT_TRUE(errors[0].contains(QStringLiteral("cannot read")));

  // A truncated recording still plays what it holds, with a warning.
  const QString cut = dir.filePath(QStringLiteral("cut.turmraw"));
  {
    RawStreamWriter w;
    ASSERT_TRUE(w.open(cut, QStringLiteral("cut"), 0).isEmpty());
    w.write(RecordKind::DeviceBytes, 10, r.bytes);
    w.close();
    QFile f(cut);
    ASSERT_TRUE(f.resize(f.size() - 3));
  }
  ReplayTransport truncated(cut);
  int warnings = 0;
  QObject::connect(&truncated, &Transport::errorOccurred, [&warnings] { ++warnings; });
  truncated.open();
  ASSERT_TRUE(waitFor([&] { return truncated.state() != TransportState::Connected; }));
  EXPECT_EQ(truncated.state(), TransportState::Finished);
  EXPECT_EQ(warnings, 1);
  EXPECT_FALSE(truncated.problem().isEmpty());
}

}  // namespace
}  // namespace turmell::acquisition
