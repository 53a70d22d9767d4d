#pragma once

#include <stddef.h>
#include <stdint.h>

// What the firmware logic needs from the hardware. The AVR build implements it over the
// ATmega2560's registers (firmware/avr/AvrBoard.h), the host build over plain memory
// (firmware/host/HostBoard.h) so that the same logic runs in tests and in the simulator.
namespace turmell {
namespace firmware {

class Board {
 public:
  // 10-bit conversion of analog input `channel` (0..6), 0..1023.
  virtual uint16_t readAdc(uint8_t channel) = 0;
  // Battery voltage in mV, or protocol::kBatteryNotWired_mV.
  virtual uint16_t readBattery_mV() = 0;
  // Free-running clocks since reset.
  virtual uint32_t micros() = 0;
  virtual uint32_t millis() = 0;

  // I²C master. false on a missing acknowledge or a bus timeout.
  virtual bool i2cWrite(uint8_t address, uint8_t reg, uint8_t value) = 0;
  virtual bool i2cRead(uint8_t address, uint8_t reg, uint8_t* out, uint8_t n) = 0;

  // Serial link. txFree(): bytes that txWrite() accepts without blocking.
  virtual size_t txFree() = 0;
  virtual void txWrite(const uint8_t* data, size_t n) = 0;
  // Next received byte, or -1.
  virtual int rxRead() = 0;

  virtual uint8_t eepromRead(uint16_t address) = 0;
  // Writes only when the value differs (EEPROM wear).
  virtual void eepromWrite(uint16_t address, uint8_t value) = 0;

  // Programs the sampling timer; the board then reports ticks to Firmware::onSampleTicks().
  virtual void setSampleRate(uint16_t rate_hz) = 0;

 protected:
  ~Board() = default;
};

}  // namespace firmware
}  // namespace turmell
