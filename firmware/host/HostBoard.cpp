#include "HostBoard.h"

#include <algorithm>

#include "SampleTimer.h"

namespace turmell::firmware {

HostBoard::HostBoard() { eeprom.fill(0xFF); }

void HostBoard::run(Firmware& firmware, std::uint64_t duration_us) {
  const std::uint64_t end_ns = m_now_ns + duration_us * 1000;
  constexpr std::uint64_t kPollStep_ns = 1000000;
  do {
    const std::uint64_t nextPoll_ns = m_now_ns + kPollStep_ns;
    if (m_period_ns > 0 && m_nextTick_ns <= std::min(nextPoll_ns, end_ns)) {
      m_now_ns = m_nextTick_ns;
      m_nextTick_ns += m_period_ns;
      if (beforeTick) beforeTick(now_us());
      firmware.onSampleTicks(1, micros());
    } else {
      m_now_ns = std::min(nextPoll_ns, end_ns);
    }
    firmware.poll();
  } while (m_now_ns < end_ns);
}

std::uint16_t HostBoard::readAdc(std::uint8_t channel) {
  return channel < adc_counts.size() ? std::min<std::uint16_t>(adc_counts[channel], 1023) : 0;
}

// Arduino's micros() advances in 4 µs steps at 16 MHz.
std::uint32_t HostBoard::micros() {
  return static_cast<std::uint32_t>(now_us()) & ~std::uint32_t{3};
}

std::uint32_t HostBoard::millis() { return static_cast<std::uint32_t>(m_now_ns / 1000000); }

HostBoard::Imu* HostBoard::imuAt(std::uint8_t address) {
  if (address == protocol::kImuBaseAddress) return &imu[0];
  if (address == protocol::kImuPlatformAddress) return &imu[1];
  return nullptr;
}

bool HostBoard::i2cWrite(std::uint8_t address, std::uint8_t reg, std::uint8_t value) {
  Imu* m = imuAt(address);
  if (!m || !m->present) return false;
  if (reg == Mpu6050::kRegPowerManagement1) m->configured = (value & 0x40) == 0;
  return true;
}

bool HostBoard::i2cRead(std::uint8_t address, std::uint8_t reg, std::uint8_t* out, std::uint8_t n) {
  Imu* m = imuAt(address);
  if (!m || !m->present) return false;
  // Register file of the data block 0x3B..0x48: accel xyz, temperature, gyro xyz, big-endian.
  std::array<std::uint8_t, 14> data{};
  for (int a = 0; a < 3; ++a) {
    const auto acc = static_cast<std::uint16_t>(m->reading.accel[a]);
    const auto gyr = static_cast<std::uint16_t>(m->reading.gyro[a]);
    data[2 * a] = static_cast<std::uint8_t>(acc >> 8);
    data[2 * a + 1] = static_cast<std::uint8_t>(acc & 0xFF);
    data[8 + 2 * a] = static_cast<std::uint8_t>(gyr >> 8);
    data[8 + 2 * a + 1] = static_cast<std::uint8_t>(gyr & 0xFF);
  }
  for (std::uint8_t i = 0; i < n; ++i) {
    const int r = reg + i;
    if (r == Mpu6050::kRegWhoAmI) {
      out[i] = Mpu6050::kWhoAmI;
    } else if (r >= Mpu6050::kRegAccelXHigh && r < Mpu6050::kRegAccelXHigh + 14) {
      out[i] = m->configured ? data[r - Mpu6050::kRegAccelXHigh] : 0;
    } else {
      out[i] = 0;
    }
  }
  return true;
}

void HostBoard::txWrite(const std::uint8_t* data, std::size_t n) {
  tx.insert(tx.end(), data, data + n);
}

int HostBoard::rxRead() {
  if (rx.empty()) return -1;
  const int b = rx.front();
  rx.pop_front();
  return b;
}

std::uint8_t HostBoard::eepromRead(std::uint16_t address) {
  return address < eeprom.size() ? eeprom[address] : 0xFF;
}

void HostBoard::eepromWrite(std::uint16_t address, std::uint8_t value) {
  if (address < eeprom.size()) eeprom[address] = value;
}

void HostBoard::setSampleRate(std::uint16_t rate_hz) {
  m_rate_hz = rate_hz;
  m_period_ns = firmware::tickPeriod_ns(timerSettingFor(rate_hz));
  m_nextTick_ns = m_now_ns + m_period_ns;
}

}  // namespace turmell::firmware
