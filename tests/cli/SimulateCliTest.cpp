#include <gtest/gtest.h>

#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>

#include "CliRunner.h"
#include "turmell/acquisition/MovementScript.h"
#include "turmell/protocol/Decoder.h"

namespace turmell::test {
namespace {

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

TEST(SimulateCli, WritesADecodableStreamAndItsTruth) {
  QTemporaryDir dir;
  const QString out = dir.filePath("s.bin"), truth = dir.filePath("s.json");
  const CliResult r = runCli({"simulate", "--trial", "session", "--seconds", "12", "--rate", "100",
                              "--seed", "3", "--noise-mm", "0.1", "--out", out, "--truth", truth});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const QByteArray bytes = readAll(out);
  protocol::DecoderCounters c;
  protocol::decodeAll(
      std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                                    static_cast<std::size_t>(bytes.size())),
      &c);
  EXPECT_EQ(c.samples, 1200u);
  EXPECT_EQ(c.framesBad(), 0u);
  const QJsonObject t = QJsonDocument::fromJson(readAll(truth)).object();
  EXPECT_EQ(t.value("trial").toString(), QStringLiteral("session"));
  EXPECT_EQ(t.value("rate_hz").toInt(), 100);
  EXPECT_EQ(t.value("samples").toArray().size(), 1200);
  const auto script = acquisition::MovementScript::make(acquisition::TrialKind::Session, 12.0);
  const QJsonArray movements = t.value("movements").toArray();
  ASSERT_EQ(movements.size(), static_cast<qsizetype>(script.movements().size()));
  EXPECT_DOUBLE_EQ(movements[0].toObject().value("start_s").toDouble(),
                   script.movements()[0].start_s);
  // The TC axis passes through (0, 0, -50) mm of the base frame.
  const QJsonArray p = t.value("tc_axis").toObject().value("point_mm").toArray();
  const QJsonArray d = t.value("tc_axis").toObject().value("direction").toArray();
  const double s = -p[0].toDouble() / d[0].toDouble();
  EXPECT_NEAR(p[1].toDouble() + s * d[1].toDouble(), 0.0, 1e-6);
  EXPECT_NEAR(p[2].toDouble() + s * d[2].toDouble(), -50.0, 1e-6);
}

TEST(SimulateCli, IsDeterministicForASeed) {
  QTemporaryDir dir;
  for (const char* name : {"a.bin", "b.bin"}) {
    ASSERT_EQ(runCli({"simulate", "--trial", "flexion", "--seconds", "2", "--seed", "9", "--out",
                      dir.filePath(name)})
                  .exitCode,
              0);
  }
  EXPECT_EQ(readAll(dir.filePath("a.bin")), readAll(dir.filePath("b.bin")));
  EXPECT_FALSE(readAll(dir.filePath("a.bin")).isEmpty());
}

TEST(SimulateCli, RejectsBadOptionsWithAUsageError) {
  QTemporaryDir dir;
  const QString out = dir.filePath("x.bin");
  for (const QStringList& args :
       {QStringList{"simulate", "--trial", "walk", "--seconds", "2", "--out", out},
        QStringList{"simulate", "--trial", "neutral", "--out", out},
        QStringList{"simulate", "--trial", "neutral", "--seconds", "2", "--rate", "5", "--out",
                    out},
        QStringList{"simulate", "--trial", "neutral", "--seconds", "x", "--out", out},
        QStringList{"simulate", "--trial", "neutral", "--seconds", "2"}}) {
    const CliResult r = runCli(args);
    EXPECT_EQ(r.exitCode, 2) << args.join(' ').toStdString();
    EXPECT_EQ(r.err.count('\n'), 1) << r.err.toStdString();
  }
  const CliResult r = runCli({"simulate", "--trial", "neutral", "--seconds", "1", "--out",
                              dir.filePath("no/such/dir/x.bin")});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(r.errLine().contains("cannot write"));
}

}  // namespace
}  // namespace turmell::test
