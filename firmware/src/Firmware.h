#pragma once

#include <stddef.h>
#include <stdint.h>

#include "Board.h"
#include "Ewma.h"
#include "Mpu6050.h"
#include "turmell/protocol/WireProtocol.h"

// The Turmell-Meter firmware logic, the same on the ATmega2560 and on the host: fixed-rate
// sampling of the seven draw-wire channels and both IMUs, the EWMA filter, commands, status
// frames and the EEPROM calibration. The board calls begin() once, onSampleTicks() from the
// main loop whenever the sampling timer fired, and poll() on every main-loop pass.
namespace turmell {
namespace firmware {

class Firmware {
 public:
  explicit Firmware(Board& board);

  // Boot: increments the EEPROM boot counter (the boot id), loads the calibration, probes the
  // IMUs, starts the sampling timer at the default rate and streaming, and announces itself
  // (a 0x00 to close any partial frame the host holds, an Identify frame with token 0, a
  // Status frame).
  void begin();

  // `ticks` timer periods elapsed since the last call (more than 1: samples were dropped);
  // `tickTime_us` is micros() at the latest tick. Takes and sends one sample when streaming.
  void onSampleTicks(uint16_t ticks, uint32_t tickTime_us);

  // Handles received command bytes and sends the periodic status frame (every 1 s; absent
  // IMUs are probed again then).
  void poll();

  // For tests and the simulator.
  uint16_t bootId() const { return m_bootId; }
  uint16_t rate_hz() const { return m_rate_hz; }
  uint16_t alpha_q8() const { return m_alpha_q8; }
  bool streaming() const { return m_streaming; }
  bool calibrationValid() const { return m_calibrationValid; }
  bool imuPresent(uint8_t i) const { return m_imu[i].present(); }
  uint32_t txOverflowFrames() const { return m_txOverflowFrames; }
  uint32_t droppedSamples() const { return m_droppedSamples; }
  uint16_t rxBadFrames() const { return m_rxBadFrames; }

  static constexpr uint32_t kStatusPeriod_ms = 1000;

 private:
  void loadCalibration();
  void handleFrame();
  void handleCommand(const protocol::CommandPayload& c);
  void reply(const protocol::CommandPayload& c, protocol::CommandResult result);
  protocol::CommandResult storeCalibration(const uint8_t* block);
  void sendStatus();
  void sendIdentify(uint8_t token);
  void sendCalibration(uint8_t token);
  // Seals m_payload[0..n) and queues it; counts an overflow when the transmit buffer is full.
  void send(size_t n);
  void applyBias(uint8_t imu, protocol::ImuReading* r) const;

  Board& m_board;
  Mpu6050 m_imu[protocol::kImuCount];
  Ewma m_ewma[protocol::kChannelCount];
  protocol::FrameAccumulator<protocol::kCommandHeaderBytes + protocol::kCalibrationBlockBytes +
                             protocol::kCrcBytes + 8>
      m_rx;
  uint8_t m_payload[protocol::kMaxPayloadBytes + protocol::kCrcBytes];
  uint8_t m_wire[protocol::kMaxWireBytes];
  protocol::CommandPayload m_command;
  protocol::CalibrationBlock m_calibration;

  uint16_t m_bootId = 0;
  uint16_t m_sequence = 0;
  uint16_t m_rate_hz = protocol::kDefaultRate_hz;
  uint16_t m_alpha_q8 = protocol::kDefaultAlphaQ8;
  bool m_streaming = false;
  bool m_calibrationValid = false;
  uint32_t m_txOverflowFrames = 0;
  uint32_t m_droppedSamples = 0;
  uint16_t m_rxBadFrames = 0;
  uint16_t m_maxSampleTime_us = 0;
  uint32_t m_lastStatus_ms = 0;
};

}  // namespace firmware
}  // namespace turmell
