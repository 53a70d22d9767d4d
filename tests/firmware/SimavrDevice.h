#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

struct avr_t;
struct avr_irq_t;

// The real firmware image on simavr's ATmega2560 at 16 MHz: ADC inputs in millivolts (analog
// reference 5000 mV), UART0 bytes out and in, nothing on the I²C bus (no IMUs). Time is the
// simulated CPU's: runs are deterministic.
namespace turmell::test {

class SimavrDevice {
 public:
  // Loads `elfPath`; ok() tells whether it worked.
  explicit SimavrDevice(const std::string& elfPath);
  ~SimavrDevice();
  SimavrDevice(const SimavrDevice&) = delete;
  SimavrDevice& operator=(const SimavrDevice&) = delete;

  bool ok() const { return m_avr != nullptr; }
  void setAdc_mV(int channel, std::uint32_t millivolts);
  // Queues bytes for the firmware's serial input (delivered as the UART accepts them).
  void send(const std::vector<std::uint8_t>& bytes);
  // Runs `ms` of simulated time; false when the CPU stopped or crashed.
  bool run(double ms);
  double now_ms() const;

  std::vector<std::uint8_t> takeOutput();

 private:
  static void onUartOutput(avr_irq_t* irq, std::uint32_t value, void* self);
  static void onUartXon(avr_irq_t* irq, std::uint32_t value, void* self);
  void pushInput();

  avr_t* m_avr = nullptr;
  std::vector<std::uint8_t> m_output;
  std::deque<std::uint8_t> m_input;
  bool m_inputReady = false;
};

}  // namespace turmell::test
