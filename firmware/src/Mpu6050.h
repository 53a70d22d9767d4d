#pragma once

#include <stdint.h>

#include "Board.h"
#include "turmell/protocol/WireProtocol.h"

namespace turmell {
namespace firmware {

// InvenSense MPU-6050 over I²C: wake-up, full scales ±2 g and ±250 °/s, 44 Hz low-pass, and the
// 14-byte burst read of accelerometer, temperature and gyroscope (big-endian registers).
class Mpu6050 {
 public:
  static constexpr uint8_t kRegSampleRateDivider = 0x19;
  static constexpr uint8_t kRegConfig = 0x1A;
  static constexpr uint8_t kRegGyroConfig = 0x1B;
  static constexpr uint8_t kRegAccelConfig = 0x1C;
  static constexpr uint8_t kRegAccelXHigh = 0x3B;
  static constexpr uint8_t kRegPowerManagement1 = 0x6B;
  static constexpr uint8_t kRegWhoAmI = 0x75;
  static constexpr uint8_t kWhoAmI = 0x68;  // whatever the AD0 pin

  explicit Mpu6050(uint8_t address) : m_address(address) {}

  // Configures the chip; true when it answered with its identity.
  bool begin(Board& board);
  // One reading, raw counts; false (and present() false) when the chip did not answer.
  bool read(Board& board, protocol::ImuReading* reading);

  bool present() const { return m_present; }
  uint8_t address() const { return m_address; }

 private:
  uint8_t m_address;
  bool m_present = false;
};

}  // namespace firmware
}  // namespace turmell
