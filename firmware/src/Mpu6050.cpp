#include "Mpu6050.h"

namespace turmell {
namespace firmware {

bool Mpu6050::begin(Board& board) {
  uint8_t who = 0;
  m_present = board.i2cWrite(m_address, kRegPowerManagement1, 0x01) &&  // awake, gyro X PLL
              board.i2cRead(m_address, kRegWhoAmI, &who, 1) && (who & 0x7E) == kWhoAmI &&
              board.i2cWrite(m_address, kRegSampleRateDivider, 0x00) &&
              board.i2cWrite(m_address, kRegConfig, 0x03) &&      // DLPF 44 Hz
              board.i2cWrite(m_address, kRegGyroConfig, 0x00) &&  // ±250 °/s
              board.i2cWrite(m_address, kRegAccelConfig, 0x00);   // ±2 g
  return m_present;
}

bool Mpu6050::read(Board& board, protocol::ImuReading* reading) {
  uint8_t b[14];
  if (!m_present || !board.i2cRead(m_address, kRegAccelXHigh, b, sizeof b)) {
    m_present = false;
    return false;
  }
  for (int a = 0; a < 3; ++a) {
    reading->accel[a] = static_cast<int16_t>(static_cast<uint16_t>(b[2 * a] << 8) | b[2 * a + 1]);
    reading->gyro[a] =
        static_cast<int16_t>(static_cast<uint16_t>(b[8 + 2 * a] << 8) | b[8 + 2 * a + 1]);
  }
  return true;
}

}  // namespace firmware
}  // namespace turmell
