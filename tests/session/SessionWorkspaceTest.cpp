#include <gtest/gtest.h>

#include <QTemporaryDir>

#include "storage/StorageTestSupport.h"
#include "turmell/device/DeviceProfile.h"
#include "turmell/session/DemoSession.h"
#include "turmell/session/DeviceCalibration.h"
#include "turmell/session/SessionWorkspace.h"
#include "turmell/storage/CalibrationInUse.h"

namespace turmell::session {
namespace {

using test::BackendTest;

storage::Trial trial(qint64 id, storage::TrialKind kind, storage::TrialStatus status,
                     qint64 samples = 100) {
  storage::Trial t;
  t.id = id;
  t.kind = kind;
  t.status = status;
  t.sampleCount = samples;
  return t;
}

TEST(CapturePlan, CompleteTrialsFillTheirKindsStepsInStartOrder) {
  using K = storage::TrialKind;
  using S = storage::TrialStatus;
  const std::vector<storage::Trial> trials = {
      trial(1, K::Neutral, S::Complete, 600), trial(2, K::Flexion, S::Rejected),
      trial(3, K::Flexion, S::Complete, 1600), trial(4, K::Inversion, S::Interrupted),
      trial(5, K::Flexion, S::Recording)};
  const std::vector<PlanStep> plan = capturePlan(1, 2, trials);
  ASSERT_EQ(plan.size(), 5u);
  EXPECT_EQ(plan[0].kind, K::Neutral);
  EXPECT_EQ(plan[0].trialId, 1);
  EXPECT_EQ(plan[0].samples, 600);
  EXPECT_EQ(plan[1].kind, K::Flexion);
  EXPECT_EQ(plan[1].repetition, 1);
  EXPECT_EQ(plan[1].trialId, 3);  // the rejected flexion fills nothing
  EXPECT_FALSE(plan[2].trialId);  // flexion 2 still to do
  EXPECT_EQ(plan[2].repetition, 2);
  EXPECT_FALSE(plan[3].trialId);  // an interrupted trial is never counted as done
  EXPECT_FALSE(plan[4].trialId);
}

TEST(CapturePlan, CompleteTrialsBeyondThePlanAreKept) {
  using K = storage::TrialKind;
  using S = storage::TrialStatus;
  const std::vector<PlanStep> plan =
      capturePlan(1, 1, {trial(1, K::Neutral, S::Complete), trial(2, K::Neutral, S::Complete)});
  ASSERT_EQ(plan.size(), 4u);
  EXPECT_EQ(plan[1].kind, K::Neutral);
  EXPECT_EQ(plan[1].repetition, 2);
  EXPECT_EQ(plan[1].trialId, 2);
}

TEST(CapturePlan, AnExcludedTrialFillsNoStep) {
  using K = storage::TrialKind;
  using S = storage::TrialStatus;
  storage::Trial excluded = trial(2, K::Flexion, S::Complete);
  excluded.excluded = true;
  excluded.exclusionReason = QStringLiteral("heel lifted");
  const std::vector<PlanStep> plan =
      capturePlan(1, 1, {trial(1, K::Neutral, S::Complete), excluded});
  ASSERT_EQ(plan.size(), 3u);
  EXPECT_EQ(plan[0].trialId, 1);
  EXPECT_FALSE(plan[1].trialId);
}

TEST(DeviceSerial, TheRecordsKnowADeviceByWhatItAnnounces) {
  EXPECT_EQ(announcedDeviceSerial(1, true), QStringLiteral("SIMULATED-1"));
  EXPECT_EQ(announcedDeviceSerial(4711, false), QStringLiteral("TM-4711"));
  EXPECT_TRUE(announcedDeviceSerial(0, false).isEmpty());
  EXPECT_TRUE(isSimulatedSerial(announcedDeviceSerial(9, true)));
  EXPECT_FALSE(isSimulatedSerial(announcedDeviceSerial(9, false)));
}

class SessionWorkspaceTest : public BackendTest {};

qint64 storeCalibration(storage::ClinicalRecords& records, const QString& serial, int daysAgo) {
  const auto device = records.ensureDevice(serial);
  EXPECT_TRUE(device) << device.error.toStdString();
  storage::Calibration c = storage::calibrationRecord(device::defaultDeviceProfile());
  c.deviceId = device.id;
  c.calibratedAt = QDateTime::currentDateTimeUtc().addDays(-daysAgo);
  const auto w = records.addCalibration(c);
  EXPECT_TRUE(w) << w.error.toStdString();
  return w.id;
}

TEST_P(SessionWorkspaceTest, TheCalibrationInUseIsTheDevicesNewestElseAnotherDevicesIsOnlyShown) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  storage::ClinicalRecords records(*db);
  const QDateTime now = QDateTime::currentDateTimeUtc();
  EXPECT_FALSE(findCalibrationInUse(records, QStringLiteral("TM-1"), now, 30).calibration);

