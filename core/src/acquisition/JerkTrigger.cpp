#include "turmell/acquisition/JerkTrigger.h"

#include <algorithm>
#include <cmath>

namespace turmell::acquisition {

JerkTrigger::JerkTrigger(JerkTriggerOptions options) : m_options(options) {}

void JerkTrigger::reset() {
  m_primed = false;
  m_points.clear();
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
    const bool wasInTrial = m_primed && m_inTrial;
    m_primed = true;
    m_firstTime_us = t_us;
    m_lastTime_us = t_us;
    m_points.assign(1, Point{t_us, dr});
    m_jerk = 0.0;
    m_inTrial = false;
    return wasInTrial ? TriggerEvent::Discarded : TriggerEvent::None;
  }
  m_lastTime_us = t_us;
  m_points.push_back({t_us, dr});
  const auto window_us = static_cast<std::uint64_t>(m_options.window_ms * 1000.0);
  while (t_us - m_points.front().t_us >= 2 * window_us) m_points.pop_front();
  if (t_us - m_firstTime_us < 2 * window_us - window_us / 10) return TriggerEvent::None;

  // The two windows: (t − 2w, t − w] and (t − w, t].
  Eigen::Vector3d sum[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double time[2] = {0.0, 0.0};
  int n[2] = {0, 0};
  for (const Point& p : m_points) {
    const int w = (t_us - p.t_us < window_us) ? 1 : 0;
    sum[w] += p.dr;
    time[w] += static_cast<double>(p.t_us - m_firstTime_us);
    ++n[w];
  }
  if (n[0] == 0 || n[1] == 0) return TriggerEvent::None;
  const double dt_s = (time[1] / n[1] - time[0] / n[0]) * 1e-6;
  if (dt_s <= 0.0) return TriggerEvent::None;
  m_jerk = (sum[1] / n[1] - sum[0] / n[0]).norm() / dt_s;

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
