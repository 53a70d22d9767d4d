#pragma once

#include <array>
#include <cassert>
#include <cstddef>

#include "turmell/device/DeviceProfile.h"

// Exponentially weighted moving average of raw ADC counts (paper §2.5): the firmware filters
// each channel before sending, and replayed raw data must go through the same filter.
namespace turmell::device {

// y_0 = x_0;  y_k = y_{k-1} + α (x_k − y_{k-1}),  0 < α ≤ 1 (α = 1 passes samples through).
class Ewma {
 public:
  explicit Ewma(double alpha = 1.0) : m_alpha(alpha) { assert(alpha > 0.0 && alpha <= 1.0); }

  double alpha() const { return m_alpha; }
  bool primed() const { return m_primed; }
  double value() const { return m_value; }

  // Feeds one sample and returns the filtered value.
  double update(double x) {
    if (!m_primed) {
      m_value = x;
      m_primed = true;
    } else {
      m_value += m_alpha * (x - m_value);
    }
    return m_value;
  }

  // Forgets the history: the next sample starts the filter again.
  void reset() { m_primed = false; }

 private:
  double m_alpha;
  double m_value = 0.0;
  bool m_primed = false;
};

// One filter per wire, in the profile's sensor order.
class WireCountsFilter {
 public:
  explicit WireCountsFilter(double alpha = 1.0) {
    for (Ewma& f : m_filters) f = Ewma(alpha);
  }

  WireCounts update(const WireCounts& raw) {
    WireCounts out;
    for (std::size_t i = 0; i < raw.size(); ++i) out[i] = m_filters[i].update(raw[i]);
    return out;
  }

  void reset() {
    for (Ewma& f : m_filters) f.reset();
  }

 private:
  std::array<Ewma, kSensorCount> m_filters;
};

}  // namespace turmell::device
