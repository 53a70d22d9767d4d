#include "SimavrDevice.h"

#include <cstdlib>

extern "C" {
#include <avr_adc.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_elf.h>
#include <sim_irq.h>
}

namespace turmell::test {

namespace {

constexpr std::uint32_t kCpu_hz = 16000000;

// avr_load_firmware() copies the image; elf_read_firmware()'s buffers are ours to free.
void releaseFirmware(elf_firmware_t& f) {
  std::free(f.flash);
  std::free(f.eeprom);
  std::free(f.fuse);
  std::free(f.lockbits);
  for (std::uint32_t i = 0; i < f.symbolcount; ++i) std::free(f.symbol[i]);
  std::free(f.symbol);
  f = elf_firmware_t{};
}

}  // namespace

SimavrDevice::SimavrDevice(const std::string& elfPath) {
  elf_firmware_t firmware{};
  if (elf_read_firmware(elfPath.c_str(), &firmware) != 0) return;
  avr_t* avr = avr_make_mcu_by_name("atmega2560");
  if (!avr) return;
  avr_init(avr);
  firmware.frequency = kCpu_hz;
  avr_load_firmware(avr, &firmware);
  releaseFirmware(firmware);
  avr->frequency = kCpu_hz;
  avr->vcc = avr->avcc = avr->aref = 5000;

  std::uint32_t flags = 0;
  avr_ioctl(avr, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
  flags &= ~std::uint32_t{AVR_UART_FLAG_STDIO};
  avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT),
                          &SimavrDevice::onUartOutput, this);
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON),
                          &SimavrDevice::onUartXon, this);
  m_avr = avr;
}

SimavrDevice::~SimavrDevice() {
  if (m_avr) avr_terminate(m_avr);
}

void SimavrDevice::setAdc_mV(int channel, std::uint32_t millivolts) {
  avr_raise_irq(avr_io_getirq(m_avr, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0 + channel), millivolts);
}

void SimavrDevice::send(const std::vector<std::uint8_t>& bytes) {
  m_input.insert(m_input.end(), bytes.begin(), bytes.end());
}

void SimavrDevice::pushInput() {
  // One byte per XON: the UART's receive FIFO raises XON while it has room.
  if (!m_inputReady || m_input.empty()) return;
  m_inputReady = false;
  const std::uint8_t b = m_input.front();
  m_input.pop_front();
  avr_raise_irq(avr_io_getirq(m_avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT), b);
}

bool SimavrDevice::run(double ms) {
  const avr_cycle_count_t end =
      m_avr->cycle + static_cast<avr_cycle_count_t>(ms * (kCpu_hz / 1000.0));
  while (m_avr->cycle < end) {
    pushInput();
    const int state = avr_run(m_avr);
    if (state == cpu_Done || state == cpu_Crashed) return false;
  }
  return true;
}

double SimavrDevice::now_ms() const { return m_avr->cycle / (kCpu_hz / 1000.0); }

std::vector<std::uint8_t> SimavrDevice::takeOutput() {
  std::vector<std::uint8_t> out;
  out.swap(m_output);
  return out;
}

void SimavrDevice::onUartOutput(avr_irq_t*, std::uint32_t value, void* self) {
  static_cast<SimavrDevice*>(self)->m_output.push_back(static_cast<std::uint8_t>(value));
}

void SimavrDevice::onUartXon(avr_irq_t*, std::uint32_t, void* self) {
  static_cast<SimavrDevice*>(self)->m_inputReady = true;
}

}  // namespace turmell::test
