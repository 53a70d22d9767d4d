#include <gtest/gtest.h>

#include <QImage>
#include <QTextDocument>
#include <QUrl>
#include <algorithm>
#include <cmath>

#include "ReportFixture.h"
#include "turmell/report/ReportCharts.h"
#include "turmell/report/ReportData.h"
#include "turmell/report/ReportDocument.h"

namespace turmell::test {
namespace {

using namespace turmell::report;

TEST(ReportData, CarriesTheSessionsNewestStoredResultAndItsContext) {
  DemoDatabase& d = demo();
  QString error;
  const auto data = loadReportData(*d.records, d.right.sessionId, &error);
  ASSERT_TRUE(data) << error.toStdString();
  const auto stored = d.records->result(d.right.resultId);
  ASSERT_TRUE(stored);
  ASSERT_TRUE(data->result);
  EXPECT_EQ(data->result->id, stored->id);
  EXPECT_EQ(data->result->tc.direction, stored->tc.direction);
  EXPECT_EQ(data->result->st.point_mm, stored->st.point_mm);
  EXPECT_EQ(data->result->dorsiflexion_deg, stored->dorsiflexion_deg);
  EXPECT_EQ(data->patient.name, QStringLiteral("José Pérez-Núñez"));
  EXPECT_EQ(data->session.side, storage::Side::Right);
  EXPECT_FALSE(data->examiner.isEmpty());
  EXPECT_FALSE(data->deviceSerial.isEmpty());
  EXPECT_TRUE(data->calibratedAt.has_value());
  EXPECT_EQ(data->trials.size(), d.right.trialIds.size());
}

TEST(ReportData, FindsTheOtherAnklesResultForTheComparison) {
  DemoDatabase& d = demo();
  const auto right = loadReportData(*d.records, d.right.sessionId);
  ASSERT_TRUE(right);
  ASSERT_TRUE(right->otherSide);
  EXPECT_EQ(right->otherSide->session.id, d.left.sessionId);
  EXPECT_EQ(right->otherSide->result.id, d.left.resultId);
}

TEST(ReportData, SolvesEveryUsablePoseWithTheStoredAxes) {
  DemoDatabase& d = demo();
  const auto data = loadReportData(*d.records, d.right.sessionId);
  ASSERT_TRUE(data && data->model);
  std::size_t solved = 0, usable = 0;
  for (const TrialReport& t : data->trials) {
    ASSERT_EQ(t.theta_deg.size(), t.poses.size());
    for (std::size_t i = 0; i < t.poses.size(); ++i) {
      if (t.poses[i].status != storage::PoseStatus::Ok) continue;
      ++usable;
      if (t.theta_deg[i].allFinite()) ++solved;
    }
    // The demo's poses come from the model's own motion: the stored axes explain them to the
    // noise level.
    ASSERT_TRUE(t.modelResidual_mm);
    EXPECT_LT(*t.modelResidual_mm, 3.0);
  }
  EXPECT_GT(usable, 0u);
  EXPECT_EQ(solved, usable);
  // The flexion trials' θ1 reaches the stored dorsiflexion to within a few degrees (the model's
  // neutral platform is the mean neutral pose, not the fitted one).
  double maxTheta1 = -1e9;
  for (const Eigen::Vector2d& a : data->fitAngles_deg()) maxTheta1 = std::max(maxTheta1, a.x());
  EXPECT_NEAR(maxTheta1, *data->result->dorsiflexion_deg, 3.0);
}

TEST(ReportData, JudgesEachTrialsQuality) {
  DemoDatabase& d = demo();
  const auto data = loadReportData(*d.records, d.right.sessionId);
  ASSERT_TRUE(data);
  for (const TrialReport& t : data->trials) {
    EXPECT_GT(t.quality.samples, 0);
    if (t.trial.kind != storage::TrialKind::Neutral) {
      EXPECT_GT(t.quality.rangeCovered_deg, 5.0);
    }
  }
}

TEST(ReportData, NamesAMissingSession) {
  DemoDatabase& d = demo();
  QString error;
  EXPECT_FALSE(loadReportData(*d.records, 987654, &error));
  EXPECT_EQ(error, QStringLiteral("session 987654 does not exist"));
}

TEST(ReportDocument, HoldsItsPicturesAsResourcesAndCitesTheReferenceValues) {
  DemoDatabase& d = demo();
  const auto data = loadReportData(*d.records, d.right.sessionId);
  ASSERT_TRUE(data);
  ReportOptions options;
  options.clinicName = QStringLiteral("Clínica del Tobillo");
  const ReportContent content = buildReport(*data, options);
  std::unique_ptr<QTextDocument> doc(makeDocument(content));
  for (const char* url : {kManifoldUrl, kSnapshotUrl}) {
    const QImage image =
        doc->resource(QTextDocument::ImageResource, QUrl(QLatin1String(url))).value<QImage>();
    EXPECT_FALSE(image.isNull()) << url;
  }
  const QString text = doc->toPlainText();
  EXPECT_TRUE(text.contains(QStringLiteral("Clínica del Tobillo")));
  EXPECT_TRUE(text.contains(QStringLiteral("Norkin")));
  EXPECT_TRUE(text.contains(QStringLiteral("American Academy of Orthopaedic Surgeons")));
  EXPECT_TRUE(text.contains(QStringLiteral("Left and right")));
}

TEST(ReportDocument, SaysWhatAResultOfAnOlderSchemaDidNotStore) {
  // Results stored before schema 5 (and by the desktop application's own analysis) carry the
  // axes, their CIs and the ROM only.
  DemoDatabase& d = demo();
  auto data = loadReportData(*d.records, d.right.sessionId);
  ASSERT_TRUE(data && data->result);
  storage::Result& r = *data->result;
  for (storage::AxisResult* a : {&r.tc, &r.st}) {
    a->plucker.reset();
    a->identifiable.reset();
    a->range_deg.reset();
    a->reason.clear();
  }
  r.dorsiflexionCi95_deg.reset();
  r.solver.reset();
  r.sigma_mm.reset();
  std::unique_ptr<QTextDocument> doc(makeDocument(buildReport(*data, {})));
  const QString text = doc->toPlainText();
  EXPECT_EQ(text.count(QStringLiteral("not assessed")), 2);
  EXPECT_FALSE(text.contains(QStringLiteral("solver")));
  // The Plücker moment is then p × ω of the stored axis.
  const Eigen::Vector3d m = r.tc.point_mm.cross(r.tc.direction.normalized());
  EXPECT_TRUE(text.contains(QStringLiteral("(%1, %2, %3) mm")
                                .arg(QString::number(m.x(), 'f', 1), QString::number(m.y(), 'f', 1),
                                     QString::number(m.z(), 'f', 1))));
}

// Issue 15: an interrupted trial is never rated "acceptable" (it is not analysed), and a trial
// the examiner excluded is listed with its reason. Changed on the loaded data only: the shared
// demo database stays as it is.
TEST(ReportDocument, RatesNoTrialThatIsNotAnalysedAndListsTheExcludedWithTheirReasons) {
  DemoDatabase& d = demo();
  auto data = loadReportData(*d.records, d.right.sessionId);
  ASSERT_TRUE(data && data->trials.size() >= 3);
  TrialReport& interrupted = data->trials[1];
  interrupted.trial.status = storage::TrialStatus::Interrupted;
  interrupted.usedInFit = false;
  ASSERT_TRUE(interrupted.quality.acceptable);  // its samples alone would pass
  TrialReport& excluded = data->trials[2];
  excluded.trial.excluded = true;
  excluded.trial.exclusionReason = QStringLiteral("heel lifted off the platform");
  excluded.usedInFit = false;
  std::unique_ptr<QTextDocument> doc(makeDocument(buildReport(*data, {})));
  const QString text = doc->toPlainText();
  const int acceptedRows = static_cast<int>(
      std::count_if(data->trials.begin(), data->trials.end(),
                    [](const TrialReport& t) { return t.usedInFit && t.quality.acceptable; }));
  EXPECT_EQ(text.count(QStringLiteral("acceptable")), acceptedRows) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("not analysed (excluded)")));
  EXPECT_TRUE(text.contains(QStringLiteral("Excluded by the examiner, with the reason:")));
  EXPECT_TRUE(text.contains(QStringLiteral("3 (")));
  EXPECT_TRUE(text.contains(QStringLiteral("heel lifted off the platform")));
  EXPECT_GE(text.count(QStringLiteral("not analysed")), 2);
}

