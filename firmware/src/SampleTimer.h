#pragma once

#include <stdint.h>

// The ATmega2560's 16-bit Timer1 in CTC mode as the sampling clock (F_CPU = 16 MHz). Shared by
// the AVR board and the host board so that both tick with the same period.
namespace turmell {
namespace firmware {

struct TimerSetting {
  uint16_t prescaler;  // 8 or 64
  uint16_t top;        // OCR1A: the period is (top + 1) × prescaler / 16 MHz
};

constexpr uint32_t kCpuClock_hz = 16000000UL;

inline TimerSetting timerSettingFor(uint16_t rate_hz) {
  // Prescaler 8 (0.5 µs steps) fits 16 bits from 31 Hz up; below, 64 (4 µs steps).
  const uint16_t prescaler = rate_hz >= 31 ? 8 : 64;
  const uint32_t steps = kCpuClock_hz / prescaler / rate_hz;
  TimerSetting t = {prescaler, static_cast<uint16_t>(steps - 1)};
  return t;
}

// The period that setting produces, in nanoseconds.
inline uint32_t tickPeriod_ns(const TimerSetting& t) {
  return (static_cast<uint32_t>(t.top) + 1u) * (t.prescaler * 1000u / 16u);
}

}  // namespace firmware
}  // namespace turmell
