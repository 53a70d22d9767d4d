#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <vector>

#include "Board.h"
#include "Firmware.h"
#include "turmell/protocol/WireProtocol.h"

// The firmware's Board in memory, for host tests and for a simulated device that must send
// exactly the firmware's bytes: ADC inputs, two emulated MPU-6050 register files, EEPROM, a
// manual clock, the serial link as byte queues and the sampling timer.
namespace turmell::firmware {

class HostBoard final : public Board {
 public:
  HostBoard();

  // Inputs.
  std::array<std::uint16_t, protocol::kChannelCount> adc_counts{};
  std::uint16_t battery_mV = protocol::kBatteryNotWired_mV;
  struct Imu {
    bool present = true;
    protocol::ImuReading reading{};  // what the sensor registers hold
    bool configured = false;         // woken up by the firmware
  };
  std::array<Imu, protocol::kImuCount> imu;
  std::array<std::uint8_t, 4096> eeprom;
  std::size_t txFreeBytes = 4096;  // 0 makes every frame overflow
  // Called before each sampling tick with the tick time (µs since reset), to set the inputs.
  std::function<void(std::uint64_t time_us)> beforeTick;

  // Outputs.
  std::vector<std::uint8_t> tx;  // everything the firmware sent
  std::deque<std::uint8_t> rx;   // bytes for the firmware to read

  // Runs the firmware for `duration_us` of device time: sampling ticks at the timer's period,
  // poll() after each tick and at least every millisecond (once for a duration of 0).
  void run(Firmware& firmware, std::uint64_t duration_us);

  std::uint64_t now_us() const { return m_now_ns / 1000; }
  std::uint16_t rate_hz() const { return m_rate_hz; }
  std::uint32_t tickPeriod_ns() const { return m_period_ns; }

  // Board.
  std::uint16_t readAdc(std::uint8_t channel) override;
  std::uint16_t readBattery_mV() override { return battery_mV; }
  std::uint32_t micros() override;
  std::uint32_t millis() override;
  bool i2cWrite(std::uint8_t address, std::uint8_t reg, std::uint8_t value) override;
  bool i2cRead(std::uint8_t address, std::uint8_t reg, std::uint8_t* out, std::uint8_t n) override;
  std::size_t txFree() override { return txFreeBytes; }
  void txWrite(const std::uint8_t* data, std::size_t n) override;
  int rxRead() override;
  std::uint8_t eepromRead(std::uint16_t address) override;
  void eepromWrite(std::uint16_t address, std::uint8_t value) override;
  void setSampleRate(std::uint16_t rate_hz) override;

 private:
  Imu* imuAt(std::uint8_t address);

  std::uint64_t m_now_ns = 0;
  std::uint64_t m_nextTick_ns = 0;
  std::uint16_t m_rate_hz = 0;
  std::uint32_t m_period_ns = 0;
};

}  // namespace turmell::firmware
