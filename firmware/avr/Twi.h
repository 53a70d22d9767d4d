#pragma once

#include <stdint.h>

// Polled I²C master on the ATmega2560's TWI with a bounded wait at every step, so that a
// missing or hung IMU costs a timeout, never a lock-up (the Arduino Wire library of the Debian
// core waits forever).
namespace turmell {
namespace firmware {
namespace twi {

void begin(uint32_t clock_hz);
bool writeRegister(uint8_t address, uint8_t reg, uint8_t value);
bool readRegisters(uint8_t address, uint8_t reg, uint8_t* out, uint8_t n);

}  // namespace twi
}  // namespace firmware
}  // namespace turmell
