#include "AvrBoard.h"

#include <Arduino.h>
#include <avr/eeprom.h>
#include <avr/interrupt.h>
#include <util/atomic.h>

#include "SampleTimer.h"
#include "Twi.h"
#include "Uart.h"
#include "turmell/protocol/WireProtocol.h"

namespace {

volatile uint16_t g_ticks = 0;
volatile uint32_t g_tickTime_us = 0;

}  // namespace

ISR(TIMER1_COMPA_vect) {
  ++g_ticks;
  g_tickTime_us = micros();
}

namespace turmell {
namespace firmware {

void AvrBoard::begin(uint32_t baud) {
  uart::begin(baud);
  twi::begin(400000UL);
}

bool AvrBoard::takeTicks(uint16_t* ticks, uint32_t* tickTime_us) {
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    *ticks = g_ticks;
    *tickTime_us = g_tickTime_us;
    g_ticks = 0;
  }
  return *ticks > 0;
}

uint16_t AvrBoard::readAdc(uint8_t channel) { return static_cast<uint16_t>(analogRead(channel)); }

uint16_t AvrBoard::readBattery_mV() {
#ifdef TURMELL_BATTERY_CHANNEL
  const uint32_t counts = static_cast<uint32_t>(analogRead(TURMELL_BATTERY_CHANNEL));
  return static_cast<uint16_t>(counts * 5000UL * TURMELL_BATTERY_DIVIDER / 1023UL);
#else
  return protocol::kBatteryNotWired_mV;
#endif
}

uint32_t AvrBoard::micros() { return ::micros(); }

uint32_t AvrBoard::millis() { return ::millis(); }

bool AvrBoard::i2cWrite(uint8_t address, uint8_t reg, uint8_t value) {
  return twi::writeRegister(address, reg, value);
}

bool AvrBoard::i2cRead(uint8_t address, uint8_t reg, uint8_t* out, uint8_t n) {
  return twi::readRegisters(address, reg, out, n);
}

size_t AvrBoard::txFree() { return uart::txFree(); }

void AvrBoard::txWrite(const uint8_t* data, size_t n) { uart::write(data, n); }

int AvrBoard::rxRead() { return uart::read(); }

uint8_t AvrBoard::eepromRead(uint16_t address) {
  return eeprom_read_byte(reinterpret_cast<const uint8_t*>(address));
}

void AvrBoard::eepromWrite(uint16_t address, uint8_t value) {
  eeprom_update_byte(reinterpret_cast<uint8_t*>(address), value);
}

void AvrBoard::setSampleRate(uint16_t rate_hz) {
  const TimerSetting t = timerSettingFor(rate_hz);
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    TCCR1A = 0;
    TCCR1B = 0;
    TCNT1 = 0;
    OCR1A = t.top;
    // CTC on OCR1A; clock select 2 = /8, 3 = /64.
    TCCR1B = _BV(WGM12) | (t.prescaler == 8 ? _BV(CS11) : (_BV(CS11) | _BV(CS10)));
    TIFR1 = _BV(OCF1A);
    TIMSK1 |= _BV(OCIE1A);
    g_ticks = 0;
  }
}

}  // namespace firmware
}  // namespace turmell
