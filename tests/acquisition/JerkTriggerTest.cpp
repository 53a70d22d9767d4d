#include "turmell/acquisition/JerkTrigger.h"

#include <gtest/gtest.h>

#include "turmell/acquisition/Pipeline.h"
#include "turmell/acquisition/SimulatedDevice.h"

namespace turmell::acquisition {
namespace {

struct Detected {
  std::vector<TrialWindow> trials;
  int discarded = 0;
};

// Runs a simulated session through the pipeline and the trigger; times in simulation seconds
// (one boot: the device clock started with the simulation).
Detected detect(const SimulatorOptions& o, double seconds, JerkTriggerOptions t = {}) {
  const SimulatedRecording r = simulateRecording(o, seconds);
  PipelineOptions po;
  po.pose = PoseMethod::None;
  Pipeline p(o.profile, po);
  PipelineOutput out;
  p.feed(r.bytes, 0, out);
  JerkTrigger trigger(t);
  Detected d;
  for (const Sample& s : out.samples) {
    const TriggerEvent e = trigger.feed(s.deviceTime_us, s.accel_g[0], s.accel_g[1]);
    if (e == TriggerEvent::Ended) d.trials.push_back(trigger.lastTrial());
    if (e == TriggerEvent::Discarded) ++d.discarded;
  }
  if (auto last = trigger.flush()) d.trials.push_back(*last);
  return d;
}

// Each true movement is found once, starting a little after it starts and ending a little after
// it ends (the trigger smooths and needs the movement to build up).
void expectWindowsMatch(const Detected& d, const std::vector<MovementWindow>& truth) {
  ASSERT_EQ(d.trials.size(), truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double start = d.trials[i].start_us * 1e-6;
    const double end = d.trials[i].end_us * 1e-6;
    EXPECT_GE(start, truth[i].start_s - 0.05) << truth[i].label.toStdString();
    EXPECT_LE(start, truth[i].start_s + 0.4) << truth[i].label.toStdString();
    EXPECT_GE(end, truth[i].end_s - 0.4) << truth[i].label.toStdString();
    EXPECT_LE(end, truth[i].end_s + 0.15) << truth[i].label.toStdString();
    // Confirmation comes one hold time after the end.
    EXPECT_GE(d.trials[i].confirmed_us - d.trials[i].end_us,
              static_cast<std::uint64_t>(JerkTriggerOptions{}.hold_ms * 1000.0));
  }
}

TEST(JerkTrigger, FindsEveryMovementOfASimulatedSession) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    SimulatorOptions o;
    o.trial = TrialKind::Session;
    o.seed = seed;
    const double seconds = 30.0;
    const Detected d = detect(o, seconds);
    expectWindowsMatch(d, MovementScript::make(o.trial, seconds, o.script).movements());
  }
}

TEST(JerkTrigger, FindsFlexionAndInversionTrials) {
  for (TrialKind k : {TrialKind::Flexion, TrialKind::Inversion, TrialKind::Coupled}) {
    SimulatorOptions o;
    o.trial = k;
    const Detected d = detect(o, 14.0);
    expectWindowsMatch(d, MovementScript::make(k, 14.0, o.script).movements());
  }
}

TEST(JerkTrigger, StaysQuietWhileTheFootRests) {
  SimulatorOptions o;
  o.trial = TrialKind::Neutral;
  o.accelNoise_g = 0.006;  // 1.5 times the default noise
  const Detected d = detect(o, 30.0);
  EXPECT_TRUE(d.trials.empty());
  EXPECT_EQ(d.discarded, 0);
}

TEST(JerkTrigger, AHigherThresholdMissesSmallMovements) {
  SimulatorOptions o;
  o.trial = TrialKind::Flexion;
  o.script.flexionAmplitude_deg = 8.0;
  JerkTriggerOptions t;
  t.startThreshold_gps = 1.0;
  t.stopThreshold_gps = 0.5;
  EXPECT_TRUE(detect(o, 14.0, t).trials.empty());
  EXPECT_FALSE(detect(o, 14.0).trials.empty());
}

TEST(JerkTrigger, HoldTimeBridgesTheStopAtEachReversal) {
  SimulatorOptions o;
  o.trial = TrialKind::Flexion;
  JerkTriggerOptions t;
  t.hold_ms = 0.0;  // without it, the turning points split a movement
  t.minDuration_ms = 0.0;
  const Detected split = detect(o, 8.0, t);
  EXPECT_GT(split.trials.size(), 1u);
}

TEST(JerkTrigger, StartsOverWhenTheDeviceClockRestarts) {
  JerkTrigger trigger;
  const Eigen::Vector3d g = Eigen::Vector3d::UnitZ();
  std::uint64_t t = 0;
  for (int i = 0; i < 200; ++i) trigger.feed(t += 5000, g, g);
  // A sharp tilt of the platform IMU starts a trial.
  TriggerEvent e = TriggerEvent::None;
  for (int i = 0; i < 40 && e != TriggerEvent::Started; ++i) {
    const double a = 0.01 * i;
    e = trigger.feed(t += 5000, g, Eigen::Vector3d(std::sin(a), 0, std::cos(a)));
  }
  ASSERT_EQ(e, TriggerEvent::Started);
  EXPECT_TRUE(trigger.inTrial());
  // Reboot: the clock starts at 0 again; the trial in progress is dropped.
  EXPECT_EQ(trigger.feed(5000, g, g), TriggerEvent::Discarded);
  EXPECT_FALSE(trigger.inTrial());
}

}  // namespace
}  // namespace turmell::acquisition
