#pragma once

#include <stdint.h>

#include "turmell/protocol/WireProtocol.h"

namespace turmell {
namespace firmware {

// The paper's EWMA filter of the raw counts (§2.5): y_k = α·x_k + (1 − α)·y_{k−1}, y_0 = x_0,
// in fixed point: state in 1/4096 count, α = alpha_q8 / 256. |x − y| ≤ 1023·4096 < 2^22, so the
// product with alpha_q8 ≤ 2^8 stays below 2^30. The shift rounds toward −∞ (GCC's arithmetic
// shift, on the AVR and on the host alike).
class Ewma {
 public:
  // Filters one raw count (0..1023); returns y_k in 1/64 count, rounded.
  uint16_t update(uint16_t x_counts, uint16_t alpha_q8) {
    const int32_t x = static_cast<int32_t>(x_counts) * kScale;
    if (!m_primed) {
      m_state = x;
      m_primed = true;
    } else {
      m_state += ((x - m_state) * static_cast<int32_t>(alpha_q8)) >> protocol::kAlphaFractionBits;
    }
    return static_cast<uint16_t>((m_state + kHalfOutputStep) >> kOutputShift);
  }

  void reset() { m_primed = false; }

 private:
  static constexpr int32_t kScale = 4096;
  static constexpr int kOutputShift = 12 - protocol::kEwmaFractionBits;
  static constexpr int32_t kHalfOutputStep = 1 << (kOutputShift - 1);
  int32_t m_state = 0;
  bool m_primed = false;
};

}  // namespace firmware
}  // namespace turmell
