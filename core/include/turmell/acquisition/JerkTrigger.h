#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <optional>

// The capture trigger of paper §2.5.1. The relative acceleration dr = IMU2 − IMU1 (g) is constant
// while the platform rests on the base; any relative movement changes it (mostly by turning the
// platform IMU against gravity). The "jerk" is its change between samples, jrk_i = |dr_i −
// dr_{i−1}|, divided here by the sample interval so that the threshold does not depend on the
// rate (g/s). A trial starts when the jerk rises above startThreshold and ends when it has stayed
// below stopThreshold for hold_ms.
//
// The paper ends the capture "when the jerk crosses zero again"; a measured jerk never reaches
// zero (noise) and does reach it in the middle of every reversal of a movement, so a threshold
// with a hold time replaces the zero crossing. And at 200 Hz the change of dr between two samples
// of a slow ankle movement is smaller than the accelerometer noise, so the difference is taken
// between the means of two adjacent windows of window_ms each:
//   jrk = |mean(dr over the last window) − mean(dr over the window before)| / (t̄_last − t̄_before).
// Its noise falls as window^(-3/2); its delay is about one window.
namespace turmell::acquisition {

struct JerkTriggerOptions {
  double startThreshold_gps = 0.15;  // g/s
  double stopThreshold_gps = 0.09;   // g/s (hysteresis: ≤ startThreshold)
  double hold_ms = 600.0;            // below stopThreshold this long ends the trial
  double window_ms = 100.0;          // length of each of the two averaging windows
  double minDuration_ms = 250.0;     // shorter trials are discarded as bumps
};

enum class TriggerEvent { None, Started, Ended, Discarded };

// A detected trial, device clock µs. `end_us` is the last time the jerk was above stopThreshold
// (the end of the movement); `confirmed_us` when the hold time confirmed it.
struct TrialWindow {
  std::uint64_t start_us = 0;
  std::uint64_t end_us = 0;
  std::uint64_t confirmed_us = 0;
  double peakJerk_gps = 0.0;
};

class JerkTrigger {
 public:
  explicit JerkTrigger(JerkTriggerOptions options = {});

  const JerkTriggerOptions& options() const { return m_options; }

  // Feeds one sample (device time µs, accelerations in g). Returns Started when a trial begins,
  // Ended when one has finished (see lastTrial()), Discarded when one was too short.
  TriggerEvent feed(std::uint64_t time_us, const Eigen::Vector3d& imu1_g,
                    const Eigen::Vector3d& imu2_g);

  bool inTrial() const { return m_inTrial; }
  double jerk_gps() const {
    return m_jerk;
  }  // the jerk after the last sample (0 until two
     // windows of samples were seen)
  // Start of the trial in progress.
  std::optional<std::uint64_t> trialStart_us() const;
  // The last trial that ended (or was discarded).
  const TrialWindow& lastTrial() const { return m_last; }

  // Forgets the history (after a gap in the data: a reboot, a reconnect).
  void reset();
  // Ends a trial in progress now (the user stopped the capture); returns it if it was long
  // enough.
  std::optional<TrialWindow> flush();

 private:
  JerkTriggerOptions m_options;
  struct Point {
    std::uint64_t t_us;
    Eigen::Vector3d dr;
  };
  bool m_primed = false;
  std::uint64_t m_firstTime_us = 0;
  std::uint64_t m_lastTime_us = 0;
  std::deque<Point> m_points;  // the last two windows
  double m_jerk = 0.0;
  bool m_inTrial = false;
  std::uint64_t m_lastAbove_us = 0;
  TrialWindow m_current;
  TrialWindow m_last;
};

}  // namespace turmell::acquisition
