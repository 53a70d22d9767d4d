#pragma once

#include <stddef.h>
#include <stdint.h>

// USART0 (the Mega's USB bridge) with interrupt-driven ring buffers. Replaces the Arduino core's
// HardwareSerial, whose per-byte virtual calls cost about 16 µs a byte at 16 MHz: a 68-byte
// sample frame took 1.1 ms of the 5 ms period.
namespace turmell {
namespace firmware {
namespace uart {

constexpr size_t kTxBufferBytes = 256;  // room for three sample frames
constexpr size_t kRxBufferBytes = 256;  // a whole WriteCalibration command

void begin(uint32_t baud);
size_t txFree();
// Precondition: n ≤ txFree().
void write(const uint8_t* data, size_t n);
// Next received byte or -1.
int read();

}  // namespace uart
}  // namespace firmware
}  // namespace turmell
