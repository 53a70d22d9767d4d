#include <gtest/gtest.h>

#include <QTemporaryDir>
#include <cmath>

#include "CliRunner.h"
#include "turmell/device/DeviceProfile.h"
#include "turmell/device/Trilateration.h"

namespace turmell::test {
namespace {

const char* kOutputHeader = "A_x,A_y,A_z,B_x,B_y,B_z,C_x,C_y,C_z,status,rms_mm";

QString row(const device::WireLengths& l) {
  QStringList f;
  for (double v : l) f << QString::number(v, 'g', 17);
  return f.join(QLatin1Char(','));
}

QString header() {
  QStringList ids;
  for (const device::Sensor& s : device::defaultDeviceProfile().sensors) ids << s.id;
  return ids.join(QLatin1Char(','));
}

struct Output {
  QStringList header;
  QList<QStringList> rows;
};

Output parse(const QByteArray& out) {
  Output o;
  const QStringList lines = QString::fromUtf8(out).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
  if (lines.isEmpty()) return o;
  o.header = lines.first().split(QLatin1Char(','));
  for (qsizetype i = 1; i < lines.size(); ++i) o.rows << lines[i].split(QLatin1Char(','));
  return o;
}

Eigen::Vector3d vertex(const QStringList& r, int v) {
  return {r[3 * v].toDouble(), r[3 * v + 1].toDouble(), r[3 * v + 2].toDouble()};
}

device::WireLengths homeLengths() {
  const device::DeviceProfile& p = device::defaultDeviceProfile();
  return p.lengthsAt(p.T_base_platform_home);
}

TEST(TrilaterateCli, SolvesRowsLikeTheLibrary) {
  const device::DeviceProfile& p = device::defaultDeviceProfile();
  device::WireLengths tilted =
      p.lengthsAt(Eigen::Translation3d(5, -3, 8) *
                  Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) * p.T_base_platform_home);
  const QString csv = header() + "\n" + row(homeLengths()) + "\n" + row(tilted) + "\n";
  const CliResult r = runCli({"trilaterate", "--input", "-"}, csv.toUtf8());
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const Output o = parse(r.out);
  EXPECT_EQ(o.header.join(','), QLatin1String(kOutputHeader));
  ASSERT_EQ(o.rows.size(), 2);
  const device::AnalyticTrilateration solver(p);
  for (int k = 0; k < 2; ++k) {
    const auto expected = solver.solve(k == 0 ? homeLengths() : tilted);
    ASSERT_EQ(o.rows[k].size(), 11);
    EXPECT_EQ(o.rows[k][9], QLatin1String("ok"));
    EXPECT_LT((vertex(o.rows[k], 0) - expected.vertices_base.A).norm(), 2e-6);
    EXPECT_LT((vertex(o.rows[k], 1) - expected.vertices_base.B).norm(), 2e-6);
    EXPECT_LT((vertex(o.rows[k], 2) - expected.vertices_base.C).norm(), 2e-6);
    EXPECT_LT(o.rows[k][10].toDouble(), 1e-5);
  }
}

TEST(TrilaterateCli, ColumnOrderAndExtraColumnsDoNotMatter) {
  const device::WireLengths l = homeLengths();
  QString csv = "t_s,l2M3,l1M3,l2M2,l1M2,l3M1,l2M1,l1M1\n0.5";
  for (int i = 6; i >= 0; --i)
    csv += "," + QString::number(l[static_cast<std::size_t>(i)], 'g', 17);
  const CliResult r = runCli({"trilaterate", "--input", "-"}, (csv + "\n").toUtf8());
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const Output o = parse(r.out);
  ASSERT_EQ(o.rows.size(), 1);
  EXPECT_EQ(o.rows[0][9], QLatin1String("ok"));
  EXPECT_LT((vertex(o.rows[0], 0) - Eigen::Vector3d(-122.3034, -0.7977, -100)).norm(), 1e-4);
}

TEST(TrilaterateCli, BadRowsGetAStatusAndNeverShiftTheOthers) {
  const device::WireLengths good = homeLengths();
  device::WireLengths far = good;
  far[0] = 20.0;  // A's spheres do not meet
  device::WireLengths outOfRange = good;
  outOfRange[6] = 1000.0;
  QString csv = header() + "\n";
  csv += row(good) + "\n";
  csv += "1,2,three,4,5,6,7\n";
  csv += row(good) + "\n";
  csv += "1,2,3\n";
  csv += row(far) + "\n";
  csv += row(outOfRange) + "\n";
  csv += "nan,1,1,1,1,1,1\n";
  csv += "\n";  // blank lines carry no sample
  csv += row(good) + "\n";
  const CliResult r = runCli({"trilaterate", "--input", "-"}, csv.toUtf8());
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const Output o = parse(r.out);
  ASSERT_EQ(o.rows.size(), 8);
  const QStringList expected = {
      "ok",           "malformed",  "ok", "malformed", "no_intersection_A",
      "out_of_range", "non_finite", "ok"};
  for (int k = 0; k < 8; ++k) {
    ASSERT_EQ(o.rows[k].size(), 11) << k;
    EXPECT_EQ(o.rows[k][9], expected[k]) << k;
    if (expected[k] != QLatin1String("ok")) {
      for (int c = 0; c < 9; ++c) EXPECT_TRUE(o.rows[k][c].isEmpty()) << k;
    }
  }
  EXPECT_EQ(o.rows[0].mid(0, 9), o.rows[7].mid(0, 9));
  EXPECT_FALSE(r.out.contains("nan"));
}

TEST(TrilaterateCli, MalformedHeaderIsAnError) {
  const CliResult missing =
      runCli({"trilaterate", "--input", "-"}, "l1M1,l2M1,l3M1,l1M2,l2M2,l1M3\n1,2,3,4,5,6\n");
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_TRUE(missing.out.isEmpty());
  EXPECT_TRUE(missing.errLine().contains("l2M3")) << missing.errLine().toStdString();
  const CliResult twice = runCli({"trilaterate", "--input", "-"},
                                 (header() + ",l1M1\n" + row(homeLengths()) + ",1\n").toUtf8());
  EXPECT_EQ(twice.exitCode, 1);
  EXPECT_TRUE(twice.errLine().contains("twice")) << twice.errLine().toStdString();
  const CliResult empty = runCli({"trilaterate", "--input", "-"}, "\n\n");
  EXPECT_EQ(empty.exitCode, 1);
  EXPECT_TRUE(empty.errLine().contains("header"));
}

TEST(TrilaterateCli, CountsGoThroughTheCalibration) {
  const auto loaded = device::loadDeviceProfile(dataPath("device/offset-calibrated.json"));
  ASSERT_TRUE(std::holds_alternative<device::DeviceProfile>(loaded));
  const device::DeviceProfile& p = std::get<device::DeviceProfile>(loaded);
  const device::WireLengths l = p.lengthsAt(p.T_base_platform_home);
  const device::WireCounts c = p.countsFromLengths(l);
  const QString csv = header() + "\n" + row(c) + "\n";
  const CliResult r = runCli({"trilaterate", "--counts", "--device",
                              dataPath("device/offset-calibrated.json"), "--input", "-"},
                             csv.toUtf8());
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const Output o = parse(r.out);
  ASSERT_EQ(o.rows.size(), 1);
  EXPECT_EQ(o.rows[0][9], QLatin1String("ok"));
  EXPECT_LT((vertex(o.rows[0], 2) - p.homeVertices_base().C).norm(), 1e-4);
}

TEST(TrilaterateCli, EwmaFiltersReplayedCounts) {
  // A step in the counts: with α = 0.5 the second row is halfway, so it differs from both ends.
  const device::DeviceProfile& p = device::defaultDeviceProfile();
  const device::WireCounts c0 = p.countsFromLengths(homeLengths());
  const device::WireCounts c1 =
      p.countsFromLengths(p.lengthsAt(Eigen::Translation3d(0, 0, -10) * p.T_base_platform_home));
  device::WireCounts mid;
  for (std::size_t i = 0; i < mid.size(); ++i) mid[i] = 0.5 * (c0[i] + c1[i]);
  const QString csv = header() + "\n" + row(c0) + "\n" + row(c1) + "\n";
  const CliResult r =
      runCli({"trilaterate", "--counts", "--ewma", "0.5", "--input", "-"}, csv.toUtf8());
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const Output o = parse(r.out);
  ASSERT_EQ(o.rows.size(), 2);
  const auto expected = device::AnalyticTrilateration(p).solve(p.lengthsFromCounts(mid));
  ASSERT_TRUE(expected.ok());
  EXPECT_LT((vertex(o.rows[1], 0) - expected.vertices_base.A).norm(), 1e-5);
  EXPECT_EQ(runCli({"trilaterate", "--ewma", "0.5", "--input", "-"}, csv.toUtf8()).exitCode, 2);
  EXPECT_EQ(
      runCli({"trilaterate", "--counts", "--ewma", "1.5", "--input", "-"}, csv.toUtf8()).exitCode,
      2);
}

TEST(TrilaterateCli, LeastSquaresReportsTheResidualRms) {
  device::WireLengths noisy = homeLengths();
  noisy[2] += 1.0;  // one inconsistent wire: a rigid platform cannot fit all seven
  const QString csv = header() + "\n" + row(homeLengths()) + "\n" + row(noisy) + "\n";
  const CliResult r = runCli({"trilaterate", "--method", "lsq", "--input", "-"}, csv.toUtf8());
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const Output o = parse(r.out);
  ASSERT_EQ(o.rows.size(), 2);
  EXPECT_EQ(o.rows[0][9], QLatin1String("ok"));
  EXPECT_LT(o.rows[0][10].toDouble(), 1e-5);
  EXPECT_LT((vertex(o.rows[0], 1) - Eigen::Vector3d(50.2512, -100.3357, -100)).norm(), 1e-4);
  EXPECT_EQ(o.rows[1][9], QLatin1String("ok"));
  EXPECT_GT(o.rows[1][10].toDouble(), 1e-3);
}

TEST(TrilaterateCli, UsageErrorsAndMissingFiles) {
  EXPECT_EQ(runCli({"trilaterate"}).exitCode, 2);
  const CliResult method = runCli({"trilaterate", "--method", "magic", "--input", "-"}, "x\n");
  EXPECT_EQ(method.exitCode, 2);
  EXPECT_TRUE(method.errLine().contains("magic"));
  const CliResult missing = runCli({"trilaterate", "--input", "/nonexistent/lengths.csv"});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_TRUE(missing.errLine().contains("/nonexistent/lengths.csv"));
}

TEST(TrilaterateCli, ReadsAFile) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  QFile f(dir.filePath("lengths.csv"));
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write((header() + "\r\n" + row(homeLengths()) + "\r\n").toUtf8());  // CRLF too
  f.close();
  const CliResult r = runCli({"trilaterate", "--input", f.fileName()});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  const Output o = parse(r.out);
  ASSERT_EQ(o.rows.size(), 1);
  EXPECT_EQ(o.rows[0][9], QLatin1String("ok"));
}

}  // namespace
}  // namespace turmell::test