TEST(ReportDocument, ShowsTheImuCheckTheResultRecordedPerTrialAndUnderTheAxes) {
  DemoDatabase& d = demo();
  auto data = loadReportData(*d.records, d.right.sessionId);
  ASSERT_TRUE(data && data->result && data->trials.size() >= 3);
  // The demo session is clean: every analysed trial checked, nothing left out.
  EXPECT_TRUE(data->imuCheckRecorded);
  for (const TrialReport& t : data->trials) {
    ASSERT_TRUE(t.imuCheck) << t.trial.id;
    EXPECT_TRUE(t.imuCheck->checked);
    EXPECT_TRUE(t.imuCheck->faults.empty());
  }
  std::unique_ptr<QTextDocument> clean(makeDocument(buildReport(*data, {})));
  EXPECT_TRUE(clean->toPlainText().contains(
      QStringLiteral("IMU check: no fault found, no sample left out.")));

  // A slack wire in the second trial and a trial the IMUs could not check.
  session::StoredFault slack;
  slack.fault.kind = device::ImuFaultKind::WireSlack;
  slack.sensorId = QStringLiteral("l2M1");
  slack.first_s = 2.5;
  slack.last_s = 6.0;
  data->trials[1].imuCheck->faults = {slack};
  data->trials[1].imuCheck->excludedSamples = 700;
  data->trials[2].imuCheck->checked = false;
  data->trials[2].imuCheck->reason = QStringLiteral("no IMU data in the trial");
  std::unique_ptr<QTextDocument> faulted(makeDocument(buildReport(*data, {})));
  const QString text = faulted->toPlainText();
  EXPECT_TRUE(text.contains(QStringLiteral("slack wire l2M1; 700 samples left out")))
      << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral(
      "IMU check: trial 2, slack wire l2M1 (2.5–6.0 s); 700 samples left out of the fit.")))
      << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("Not checked by the IMUs and used whole: trials 3.")));
  EXPECT_TRUE(text.contains(QStringLiteral("not checked")));

  // The same slack re-solved without the wire: the cell and the line say so, and what stays out.
  data->trials[1].imuCheck->repairedSamples = 690;
  data->trials[1].imuCheck->repairedWithout = QStringLiteral("l2M1");
  data->trials[1].imuCheck->excludedSamples = 10;
  std::unique_ptr<QTextDocument> repaired(makeDocument(buildReport(*data, {})));
  const QString repairedText = repaired->toPlainText();
  EXPECT_TRUE(repairedText.contains(QStringLiteral(
      "slack wire l2M1; re-solved without wire l2M1 for 690 samples; 10 samples left out")))
      << repairedText.toStdString();
  EXPECT_TRUE(repairedText.contains(
      QStringLiteral("IMU check: trial 2, slack wire l2M1 (2.5–6.0 s); 690 samples re-solved "
                     "without the faulty wire, 10 samples left out of the fit.")))
      << repairedText.toStdString();

  // A faulted trial whose samples look fine is never rated "acceptable" beside its fault.
  EXPECT_TRUE(repairedText.contains(QStringLiteral("IMU fault (see the IMU check)")))
      << repairedText.toStdString();

  // A base slip turned back by the base gyro: nothing left out, and the cell and line say so.
  session::StoredFault slip;
  slip.fault.kind = device::ImuFaultKind::BaseSlip;
  slip.first_s = 2.1;
  slip.last_s = 8.0;
  data->trials[1].imuCheck->faults = {slip};
  data->trials[1].imuCheck->repairedSamples = 0;
  data->trials[1].imuCheck->repairedWithout.clear();
  data->trials[1].imuCheck->excludedSamples = 0;
  data->trials[1].imuCheck->reframedSamples = 1600;
  data->trials[1].imuCheck->slipRotation_deg = 2.98;
  std::unique_ptr<QTextDocument> slipped(makeDocument(buildReport(*data, {})));
  const QString slippedText = slipped->toPlainText();
  EXPECT_TRUE(slippedText.contains(
      QStringLiteral("1600 samples turned back by the base's 3.0° (its shift fitted)")))
      << slippedText.toStdString();
  EXPECT_FALSE(slippedText.contains(QStringLiteral("0 samples left out;")))
      << slippedText.toStdString();
  EXPECT_TRUE(slippedText.contains(QStringLiteral(
      "(2.1–8.0 s); 1600 samples turned back into the base's frame before it slipped (the "
      "slip's shift fitted with the axes), 0 samples left out of the fit.")))
      << slippedText.toStdString();

  // A result stored before the check says so.
  data->imuCheckRecorded = false;
  for (TrialReport& t : data->trials) t.imuCheck.reset();
  std::unique_ptr<QTextDocument> old(makeDocument(buildReport(*data, {})));
  EXPECT_TRUE(
      old->toPlainText().contains(QStringLiteral("IMU check: not recorded with this result")));
}

TEST(ReportCharts, DrawTheTrajectoriesInTheirColours) {
  DemoDatabase& d = demo();
  const auto data = loadReportData(*d.records, d.right.sessionId);
  ASSERT_TRUE(data);
  const ReportText text(Language::English);
  for (const QImage& image : {renderManifoldChart(*data, text, QSize(600, 480)),
                              renderSnapshot(*data, text, QSize(600, 480))}) {
    ASSERT_EQ(image.size(), QSize(600, 480));
    int flexion = 0, inversion = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        const QColor c = image.pixelColor(x, y);
        if (c.red() > 180 && c.green() > 80 && c.green() < 140 && c.blue() < 60) ++flexion;
        if (c.red() < 60 && c.green() > 110 && c.blue() > 60 && c.blue() < 120) ++inversion;
      }
    EXPECT_GT(flexion, 50);
    EXPECT_GT(inversion, 50);
  }
}

}  // namespace
}  // namespace turmell::test
