#include "turmell/acquisition/RawStreamFile.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QTemporaryDir>
#include <random>

#include "AcquisitionTestUtil.h"
#include "TestPaths.h"
#include "turmell/protocol/Decoder.h"

namespace turmell::acquisition {
namespace {

using test::Bytes;

Bytes readBytes(const QString& path) {
  QFile f(path);
  EXPECT_TRUE(f.open(QIODevice::ReadOnly));
  const QByteArray all = f.readAll();
  return Bytes(all.begin(), all.end());
}

// A small recording: two device chunks, a command and an event.
QString writeSample(const QTemporaryDir& dir) {
  const QString path = dir.filePath(QStringLiteral("r.turmraw"));
  RawStreamWriter w;
  EXPECT_TRUE(w.open(path, QStringLiteral("test device"), 1000).isEmpty());
  EXPECT_TRUE(w.write(RecordKind::DeviceBytes, 2000, Bytes{1, 2, 3, 0}));
  EXPECT_TRUE(w.write(RecordKind::HostBytes, 2500, Bytes{9, 9, 0}));
  EXPECT_TRUE(w.writeEvent(2600, QStringLiteral("state connected")));
  EXPECT_TRUE(w.write(RecordKind::DeviceBytes, 3000, Bytes{4, 5, 0}));
  w.close();
  return path;
}

TEST(RawStreamFile, ReadsBackWhatWasWritten) {
  QTemporaryDir dir;
  const RawStream s = readRawStream(writeSample(dir));
  ASSERT_EQ(s.status, RawStreamStatus::Ok) << s.message.toStdString();
  EXPECT_EQ(s.version, kRawStreamVersion);
  EXPECT_EQ(s.created_us, 1000);
  EXPECT_EQ(s.description, QStringLiteral("test device"));
  ASSERT_EQ(s.records.size(), 4u);
  EXPECT_EQ(s.records[1].kind, RecordKind::HostBytes);
  EXPECT_EQ(s.records[2].kind, RecordKind::Event);
  EXPECT_EQ(QByteArray(reinterpret_cast<const char*>(s.records[2].data.data()),
                       static_cast<qsizetype>(s.records[2].data.size())),
            QByteArray("state connected"));
  EXPECT_EQ(s.records[3].hostTime_us, 3000);
  EXPECT_EQ(s.deviceBytes(), (Bytes{1, 2, 3, 0, 4, 5, 0}));
}

TEST(RawStreamFile, KeepsTheRecordsBeforeACutAtEveryLength) {
  QTemporaryDir dir;
  const Bytes all = readBytes(writeSample(dir));
  const RawStream whole = parseRawStream(all);
  std::size_t headerEnd = 0;
  {
    RawStream empty = parseRawStream(std::span<const std::uint8_t>(all).first(0));
    EXPECT_EQ(empty.status, RawStreamStatus::NotARecording);
  }
  for (std::size_t n = 8; n < all.size(); ++n) {
    const RawStream s = parseRawStream(std::span<const std::uint8_t>(all).first(n));
    if (s.status == RawStreamStatus::BadHeader) {
      headerEnd = n + 1;
      continue;
    }
    // A cut between records reads as a shorter, complete recording.
    if (s.status == RawStreamStatus::Ok) {
      EXPECT_EQ(s.validBytes, n);
    } else {
      ASSERT_EQ(s.status, RawStreamStatus::Truncated) << "cut at " << n;
      EXPECT_LT(s.validBytes, n);
    }
    EXPECT_TRUE(s.usable());
    EXPECT_LT(s.records.size(), whole.records.size());
    // Every record that ends before the cut is there, intact.
    for (std::size_t i = 0; i < s.records.size(); ++i) {
      EXPECT_EQ(s.records[i].data, whole.records[i].data);
    }
  }
  EXPECT_GT(headerEnd, 8u);
}

TEST(RawStreamFile, ReportsDamageAndWrongFilesWithoutCrashing) {
  QTemporaryDir dir;
  const Bytes all = readBytes(writeSample(dir));
  Bytes damaged = all;
  damaged[damaged.size() - 6] ^= 0x10;  // inside the last record
  const RawStream d = parseRawStream(damaged);
  EXPECT_EQ(d.status, RawStreamStatus::Corrupt);
  EXPECT_EQ(d.records.size(), 3u);
  EXPECT_FALSE(d.message.isEmpty());

  Bytes version = all;
  version[8] = 7;
  EXPECT_EQ(parseRawStream(version).status, RawStreamStatus::BadVersion);
  EXPECT_FALSE(parseRawStream(version).usable());

  const Bytes notOne{0x02, 0x10, 0x00, 0x44};
  EXPECT_EQ(parseRawStream(notOne).status, RawStreamStatus::NotARecording);
  EXPECT_EQ(readRawStream(dir.filePath(QStringLiteral("missing"))).status,
            RawStreamStatus::Unreadable);

  // Random damage anywhere never crashes and never yields records past the damage.
  std::mt19937 rng(5);
  for (int trial = 0; trial < 2000; ++trial) {
    Bytes b = all;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < flips; ++k) b[rng() % b.size()] = static_cast<std::uint8_t>(rng());
    if (rng() % 2) b.resize(rng() % b.size());
    const RawStream s = parseRawStream(b);
    EXPECT_LE(s.records.size(), 4u);
  }
}

}  // namespace
}  // namespace turmell::acquisition

namespace turmell::acquisition {
namespace {

// A version-1 recording written when the format was introduced: later builds must read it.
TEST(RawStreamFile, ReadsTheFrozenVersion1Recording) {
  const RawStream s =
      readRawStream(turmell::test::dataPath(QStringLiteral("acquisition/flexion-v1.turmraw")));
  ASSERT_EQ(s.status, RawStreamStatus::Ok) << s.message.toStdString();
  EXPECT_EQ(s.version, 1);
  EXPECT_EQ(s.created_us, 1765584000000000);
  EXPECT_TRUE(s.description.contains(QStringLiteral("frozen test recording")));
  ASSERT_EQ(s.records.size(), 15u);
  EXPECT_EQ(s.records[0].kind, RecordKind::Event);
  protocol::DecoderCounters c;
  protocol::decodeAll(s.deviceBytes(), &c);
  EXPECT_EQ(c.samples, 100u);
  EXPECT_EQ(c.framesBad(), 0u);
}

}  // namespace
}  // namespace turmell::acquisition
