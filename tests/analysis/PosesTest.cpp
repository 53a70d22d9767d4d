#include <gtest/gtest.h>

#include <QFile>

#include "TestPaths.h"
#include "turmell/analysis/Poses.h"
#include "turmell/analysis/Simulator.h"

namespace turmell::analysis {
namespace {

QByteArray rows(const QByteArray& trial, int n, double offset = 0.0) {
  QByteArray out;
  for (int i = 0; i < n; ++i) {
    const double t = offset + i;
    out += trial + ',' + QByteArray::number(t) + ",0,-100,-30," + QByteArray::number(50 + t) +
           ",-100,-30,-50,-100\n";
  }
  return out;
}

QString errorOf(const QByteArray& csv) {
  const auto r = parsePosesCsv(csv);
  return std::holds_alternative<QString>(r) ? std::get<QString>(r) : QString();
}

TEST(PosesCsv, ParsesHeaderCommentsAndTrials) {
  const QByteArray csv = "trial,A_x,A_y,A_z,B_x,B_y,B_z,C_x,C_y,C_z\n# comment\n\n" +
                         rows("neutral", 2) + rows("flexion", 5) + rows("inversion", 6);
  const auto r = parsePosesCsv(csv);
  ASSERT_TRUE(std::holds_alternative<std::vector<LabelledPose>>(r)) << errorOf(csv).toStdString();
  const auto& poses = std::get<std::vector<LabelledPose>>(r);
  ASSERT_EQ(poses.size(), 13u);
  EXPECT_EQ(countByTrial(poses), (std::array<int, 3>{2, 5, 6}));
  EXPECT_EQ(poses[0].sourceLine, 4);
  EXPECT_DOUBLE_EQ(poses[3].points.A.x(), 1.0);
  EXPECT_NEAR(
      (poses[3].points.PM - (poses[3].points.A + poses[3].points.B + poses[3].points.C) / 3.0)
          .norm(),
      0.0, 1e-12);
}

TEST(PosesCsv, RoundTripsThroughText) {
  const QByteArray csv =
      rows("neutral", 1) + rows("flexion", 5, 0.123456789) + rows("inversion", 5);
  const auto first = std::get<std::vector<LabelledPose>>(parsePosesCsv(csv));
  const auto second = std::get<std::vector<LabelledPose>>(parsePosesCsv(posesToCsv(first)));
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].trial, second[i].trial);
    EXPECT_EQ(first[i].points.B, second[i].points.B);
  }
}

TEST(PosesCsv, ErrorsNameTheLine) {
  const QByteArray good = rows("neutral", 1) + rows("flexion", 5) + rows("inversion", 5);
  EXPECT_TRUE(errorOf(good).isEmpty());
  const QString unknown = errorOf(good + "walking,1,2,3,4,5,6,7,8,9\n");
  EXPECT_TRUE(unknown.contains("line 12") && unknown.contains("walking")) << unknown.toStdString();
  const QString shortRow = errorOf(rows("neutral", 1) + "flexion,1,2,3\n");
  EXPECT_TRUE(shortRow.contains("line 2") && shortRow.contains("10")) << shortRow.toStdString();
  const QString notNumber = errorOf(rows("neutral", 1) + "flexion,1,2,x3,4,5,6,7,8,9\n");
  EXPECT_TRUE(notNumber.contains("line 2") && notNumber.contains("A_z") && notNumber.contains("x3"))
      << notNumber.toStdString();
  EXPECT_TRUE(errorOf(rows("neutral", 1) + "flexion,1,2,nan,4,5,6,7,8,9\n").contains("line 2"));
  const QString badHeader = errorOf("trial,Ax,Ay\n" + good);
  EXPECT_TRUE(badHeader.contains("line 1") && badHeader.contains("header"));
  const QString collinear = errorOf(rows("neutral", 1) + "flexion,0,0,0,1,1,1,2,2,2\n");
  EXPECT_TRUE(collinear.contains("line 2") && collinear.contains("collinear"));
}

TEST(PosesCsv, TooFewSamplesNamesTrialAndLines) {
  const QString e = errorOf(rows("neutral", 3) + rows("flexion", 5) + rows("inversion", 2));
  EXPECT_TRUE(e.contains("inversion") && e.contains("9–10")) << e.toStdString();
  const QString none = errorOf(rows("flexion", 5) + rows("inversion", 5));
  EXPECT_TRUE(none.contains("neutral") && none.contains("none")) << none.toStdString();
}

TEST(AnalysisData, StoredSessionIsTheSimulatorOutput) {
  QFile f(test::dataPath("analysis/coupled-session.csv"));
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const auto stored = std::get<std::vector<LabelledPose>>(parsePosesCsv(f.readAll()));
  const auto fresh = simulateTrials(SimulationOptions{}).poses;
  ASSERT_EQ(stored.size(), fresh.size());
  for (std::size_t i = 0; i < stored.size(); ++i) {
    EXPECT_EQ(stored[i].trial, fresh[i].trial);
    EXPECT_LT((stored[i].points.C - fresh[i].points.C).norm(), 1e-9) << i;
  }
}

}  // namespace
}  // namespace turmell::analysis