  const qint64 other = storeCalibration(records, QStringLiteral("TM-2"), 1);
  CalibrationChoice c = findCalibrationInUse(records, QStringLiteral("TM-1"), now, 30);
  ASSERT_TRUE(c.calibration);
  EXPECT_EQ(c.calibration->id, other);
  EXPECT_TRUE(c.warning.otherDevice);
  EXPECT_FALSE(c.usable());
  EXPECT_FALSE(c.usableId());

  storeCalibration(records, QStringLiteral("TM-1"), 40);
  const qint64 newest = storeCalibration(records, QStringLiteral("TM-1"), 3);
  c = findCalibrationInUse(records, QStringLiteral("TM-1"), now, 30);
  ASSERT_TRUE(c.usable());
  EXPECT_EQ(c.usableId(), newest);
  EXPECT_EQ(c.calibrationSerial, QStringLiteral("TM-1"));
  EXPECT_FALSE(c.warning.any());
  c = findCalibrationInUse(records, QStringLiteral("TM-1"), now.addDays(40), 30);
  EXPECT_TRUE(c.warning.tooOld);
  EXPECT_TRUE(c.usable());  // too old is warned about, still the one in use
}

// Nothing connected (the GUI at start, asking for the profile's device): a real other device's
// calibration is still warned about; the simulated device's says nothing about a real device
// and is not found; once connected it is found and warned about again.
TEST_P(SessionWorkspaceTest, NothingConnectedLeavesOnlyTheSimulatedDevicesCalibrationAside) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  storage::ClinicalRecords records(*db);
  const QDateTime now = QDateTime::currentDateTimeUtc();
  storeCalibration(records, QStringLiteral("SIMULATED-1"), 1);
  CalibrationChoice c = findCalibrationInUse(records, QStringLiteral("TM-1"), now, 30, false);
  EXPECT_FALSE(c.calibration);
  EXPECT_FALSE(c.warning.any());
  c = findCalibrationInUse(records, QStringLiteral("TM-1"), now, 30, true);
  ASSERT_TRUE(c.calibration);
  EXPECT_TRUE(c.warning.otherDevice);
  // The simulated device itself, connected or not, finds its own.
  EXPECT_TRUE(
      findCalibrationInUse(records, QStringLiteral("SIMULATED-1"), now, 30, false).usable());

  // A real other device's, older than the simulated one's: that is the one warned about.
  const qint64 real = storeCalibration(records, QStringLiteral("TM-2"), 2);
  c = findCalibrationInUse(records, QStringLiteral("TM-1"), now, 30, false);
  ASSERT_TRUE(c.calibration);
  EXPECT_EQ(c.calibration->id, real);
  EXPECT_TRUE(c.warning.otherDevice);
  EXPECT_FALSE(c.usable());
}

TEST_P(SessionWorkspaceTest, HoldsTheWholeSessionWithWhoWhatAndWhichCalibration) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  storage::ClinicalRecords records(*db);
  DemoOptions options;
  options.side = storage::Side::Right;
  options.examinerName = QStringLiteral("Marta Puig");
  const DemoOutcome out = runDemoSession(records, options);
  ASSERT_TRUE(out.ok()) << out.error.toStdString();

  QString error;
  const auto w = loadSessionWorkspace(records, out.sessionId, &error);
  ASSERT_TRUE(w) << error.toStdString();
  EXPECT_EQ(w->session.id, out.sessionId);
  EXPECT_EQ(w->patient.id, out.patientId);
  EXPECT_EQ(w->session.side, storage::Side::Right);
  EXPECT_EQ(w->examiner, QStringLiteral("Marta Puig"));
  EXPECT_EQ(w->deviceSerial, QStringLiteral("SIMULATED-1"));
  EXPECT_TRUE(w->simulated());
  ASSERT_TRUE(w->calibration);
  EXPECT_EQ(w->calibration->id, out.calibrationId);
  // The demo's calibration is the one the rule finds in use for the simulated device.
  EXPECT_EQ(findCalibrationInUse(records, w->deviceSerial, QDateTime::currentDateTimeUtc(), 30)
                .usableId(),
            out.calibrationId);
  ASSERT_TRUE(w->registration);
  EXPECT_EQ(w->registration->id, out.registrationId);
  EXPECT_EQ(w->trials.size(), out.trialIds.size());
  EXPECT_EQ(w->completeTrials(), 5);
  ASSERT_EQ(w->results.size(), 1u);
  ASSERT_TRUE(w->newestResult());
  EXPECT_EQ(w->newestResult()->id, out.resultId);

  EXPECT_FALSE(loadSessionWorkspace(records, out.sessionId + 100, &error));
  EXPECT_TRUE(error.contains(QStringLiteral("does not exist"))) << error.toStdString();
}

