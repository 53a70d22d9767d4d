#pragma once

#include <stddef.h>
#include <stdint.h>

#include "Board.h"

// The Board over the ATmega2560: Arduino core for analogRead and the clocks; Timer1 for the
// sampling ticks; Uart for the serial link; avr-libc for the EEPROM; Twi for the IMUs.
namespace turmell {
namespace firmware {

class AvrBoard final : public Board {
 public:
  void begin(uint32_t baud);
  // Sampling ticks since the last call and micros() at the latest; false when none.
  bool takeTicks(uint16_t* ticks, uint32_t* tickTime_us);

  uint16_t readAdc(uint8_t channel) override;
  uint16_t readBattery_mV() override;
  uint32_t micros() override;
  uint32_t millis() override;
  bool i2cWrite(uint8_t address, uint8_t reg, uint8_t value) override;
  bool i2cRead(uint8_t address, uint8_t reg, uint8_t* out, uint8_t n) override;
  size_t txFree() override;
  void txWrite(const uint8_t* data, size_t n) override;
  int rxRead() override;
  uint8_t eepromRead(uint16_t address) override;
  void eepromWrite(uint16_t address, uint8_t value) override;
  void setSampleRate(uint16_t rate_hz) override;
};

}  // namespace firmware
}  // namespace turmell
