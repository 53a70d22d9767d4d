#pragma once

#include <QObject>
#include <QSerialPort>
#include <QTimer>
#include <vector>

#include "turmell/acquisition/SerialTransport.h"
#include "turmell/protocol/Decoder.h"

// The part of SerialTransport that lives on its thread: owns the QSerialPort, the retry and
// identify timers, and watches the incoming bytes for the device's identity.
namespace turmell::acquisition {

class SerialWorker : public QObject {
  Q_OBJECT

 public:
  explicit SerialWorker(SerialOptions options) : m_options(std::move(options)) {}

 public slots:
  void start();
  void stop();
  void write(const QByteArray& bytes);

 signals:
  void bytesReceived(const QByteArray& bytes, qint64 hostTime_us);
  void bytesWritten(const QByteArray& bytes, qint64 hostTime_us);
  void stateChanged(turmell::acquisition::TransportState state);
  void errorOccurred(const QString& message);
  void gapRecorded(turmell::acquisition::ConnectionGap gap);
  void identified(quint32 serial);

 private:
  void tryOpen();
  void onReadyRead();
  void onError(QSerialPort::SerialPortError error);
  void lost(const QString& why);
  void sendIdentify();
  void becomeConnected();
  void setState(TransportState s);

  SerialOptions m_options;
  QSerialPort* m_port = nullptr;
  QTimer* m_retry = nullptr;
  QTimer* m_identify = nullptr;
  protocol::Decoder m_decoder;
  std::vector<protocol::DecodedFrame> m_frames;
  TransportState m_state = TransportState::Closed;
  bool m_everConnected = false;
  bool m_lostLink = false;
  qint64 m_lost_us = 0;
  bool m_reportedOpenError = false;
  std::uint8_t m_token = 0x80;
};

}  // namespace turmell::acquisition