// After a crash mid-trial the database marks the trial interrupted on the next open; the offer
// names the newest such trial's patient, side and plan step (its kind's complete trials + 1).
TEST_P(SessionWorkspaceTest, TheResumeOfferNamesThePatientSideAndStepOfTheNewestInterruptedTrial) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  storage::ClinicalRecords records(*db);
  storage::Patient p = test::samplePatient("H-5", "Núria Soler");
  p.id = records.addPatient(p).id;
  storage::Session s;
  s.patientId = p.id;
  s.side = storage::Side::Right;
  s.startedAt = QDateTime::currentDateTimeUtc();
  s.id = records.addSession(s).id;
  const auto begin = [&](storage::TrialKind kind, qint64 at, storage::TrialStatus status) {
    const qint64 id = records.beginTrial(s.id, kind, at).id;
    storage::Trial t = *records.trial(id);
    t.status = status;
    t.endedAt_ms = at + 1000;
    EXPECT_TRUE(records.updateTrial(t));
    return id;
  };
  begin(storage::TrialKind::Neutral, 1000, storage::TrialStatus::Complete);
  begin(storage::TrialKind::Flexion, 3000, storage::TrialStatus::Complete);
  const qint64 older = begin(storage::TrialKind::Neutral, 2000, storage::TrialStatus::Interrupted);
  const qint64 crashed =
      begin(storage::TrialKind::Flexion, 5000, storage::TrialStatus::Interrupted);

  EXPECT_FALSE(resumeOfferFor(records, {}));
  EXPECT_FALSE(resumeOfferFor(records, {987654}));
  const std::optional<ResumeOffer> offer = resumeOfferFor(records, {older, crashed});
  ASSERT_TRUE(offer);
  EXPECT_EQ(offer->trialId, crashed);
  EXPECT_EQ(offer->sessionId, s.id);
  EXPECT_EQ(offer->patientId, p.id);
  EXPECT_EQ(offer->patientName, QStringLiteral("Núria Soler"));
  EXPECT_EQ(offer->side, storage::Side::Right);
  EXPECT_EQ(offer->kind, storage::TrialKind::Flexion);
  EXPECT_EQ(offer->repetition, 2);  // flexion 1 was complete: the crash was in flexion 2
}

TEST_P(SessionWorkspaceTest, RecordsTheEquipmentOnceAndKeepsWhatIsNotGiven) {
  auto db = openOrFail();
  ASSERT_TRUE(db);
  storage::ClinicalRecords records(*db);
  storage::Patient p;
  p.identifier = QStringLiteral("P-1");
  p.name = QStringLiteral("Pau");
  storage::Session s;
  s.patientId = records.addPatient(p).id;
  s.startedAt = QDateTime::currentDateTimeUtc();
  const qint64 id = records.addSession(s).id;
  const qint64 calibration = storeCalibration(records, QStringLiteral("TM-7"), 0);

  ASSERT_TRUE(recordSessionEquipment(records, id, QStringLiteral("Eva"), QStringLiteral("TM-7"),
                                     calibration));
  auto w = loadSessionWorkspace(records, id);
  ASSERT_TRUE(w);
  EXPECT_EQ(w->examiner, QStringLiteral("Eva"));
  EXPECT_EQ(w->deviceSerial, QStringLiteral("TM-7"));
  ASSERT_TRUE(w->calibration);
  EXPECT_EQ(w->calibration->id, calibration);
  EXPECT_FALSE(w->simulated());

  // Nothing given: nothing changes (and nothing is written).
  ASSERT_TRUE(recordSessionEquipment(records, id, {}, {}, std::nullopt));
  w = loadSessionWorkspace(records, id);
  EXPECT_EQ(w->examiner, QStringLiteral("Eva"));
  EXPECT_EQ(w->deviceSerial, QStringLiteral("TM-7"));
  EXPECT_FALSE(recordSessionEquipment(records, id + 50, {}, {}, std::nullopt));
}

TURMELL_BOTH_BACKENDS(SessionWorkspaceTest);

}  // namespace
}  // namespace turmell::session
