#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QSerialPort>
#include <QTimer>
#include <algorithm>
#include <cstdint>

#include "AcquisitionTestUtil.h"
#include "turmell/acquisition/SimulatedDevice.h"

namespace turmell::acquisition::test {

// The simulated device on the far end of a pty (PtyPair): it answers what the host writes and
// streams in real time. Reopening it resets the device, as opening its port resets a Mega.
class PtyDevice : public QObject {
 public:
  explicit PtyDevice(QString path, SimulatorOptions o = {}) : m_path(std::move(path)), m_device(o) {
    connect(&m_port, &QSerialPort::readyRead, this, [this] {
      const QByteArray b = m_port.readAll();
      m_bytesFromHost += b.size();
      m_device.receive(asSpan(b));
    });
    connect(&m_port, &QSerialPort::errorOccurred, this, [this](QSerialPort::SerialPortError e) {
      if (e != QSerialPort::NoError && e != QSerialPort::TimeoutError && m_port.isOpen()) {
        m_port.close();
      }
    });
    connect(&m_timer, &QTimer::timeout, this, [this] {
      const auto target = m_offset_us + static_cast<std::uint64_t>(m_clock.nsecsElapsed() / 1000);
      const auto bytes = m_device.advanceTo(std::max(target, m_device.now_us()));
      if (m_port.isOpen() && !bytes.empty()) m_port.write(toQt(bytes));
    });
    m_clock.start();
  }

  bool open(bool reset) {
    m_port.setPortName(m_path);
    if (!m_port.open(QIODevice::ReadWrite)) return false;
    m_offset_us = m_device.now_us();
    m_clock.restart();
    if (reset) m_device.reset();
    m_timer.start(5);
    return true;
  }
  bool isOpen() const { return m_port.isOpen(); }
  SimulatedDevice& device() { return m_device; }
  // What the host has written to the device so far.
  qint64 bytesFromHost() const { return m_bytesFromHost; }

 private:
  QString m_path;
  SimulatedDevice m_device;
  QSerialPort m_port;
  QTimer m_timer;
  QElapsedTimer m_clock;
  std::uint64_t m_offset_us = 0;
  qint64 m_bytesFromHost = 0;
};

}  // namespace turmell::acquisition::test
