#include <gtest/gtest.h>

#include <QJsonArray>
#include <QTemporaryDir>

#include "CliRunner.h"
#include "turmell/kinematics/AnkleModel.h"

namespace turmell::test {
namespace {

Eigen::Vector3d vec3(const QJsonValue& v) {
  const QJsonArray a = v.toArray();
  return {a.at(0).toDouble(), a.at(1).toDouble(), a.at(2).toDouble()};
}

TEST(FkCli, JsonHoldsPointsAndAxes) {
  const CliResult r = runCli({"fk", "--theta1", "10", "--theta2", "-5", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const QJsonObject o = r.json();
  for (const char* key : {"A", "B", "C", "PM"}) {
    ASSERT_TRUE(o.value(QLatin1String(key)).isArray()) << key;
    EXPECT_EQ(o.value(QLatin1String(key)).toArray().size(), 3);
  }
  for (const char* axis : {"tc", "st"}) {
    const QJsonObject a = o.value(QLatin1String(axis)).toObject();
    EXPECT_EQ(a.value("point").toArray().size(), 3) << axis;
    EXPECT_EQ(a.value("direction").toArray().size(), 3) << axis;
    EXPECT_EQ(a.value("plucker").toArray().size(), 6) << axis;
  }
  // Same numbers as the library, to full precision.
  const kinematics::AnkleModel model;
  const auto p = model.platformAt(10.0, -5.0);
  EXPECT_LT((vec3(o.value("PM")) - p.PM).norm(), 1e-9);
  EXPECT_LT((vec3(o.value("C")) - p.C).norm(), 1e-9);
  EXPECT_LT((vec3(o.value("st").toObject().value("point")) - model.stAxisAt(10.0).point_mm).norm(),
            1e-9);
}

TEST(FkCli, NegativeAnglesAndEqualsSyntaxWork) {
  const CliResult a = runCli({"fk", "--theta1", "-12.5", "--theta2", "-3", "--json"});
  const CliResult b = runCli({"fk", "--theta1=-12.5", "--theta2=-3", "--json"});
  ASSERT_EQ(a.exitCode, 0) << a.errLine().toStdString();
  ASSERT_EQ(b.exitCode, 0) << b.errLine().toStdString();
  EXPECT_EQ(a.out, b.out);
}

TEST(FkCli, TextOutputIsReadable) {
  const CliResult r = runCli({"fk", "--theta1", "0", "--theta2", "0"});
  ASSERT_EQ(r.exitCode, 0);
  EXPECT_TRUE(QString::fromUtf8(r.out).contains("PM = (0.0000, 0.0000, -283.5000)"))
      << r.out.toStdString();
}

TEST(FkCli, NonNumericAngleIsAOneLineError) {
  const CliResult r = runCli({"fk", "--theta1", "ten", "--theta2", "0"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_FALSE(r.crashed);
  EXPECT_TRUE(r.out.isEmpty());
  EXPECT_EQ(r.errLine().count('\n'), 0);
  EXPECT_TRUE(r.errLine().contains("--theta1") && r.errLine().contains("ten"))
      << r.errLine().toStdString();
}

TEST(FkCli, MissingAngleIsNamed) {
  const CliResult r = runCli({"fk", "--theta1", "3"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.errLine().contains("--theta2")) << r.errLine().toStdString();
}

TEST(FkCli, InfiniteAngleIsRefused) {
  EXPECT_EQ(runCli({"fk", "--theta1", "inf", "--theta2", "0"}).exitCode, 2);
  EXPECT_EQ(runCli({"fk", "--theta1", "nan", "--theta2", "0"}).exitCode, 2);
}

TEST(FkCli, UnknownOptionIsNamed) {
  const CliResult r = runCli({"fk", "--theta1", "3", "--theta2", "1", "--thetaa", "1"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.errLine().contains("thetaa")) << r.errLine().toStdString();
}

TEST(FkCli, AnthropometryFileChangesTheModel) {
  const CliResult r = runCli({"fk", "--theta1", "0", "--theta2", "0", "--json", "--anthropometry",
                              dataPath("anthropometry/tall.json")});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  EXPECT_NEAR(vec3(r.json().value("PM")).z(), -(0.285 - 0.039) * 1900 / 2 - 0.039 * 1900, 1e-9);
}

TEST(FkCli, BadAnthropometryFilesAreNamedErrors) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString bad = dir.filePath("bad.json");
  QFile f(bad);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write(R"({"height_mm": 1700, "shoe": 42})");
  f.close();
  const CliResult unknown =
      runCli({"fk", "--theta1", "0", "--theta2", "0", "--anthropometry", bad});
  EXPECT_EQ(unknown.exitCode, 1);
  EXPECT_TRUE(unknown.errLine().contains("shoe")) << unknown.errLine().toStdString();

  const CliResult missing = runCli(
      {"fk", "--theta1", "0", "--theta2", "0", "--anthropometry", dir.filePath("none.json")});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_TRUE(missing.errLine().contains("none.json"));

  QFile g(dir.filePath("broken.json"));
  ASSERT_TRUE(g.open(QIODevice::WriteOnly));
  g.write("{\"Q_mm\": ");
  g.close();
  const CliResult broken =
      runCli({"fk", "--theta1", "0", "--theta2", "0", "--anthropometry", g.fileName()});
  EXPECT_EQ(broken.exitCode, 1);
  EXPECT_TRUE(broken.errLine().contains("malformed")) << broken.errLine().toStdString();
}

TEST(Cli, HelpAndVersionWork) {
  const CliResult help = runCli({"--help"});
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_TRUE(QString::fromUtf8(help.out).contains("fk"));
  EXPECT_TRUE(QString::fromUtf8(help.out).contains("workspace"));
  const CliResult fkHelp = runCli({"fk", "--help"});
  EXPECT_EQ(fkHelp.exitCode, 0);
  EXPECT_TRUE(QString::fromUtf8(fkHelp.out).contains("--theta1"));
  EXPECT_TRUE(QString::fromUtf8(fkHelp.out).startsWith("Usage: turmell-cli fk"))
      << fkHelp.out.toStdString();
  EXPECT_EQ(runCli({"--version"}).exitCode, 0);
}

TEST(Cli, UnknownCommandAndNoCommandAreUsageErrors) {
  const CliResult r = runCli({"frobnicate"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.errLine().contains("frobnicate"));
  EXPECT_EQ(runCli({}).exitCode, 2);
}

}  // namespace
}  // namespace turmell::test
