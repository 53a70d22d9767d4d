#include <gtest/gtest.h>

#include <QJsonArray>

#include "CliRunner.h"

namespace turmell::test {
namespace {

TEST(WorkspaceCli, JsonReportsThreeModulesAndTheCapacity) {
  const CliResult r = runCli({"workspace", "--theta1-range", "-20:15", "--theta2-range", "-10:25",
                              "--step", "5", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const QJsonObject o = r.json();
  EXPECT_NEAR(o.value("capacity_mm").toDouble(), 477.5, 0.05);
  EXPECT_EQ(o.value("samples").toInt(), 8 * 8);
  const QJsonArray modules = o.value("modules").toArray();
  ASSERT_EQ(modules.size(), 3);
  QStringList vertices;
  for (const auto& m : modules) {
    vertices << m.toObject().value("vertex").toString();
    EXPECT_GT(m.toObject().value("max_length_mm").toDouble(), 283.5);
    EXPECT_TRUE(m.toObject().value("within_capacity").toBool());
  }
  EXPECT_EQ(vertices, QStringList({"A", "B", "C"}));
}

TEST(WorkspaceCli, BadRangesAreNamed) {
  for (const QString& bad : {QString("10:-10"), QString("abc"), QString("1:"), QString("-200:0")}) {
    const CliResult r = runCli({"workspace", "--theta1-range", bad});
    EXPECT_EQ(r.exitCode, 2) << bad.toStdString();
    EXPECT_TRUE(r.errLine().contains("--theta1-range")) << r.errLine().toStdString();
  }
  EXPECT_EQ(runCli({"workspace", "--step", "0"}).exitCode, 2);
  EXPECT_EQ(runCli({"workspace", "--step", "-1"}).exitCode, 2);
}

TEST(WorkspaceCli, HugeGridIsRefusedNotHung) {
  const CliResult r = runCli(
      {"workspace", "--theta1-range", "-180:180", "--theta2-range", "-180:180", "--step", "0.01"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.errLine().contains("--step")) << r.errLine().toStdString();
}

}  // namespace
}  // namespace turmell::test
