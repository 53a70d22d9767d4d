#include <gtest/gtest.h>

#include <QFile>
#include <QTemporaryDir>

#include "CliRunner.h"
#include "turmell/acquisition/RawStreamFile.h"

namespace turmell::test {
namespace {

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeAll(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write(bytes);
}

class DecodeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    m_stream = m_dir.filePath("s.bin");
    ASSERT_EQ(
        runCli({"simulate", "--trial", "flexion", "--seconds", "3", "--out", m_stream}).exitCode,
        0);
    m_bytes = readAll(m_stream);
  }
  QTemporaryDir m_dir;
  QString m_stream;
  QByteArray m_bytes;
};

TEST_F(DecodeCli, CountsACleanStream) {
  const CliResult r = runCli({"decode", m_stream, "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const QJsonObject j = r.json();
  for (const char* key : {"frames_ok", "frames_bad", "bytes_skipped", "seq_gaps"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j.value("samples").toInt(), 600);
  EXPECT_EQ(j.value("frames_bad").toInt(), 0);
  EXPECT_EQ(j.value("bytes_skipped").toInt(), 1);  // the 0x00 the firmware sends at boot
  EXPECT_EQ(j.value("bytes_total").toInt(), m_bytes.size());
  EXPECT_EQ(j.value("format").toString(), QStringLiteral("raw"));
}

TEST_F(DecodeCli, CountsGarbageTruncationAndCorruptionWithoutFailing) {
  QByteArray damaged = QByteArray(37, '\x55') + m_bytes;
  damaged[1000] = static_cast<char>(damaged[1000] ^ 0x21);  // one frame fails its CRC
  damaged.remove(5000, 30);                                 // a frame loses its end
  damaged.chop(20);                                         // the last frame is cut off
  const QString path = m_dir.filePath("damaged.bin");
  writeAll(path, damaged);
  const CliResult r = runCli({"decode", path, "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const QJsonObject j = r.json();
  EXPECT_GE(j.value("frames_bad").toInt(), 3);
  EXPECT_GE(j.value("frames_incomplete").toInt(), 1);
  EXPECT_GE(j.value("bytes_skipped").toInt(), 37);
  EXPECT_GE(j.value("seq_gaps").toInt(), 2);
  EXPECT_GT(j.value("frames_ok").toInt(), 500);
  EXPECT_EQ(j.value("bytes_total").toInt(), damaged.size());
}

TEST_F(DecodeCli, PrintsTheSamplesAsCsv) {
  const CliResult r = runCli({"decode", m_stream, "--csv"});
  ASSERT_EQ(r.exitCode, 0);
  const QList<QByteArray> lines = r.out.trimmed().split('\n');
  ASSERT_EQ(lines.size(), 601);
  const QList<QByteArray> header = lines[0].split(',');
  EXPECT_EQ(header[0], "boot_id");
  EXPECT_EQ(lines[1].split(',').size(), header.size());
  // IMU1 on the resting base reads +1 g along z.
  const int az = static_cast<int>(header.indexOf("imu1_az_g"));
  ASSERT_GE(az, 0);
  EXPECT_NEAR(lines[1].split(',')[az].toDouble(), 1.0, 0.05);
}

TEST_F(DecodeCli, ReadsRecordingsAndSaysWhenOneIsCutShort) {
  const QString path = m_dir.filePath("r.turmraw");
  {
    acquisition::RawStreamWriter w;
    ASSERT_TRUE(w.open(path, "test", 0).isEmpty());
    const auto* p = reinterpret_cast<const std::uint8_t*>(m_bytes.constData());
    const std::size_t half = static_cast<std::size_t>(m_bytes.size() / 2);
    w.write(acquisition::RecordKind::DeviceBytes, 100, {p, half});
    w.write(acquisition::RecordKind::DeviceBytes, 200,
            {p + half, static_cast<std::size_t>(m_bytes.size()) - half});
  }
  CliResult r = runCli({"decode", path, "--json"});
  ASSERT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.json().value("format").toString(), QStringLiteral("recording"));
  EXPECT_EQ(r.json().value("samples").toInt(), 600);
  QByteArray cut = readAll(path);
  cut.chop(10);
  writeAll(path, cut);
  r = runCli({"decode", path, "--json"});
  ASSERT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.json().value("recording").toObject().value("status").toString(),
            QStringLiteral("truncated"));
  EXPECT_NEAR(r.json().value("samples").toInt(), 300, 2);
  r = runCli({"decode", path, "--csv"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_TRUE(r.out.split('\n')[1].split(',')[3] == "100");  // host time of the first record
}

TEST_F(DecodeCli, AnUnreadableFileIsAClearError) {
  CliResult r = runCli({"decode", m_dir.filePath("missing.bin")});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(r.errLine().startsWith("turmell-cli decode: cannot read"));
  EXPECT_EQ(r.err.count('\n'), 1);
  r = runCli({"decode"});
  EXPECT_EQ(r.exitCode, 2);
  r = runCli({"decode", m_stream, "--json", "--csv"});
  EXPECT_EQ(r.exitCode, 2);
}

}  // namespace
}  // namespace turmell::test
