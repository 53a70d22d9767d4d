#include "turmell/acquisition/JerkTrigger.h"

#include <algorithm>
#include <cmath>

namespace turmell::acquisition {

namespace {

// EWMA weight of one step dt for time constant tau (1: no smoothing).
double weight(double dt_ms, double tau_ms) {
  if (tau_ms <= 0.0) return 1.0;
  return 1.0 - std::exp(-dt_ms / tau_ms);
}

}  // namespace

JerkTrigger::JerkTrigger(JerkTriggerOptions options) : m_options(options) {}

void JerkTrigger::reset() {
  m_primed = false;
  m_inTrial = false;
  m_jerk = 0.0;
}

std::optional<std::uint64_t> JerkTrigger::trialStart_us() const {
  if (!m_inTrial) return std::nullopt;
  return m_current.start_us;
}

std::optional<TrialWindow> JerkTrigger::flush() {
  if (!m_inTrial) return std::nullopt;
  m_inTrial = false;
  m_current.end_us = m_lastTime_us;
  m_current.confirmed_us = m_lastTime_us;
  m_last = m_current;
  if ((m_current.end_us - m_current.start_us) * 1e-3 < m_options.minDuration_ms) {
    return std::nullopt;
  }
  return m_current;
}

TriggerEvent JerkTrigger::feed(std::uint64_t t_us, const Eigen::Vector3d& imu1_g,
                               const Eigen::Vector3d& imu2_g) {
  const Eigen::Vector3d dr = imu2_g - imu1_g;
  if (!m_primed || t_us <= m_lastTime_us) {
    // First sample, or time went backwards (a new boot): start over.
    const bool wasPrimed = m_primed;
    m_primed = true;
    m_firstTime_us = t_us;
    m_lastTime_us = t_us;
    m_dr = dr;
    m_jerk = 0.0;
    if (wasPrimed && m_inTrial) {
      m_inTrial = false;
      return TriggerEvent::Discarded;
    }
    return TriggerEvent::None;
  }
  const double dt_ms = (t_us - m_lastTime_us) * 1e-3;
  m_lastTime_us = t_us;
  const double w = weight(dt_ms, m_options.smoothing_ms);
  const Eigen::Vector3d previous = m_dr;
  m_dr += w * (dr - m_dr);
  const double jerk = (m_dr - previous).norm() / (dt_ms * 1e-3);
  m_jerk += w * (jerk - m_jerk);

  if ((t_us - m_firstTime_us) * 1e-3 < m_options.settle_ms) return TriggerEvent::None;

  if (!m_inTrial) {
    if (m_jerk > m_options.startThreshold_gps) {
      m_inTrial = true;
      m_current = TrialWindow{};
      m_current.start_us = t_us;
      m_current.peakJerk_gps = m_jerk;
      m_lastAbove_us = t_us;
      return TriggerEvent::Started;
    }
    return TriggerEvent::None;
  }
  m_current.peakJerk_gps = std::max(m_current.peakJerk_gps, m_jerk);
  if (m_jerk > m_options.stopThreshold_gps) {
    m_lastAbove_us = t_us;
    return TriggerEvent::None;
  }
  if ((t_us - m_lastAbove_us) * 1e-3 < m_options.hold_ms) return TriggerEvent::None;
  m_inTrial = false;
  m_current.end_us = m_lastAbove_us;
  m_current.confirmed_us = t_us;
  m_last = m_current;
  if ((m_current.end_us - m_current.start_us) * 1e-3 < m_options.minDuration_ms) {
    return TriggerEvent::Discarded;
  }
  return TriggerEvent::Ended;
}

}  // namespace turmell::acquisition
