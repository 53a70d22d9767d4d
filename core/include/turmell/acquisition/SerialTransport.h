#pragma once

#include <QString>
#include <QStringList>
#include <QThread>
#include <optional>
#include <vector>

#include "turmell/acquisition/Transport.h"

// The serial link to a real Turmell-Meter (USB or Bluetooth serial): a QSerialPort on a thread of
// its own. The port is a free-text path (pseudo-terminals are not listed by QSerialPortInfo;
// availablePorts() gives the detected ones for a picker). After the port opens the transport asks
// for the device's identity; with an expected serial it connects only to that device. When the
// port disappears (unplugged, pty closed) it retries every retryInterval_ms until it comes back,
// reports the period without data as a ConnectionGap, and never opens a dialog.
namespace turmell::acquisition {

// The Mega's USB bridge runs 500000 and 1000000 baud exactly (16 MHz / 16); 115200 is too slow
// for 200 Hz with margin (docs/protocol.md).
inline constexpr qint32 kDefaultBaud = 1000000;

struct SerialOptions {
  QString portPath;  // /dev/ttyACM0, /tmp/ttyA, COM3
  qint32 baud = kDefaultBaud;
  bool reconnect = true;
  int retryInterval_ms = 300;
  // Wait for an Identify frame before Connected (resent every identifyInterval_ms). Without it
  // the port counts as connected as soon as it opens.
  bool requireIdentity = true;
  int identifyInterval_ms = 500;
  std::optional<std::uint32_t> expectedSerial;  // refuse other devices (state Failed)
};

class SerialWorker;

class SerialTransport : public Transport {
  Q_OBJECT

 public:
  explicit SerialTransport(SerialOptions options, QObject* parent = nullptr);
  ~SerialTransport() override;

  QString description() const override;
  const SerialOptions& options() const { return m_options; }
  // The identified device's serial, once an Identify frame arrived.
  std::optional<std::uint32_t> deviceSerial() const { return m_serial; }
  // Every gap recorded since open().
  const std::vector<ConnectionGap>& gaps() const { return m_gaps; }

  // The serial ports the system lists (not pseudo-terminals), for a picker.
  static QStringList availablePorts();

 public slots:
  void open() override;
  void close() override;
  void write(const QByteArray& bytes) override;

 signals:
  void identified(quint32 deviceSerial);

 private:
  SerialOptions m_options;
  QThread m_thread;
  SerialWorker* m_worker = nullptr;
  std::optional<std::uint32_t> m_serial;
  std::vector<ConnectionGap> m_gaps;
};

}  // namespace turmell::acquisition
