#include "Uart.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

namespace turmell {
namespace firmware {
namespace uart {

namespace {

// Indices are uint8_t and both buffers 256 bytes: wrap-around is free.
static_assert(kTxBufferBytes == 256 && kRxBufferBytes == 256, "uint8_t ring indices");

uint8_t g_tx[kTxBufferBytes];
volatile uint8_t g_txHead = 0;  // written by write()
volatile uint8_t g_txTail = 0;  // written by the UDRE interrupt
uint8_t g_rx[kRxBufferBytes];
volatile uint8_t g_rxHead = 0;  // written by the RX interrupt
volatile uint8_t g_rxTail = 0;  // written by read()

}  // namespace

void begin(uint32_t baud) {
  UCSR0A = _BV(U2X0);
  UBRR0 = static_cast<uint16_t>((F_CPU / 4 / baud - 1) / 2);
  UCSR0C = _BV(UCSZ01) | _BV(UCSZ00);  // 8N1
  UCSR0B = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);
}

size_t txFree() {
  const uint8_t used = static_cast<uint8_t>(g_txHead - g_txTail);
  return kTxBufferBytes - 1 - used;
}

void write(const uint8_t* data, size_t n) {
  uint8_t head = g_txHead;
  for (size_t i = 0; i < n; ++i) g_tx[head++] = data[i];
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    g_txHead = head;
    UCSR0B |= _BV(UDRIE0);
  }
}

int read() {
  const uint8_t tail = g_rxTail;
  if (tail == g_rxHead) return -1;
  const uint8_t b = g_rx[tail];
  g_rxTail = static_cast<uint8_t>(tail + 1);
  return b;
}

}  // namespace uart
}  // namespace firmware
}  // namespace turmell

using namespace turmell::firmware::uart;

ISR(USART0_UDRE_vect) {
  const uint8_t tail = g_txTail;
  if (tail == g_txHead) {
    UCSR0B &= static_cast<uint8_t>(~_BV(UDRIE0));
    return;
  }
  UDR0 = g_tx[tail];
  g_txTail = static_cast<uint8_t>(tail + 1);
}

ISR(USART0_RX_vect) {
  const uint8_t b = UDR0;
  const uint8_t head = g_rxHead;
  const uint8_t next = static_cast<uint8_t>(head + 1);
  if (next != g_rxTail) {
    g_rx[head] = b;
    g_rxHead = next;
  }
}
