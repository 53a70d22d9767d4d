#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QSerialPort>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QThread>
#include <QTimer>

#include "CliRunner.h"
#include "turmell/acquisition/RawStreamFile.h"
#include "turmell/acquisition/SimulatedDevice.h"

namespace turmell::test {
namespace {

bool waitUntil(const std::function<bool()>& done, int timeout_ms) {
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > timeout_ms) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    QThread::msleep(1);
  }
  return true;
}

// `turmell-cli record` on one end of a socat pty pair, the simulated device (answering commands,
// streaming in real time) on the other.
TEST(RecordCli, RecordsTheSimulatedDeviceOnAPseudoTerminal) {
  const QString socat = QStandardPaths::findExecutable("socat");
  if (socat.isEmpty()) GTEST_SKIP() << "socat is not installed";
  QTemporaryDir dir;
  const QString a = dir.filePath("ttyA"), b = dir.filePath("ttyB");
  QProcess pair;
  pair.start(socat, {"pty,raw,echo=0,link=" + a, "pty,raw,echo=0,link=" + b});
  ASSERT_TRUE(pair.waitForStarted());
  ASSERT_TRUE(waitUntil([&] { return QFileInfo::exists(a) && QFileInfo::exists(b); }, 5000));

  acquisition::SimulatedDevice device;
  QSerialPort port;
  port.setPortName(b);
  ASSERT_TRUE(port.open(QIODevice::ReadWrite));
  QObject::connect(&port, &QSerialPort::readyRead, [&] {
    const QByteArray in = port.readAll();
    device.receive({reinterpret_cast<const std::uint8_t*>(in.constData()),
                    static_cast<std::size_t>(in.size())});
  });
  QElapsedTimer clock;
  clock.start();
  QTimer tick;
  QObject::connect(&tick, &QTimer::timeout, [&] {
    const auto bytes = device.advanceTo(static_cast<std::uint64_t>(clock.nsecsElapsed() / 1000));
    if (!bytes.empty()) {
      port.write(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()));
    }
  });
  tick.start(5);

  const QString out = dir.filePath("rec.turmraw");
  QProcess cli;
  cli.start(cliPath(),
            {"record", "--port", a, "--baud", "500000", "--seconds", "1.5", "--out", out});
  ASSERT_TRUE(cli.waitForStarted());
  ASSERT_TRUE(waitUntil([&] { return cli.state() == QProcess::NotRunning; }, 30000));
  tick.stop();
  EXPECT_EQ(cli.exitCode(), 0) << cli.readAllStandardError().toStdString();
  EXPECT_TRUE(cli.readAllStandardOutput().contains("frames ok"));

  const acquisition::RawStream s = acquisition::readRawStream(out);
  ASSERT_EQ(s.status, acquisition::RawStreamStatus::Ok) << s.message.toStdString();
  EXPECT_TRUE(s.description.contains(a));
  EXPECT_TRUE(s.description.contains("500000"));
  const bool sentCommands = std::any_of(s.records.begin(), s.records.end(), [](const auto& r) {
    return r.kind == acquisition::RecordKind::HostBytes;
  });
  EXPECT_TRUE(sentCommands);
  EXPECT_FALSE(device.streaming());  // record stopped the stream at the end

  const CliResult d = runCli({"decode", out, "--json"});
  ASSERT_EQ(d.exitCode, 0);
  EXPECT_GT(d.json().value("samples").toInt(), 150);  // 1.5 s at 200 Hz, after the start
  EXPECT_EQ(d.json().value("frames_bad").toInt(), 0);
  EXPECT_EQ(d.json().value("device_serial").toInt(), 1);
  pair.terminate();
  pair.waitForFinished();
}

TEST(RecordCli, AMissingPortIsAClearError) {
  QTemporaryDir dir;
  const CliResult r = runCli({"record", "--port", dir.filePath("nope"), "--seconds", "1", "--out",
                              dir.filePath("x.turmraw")});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(r.errLine().startsWith("turmell-cli record: cannot open"))
      << r.errLine().toStdString();
  EXPECT_EQ(runCli({"record", "--seconds", "1", "--out", dir.filePath("x")}).exitCode, 2);
  EXPECT_EQ(runCli({"record", "--port", "/dev/null", "--seconds", "-1", "--out", dir.filePath("x")})
                .exitCode,
            2);
}

}  // namespace
}  // namespace turmell::test
