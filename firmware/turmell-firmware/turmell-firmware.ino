// Turmell-Meter firmware for the Arduino Mega 2560: the sketch only wires the board to the
// firmware logic (firmware/src), which is plain C++ tested on the host.
#include <Arduino.h>

#include "AvrBoard.h"
#include "Firmware.h"

#ifndef TURMELL_FIRMWARE_BAUD
#define TURMELL_FIRMWARE_BAUD 1000000UL
#endif

namespace {

turmell::firmware::AvrBoard board;
turmell::firmware::Firmware firmware(board);

}  // namespace

void setup() {
  board.begin(TURMELL_FIRMWARE_BAUD);
  firmware.begin();
}

void loop() {
  uint16_t ticks = 0;
  uint32_t tickTime_us = 0;
  if (board.takeTicks(&ticks, &tickTime_us)) firmware.onSampleTicks(ticks, tickTime_us);
  firmware.poll();
}
