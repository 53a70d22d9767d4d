#include "Twi.h"

#include <avr/io.h>

namespace turmell {
namespace firmware {
namespace twi {

namespace {

// TWSR status codes (ATmega2560 datasheet, table 24-3 and 24-4).
constexpr uint8_t kStart = 0x08;
constexpr uint8_t kRepeatedStart = 0x10;
constexpr uint8_t kAddressWriteAck = 0x18;
constexpr uint8_t kDataWriteAck = 0x28;
constexpr uint8_t kAddressReadAck = 0x40;
constexpr uint8_t kDataReadAck = 0x50;
constexpr uint8_t kDataReadNack = 0x58;

// About 0.4 ms at 16 MHz: a byte at 400 kHz takes 23 µs, at 100 kHz 90 µs.
constexpr uint16_t kSpinLimit = 1000;

bool wait() {
  for (uint16_t i = 0; i < kSpinLimit; ++i) {
    if (TWCR & _BV(TWINT)) return true;
  }
  return false;
}

uint8_t status() { return TWSR & 0xF8; }

void recover() {
  TWCR = 0;
  TWCR = _BV(TWEN);
}

void stop() {
  TWCR = _BV(TWINT) | _BV(TWSTO) | _BV(TWEN);
  for (uint16_t i = 0; i < kSpinLimit && (TWCR & _BV(TWSTO)); ++i) {
  }
}

bool start() {
  TWCR = _BV(TWINT) | _BV(TWSTA) | _BV(TWEN);
  return wait() && (status() == kStart || status() == kRepeatedStart);
}

bool send(uint8_t byte, uint8_t expected) {
  TWDR = byte;
  TWCR = _BV(TWINT) | _BV(TWEN);
  return wait() && status() == expected;
}

bool fail() {
  stop();
  recover();
  return false;
}

}  // namespace

void begin(uint32_t clock_hz) {
  PORTD |= _BV(PD0) | _BV(PD1);  // internal pull-ups on SCL and SDA
  TWSR = 0;                      // prescaler 1
  TWBR = static_cast<uint8_t>((F_CPU / clock_hz - 16) / 2);
  TWCR = _BV(TWEN);
}

bool writeRegister(uint8_t address, uint8_t reg, uint8_t value) {
  if (!start() || !send(static_cast<uint8_t>(address << 1), kAddressWriteAck) ||
      !send(reg, kDataWriteAck) || !send(value, kDataWriteAck)) {
    return fail();
  }
  stop();
  return true;
}

bool readRegisters(uint8_t address, uint8_t reg, uint8_t* out, uint8_t n) {
  if (!start() || !send(static_cast<uint8_t>(address << 1), kAddressWriteAck) ||
      !send(reg, kDataWriteAck) || !start() ||
      !send(static_cast<uint8_t>((address << 1) | 1), kAddressReadAck)) {
    return fail();
  }
  for (uint8_t i = 0; i < n; ++i) {
    const bool last = i + 1 == n;
    TWCR = static_cast<uint8_t>(_BV(TWINT) | _BV(TWEN) | (last ? 0 : _BV(TWEA)));
    if (!wait() || status() != (last ? kDataReadNack : kDataReadAck)) return fail();
    out[i] = TWDR;
  }
  stop();
  return true;
}

}  // namespace twi
}  // namespace firmware
}  // namespace turmell
