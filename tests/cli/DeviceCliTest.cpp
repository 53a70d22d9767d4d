#include <gtest/gtest.h>

#include <QJsonArray>
#include <QTemporaryDir>

#include "CliRunner.h"
#include "turmell/device/DeviceProfile.h"

namespace turmell::test {
namespace {

Eigen::Vector3d vec3(const QJsonValue& v) {
  const QJsonArray a = v.toArray();
  return {a.at(0).toDouble(), a.at(1).toDouble(), a.at(2).toDouble()};
}

TEST(DeviceCli, ShowJsonHasTheSchemaAndTheLibraryNumbers) {
  const CliResult r = runCli({"device", "show", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const QJsonObject o = r.json();
  const QJsonArray sensors = o.value("sensors").toArray();
  const device::DeviceProfile& p = device::defaultDeviceProfile();
  ASSERT_EQ(sensors.size(), device::kSensorCount);
  for (int i = 0; i < device::kSensorCount; ++i) {
    const QJsonObject s = sensors.at(i).toObject();
    const device::Sensor& expected = p.sensors[static_cast<std::size_t>(i)];
    EXPECT_EQ(s.value("id").toString(), expected.id);
    EXPECT_EQ(s.value("module").toString(), QString(QLatin1Char(expected.module)));
    EXPECT_EQ(s.value("vertex").toString(),
              QString(QLatin1Char(device::vertexName(expected.vertex))));
    EXPECT_LT((vec3(s.value("anchor")) - expected.anchor_base_mm).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(s.value("offset_mm").toDouble(), expected.calibration.offset_mm);
    EXPECT_DOUBLE_EQ(s.value("counts_per_mm").toDouble(), expected.calibration.counts_per_mm);
  }
  const QJsonObject platform = o.value("platform").toObject();
  const kinematics::PlatformPoints home = p.homeVertices_base();
  EXPECT_LT((vec3(platform.value("A")) - home.A).norm(), 1e-9);
  EXPECT_LT((vec3(platform.value("B")) - home.B).norm(), 1e-9);
  EXPECT_LT((vec3(platform.value("C")) - home.C).norm(), 1e-9);
  // The prototype's rest pose, as the issue gives it.
  EXPECT_LT((vec3(platform.value("C")) - Eigen::Vector3d(49.9828, 98.8542, -100)).norm(), 1e-9);
}

TEST(DeviceCli, ShowReadsAProfileFile) {
  const CliResult r =
      runCli({"device", "show", "--json", "--device", dataPath("device/offset-calibrated.json")});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const QJsonObject s0 = r.json().value("sensors").toArray().at(0).toObject();
  EXPECT_DOUBLE_EQ(s0.value("offset_mm").toDouble(), 40.0);
  EXPECT_DOUBLE_EQ(s0.value("counts_per_mm").toDouble(), 4.0);
}

TEST(DeviceCli, ShowTextNamesTheSerial) {
  const CliResult r = runCli({"device", "show"});
  ASSERT_EQ(r.exitCode, 0);
  EXPECT_TRUE(QString::fromUtf8(r.out).contains(device::defaultDeviceProfile().serial));
  EXPECT_TRUE(QString::fromUtf8(r.out).contains("l2M3"));
}

TEST(DeviceCli, InvalidProfileIsAOneLineDataErrorNamingTheField) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  QByteArray json = device::toJson(device::defaultDeviceProfile());
  json.replace("\"l2M2\"", "\"l1M2\"");
  QFile f(dir.filePath("dup.json"));
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write(json);
  f.close();
  const CliResult r = runCli({"device", "show", "--device", f.fileName()});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(r.out.isEmpty());
  EXPECT_EQ(r.errLine().count('\n'), 0);
  EXPECT_TRUE(r.errLine().contains("duplicate") && r.errLine().contains("l1M2"))
      << r.errLine().toStdString();
  const CliResult missing = runCli({"device", "show", "--device", dir.filePath("none.json")});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_TRUE(missing.errLine().contains("none.json"));
}

TEST(DeviceCli, UsageErrors) {
  EXPECT_EQ(runCli({"device"}).exitCode, 2);
  const CliResult r = runCli({"device", "frobnicate"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.errLine().contains("frobnicate"));
  EXPECT_EQ(runCli({"device", "show", "--colour"}).exitCode, 2);
  EXPECT_EQ(runCli({"device", "conditioning", "--step", "0"}).exitCode, 2);
  EXPECT_EQ(runCli({"device", "show", "--help"}).exitCode, 0);
}

TEST(DeviceCli, ConditioningMapCoversTheGrid) {
  const CliResult r = runCli({"device", "conditioning", "--json", "--theta1", "-10:10", "--theta2",
                              "0:0", "--step", "10"});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const QJsonArray cells = r.json().value("cells").toArray();
  ASSERT_EQ(cells.size(), 3);
  for (const QJsonValue& c : cells) {
    const QJsonObject o = c.toObject();
    EXPECT_TRUE(o.value("analytic_valid").toBool());
    EXPECT_TRUE(o.value("lsq_valid").toBool());
    // Least squares never amplifies more than the analytic method's worst case for C.
    EXPECT_LE(o.value("lsq_worst").toArray().at(2).toDouble(),
              o.value("analytic_worst").toArray().at(2).toDouble() + 1e-9);
  }
}

TEST(DeviceCli, NoiseStudyReportsBothMethods) {
  const CliResult r = runCli(
      {"device", "noise", "--json", "--samples", "20", "--theta1", "0:0", "--theta2", "0:0"});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const QJsonObject o = r.json();
  EXPECT_EQ(o.value("samples").toInt(), 20);
  EXPECT_EQ(o.value("analytic_rms_mm").toArray().size(), 3);
  EXPECT_GT(o.value("lsq_rms_mm").toArray().at(0).toDouble(), 0.0);
}

}  // namespace
}  // namespace turmell::test
