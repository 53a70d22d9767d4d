#include "turmell/acquisition/SerialTransport.h"

#include <QCoreApplication>
#include <QSerialPortInfo>

#include "SerialWorker.h"
#include "turmell/acquisition/AcquisitionLog.h"
#include "turmell/acquisition/RawStreamFile.h"
#include "turmell/protocol/Encoder.h"

namespace turmell::acquisition {

// ---------------------------------------------------------------------------------------------
// SerialWorker (its own thread)

void SerialWorker::setState(TransportState s) {
  if (s == m_state) return;
  m_state = s;
  emit stateChanged(s);
}

void SerialWorker::start() {
  if (m_port == nullptr) {
    m_port = new QSerialPort(this);
    m_retry = new QTimer(this);
    m_identify = new QTimer(this);
    m_retry->setSingleShot(true);
    connect(m_retry, &QTimer::timeout, this, &SerialWorker::tryOpen);
    connect(m_identify, &QTimer::timeout, this, &SerialWorker::sendIdentify);
    connect(m_port, &QSerialPort::readyRead, this, &SerialWorker::onReadyRead);
    connect(m_port, &QSerialPort::errorOccurred, this, &SerialWorker::onError);
  }
  m_everConnected = false;
  m_lostLink = false;
  m_reportedOpenError = false;
  setState(TransportState::Connecting);
  tryOpen();
}

void SerialWorker::stop() {
  if (m_retry != nullptr) m_retry->stop();
  if (m_identify != nullptr) m_identify->stop();
  if (m_port != nullptr && m_port->isOpen()) m_port->close();
  setState(TransportState::Closed);
}

void SerialWorker::tryOpen() {
  if (m_port->isOpen()) m_port->close();
  m_port->setPortName(m_options.portPath);
  m_port->setBaudRate(m_options.baud);
  m_port->setDataBits(QSerialPort::Data8);
  m_port->setParity(QSerialPort::NoParity);
  m_port->setStopBits(QSerialPort::OneStop);
  m_port->setFlowControl(QSerialPort::NoFlowControl);
  if (!m_port->open(QIODevice::ReadWrite)) {
    const QString message =
        QStringLiteral("cannot open %1: %2").arg(m_options.portPath, m_port->errorString());
    if (!m_reportedOpenError) {
      // Report once per outage, not at every retry.
      m_reportedOpenError = true;
      qCWarning(lcAcquisition) << message;
      emit errorOccurred(message);
    }
    m_port->clearError();
    if (m_options.reconnect) {
      setState(TransportState::Reconnecting);
      m_retry->start(m_options.retryInterval_ms);
    } else {
      setState(TransportState::Failed);
    }
    return;
  }
  m_reportedOpenError = false;
  m_decoder = protocol::Decoder();
  qCInfo(lcAcquisition) << "opened" << m_options.portPath << "at" << m_options.baud << "baud";
  if (m_options.requireIdentity) {
    setState(TransportState::Connecting);
    sendIdentify();
    m_identify->start(m_options.identifyInterval_ms);
  } else {
    sendIdentify();
    becomeConnected();
  }
}

void SerialWorker::becomeConnected() {
  m_identify->stop();
  setState(TransportState::Connected);
  if (m_lostLink) {
    m_lostLink = false;
    emit gapRecorded(ConnectionGap{m_lost_us, hostNow_us()});
  }
  m_everConnected = true;
}

void SerialWorker::sendIdentify() {
  const auto w =
      protocol::encodeCommand(protocol::makeCommand(protocol::Command::Identify, m_token++));
  if (m_token == 0) m_token = 0x80;
  write(QByteArray(reinterpret_cast<const char*>(w.data()), static_cast<qsizetype>(w.size())));
}

void SerialWorker::write(const QByteArray& bytes) {
  if (m_port == nullptr || !m_port->isOpen()) return;
  if (m_port->write(bytes) == bytes.size()) emit bytesWritten(bytes, hostNow_us());
}

void SerialWorker::onReadyRead() {
  const QByteArray bytes = m_port->readAll();
  if (bytes.isEmpty()) return;
  const qint64 now = hostNow_us();
  if (m_state == TransportState::Connecting) {
    m_frames.clear();
    m_decoder.feed(
        std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                                      static_cast<std::size_t>(bytes.size())),
        m_frames);
    for (const auto& f : m_frames) {
      const protocol::IdentifyPayload* id = f.identify();
      if (id == nullptr) continue;
      if (m_options.expectedSerial && id->deviceSerial != *m_options.expectedSerial) {
        const QString message = QStringLiteral("%1: device serial %2 is not the expected %3")
                                    .arg(m_options.portPath)
                                    .arg(id->deviceSerial)
                                    .arg(*m_options.expectedSerial);
        qCWarning(lcAcquisition) << message;
        emit errorOccurred(message);
        m_identify->stop();
        m_port->close();
        setState(TransportState::Failed);
        return;
      }
      emit identified(id->deviceSerial);
      emit bytesReceived(bytes, now);
      becomeConnected();
      return;
    }
  }
  emit bytesReceived(bytes, now);
}

void SerialWorker::onError(QSerialPort::SerialPortError error) {
  if (error == QSerialPort::NoError || error == QSerialPort::TimeoutError) return;
  if (!m_port->isOpen()) return;  // open failures are handled in tryOpen()
  lost(m_port->errorString());
}

void SerialWorker::lost(const QString& why) {
  const QString message = QStringLiteral("%1: link lost (%2)").arg(m_options.portPath, why);
  qCWarning(lcAcquisition) << message;
  m_identify->stop();
  m_port->close();
  m_port->clearError();
  if (!m_lostLink) {
    m_lostLink = true;
    m_lost_us = hostNow_us();
  }
  emit errorOccurred(message);
  m_reportedOpenError = true;  // the retries that follow are the same outage
  if (m_options.reconnect) {
    setState(TransportState::Reconnecting);
    m_retry->start(m_options.retryInterval_ms);
  } else {
    setState(TransportState::Failed);
  }
}

// ---------------------------------------------------------------------------------------------
// SerialTransport (the caller's thread)

SerialTransport::SerialTransport(SerialOptions options, QObject* parent)
    : Transport(parent), m_options(std::move(options)) {
  m_worker = new SerialWorker(m_options);
  m_worker->moveToThread(&m_thread);
  connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
  connect(m_worker, &SerialWorker::bytesReceived, this, &Transport::bytesReceived);
  connect(m_worker, &SerialWorker::bytesWritten, this, &Transport::bytesWritten);
  connect(m_worker, &SerialWorker::errorOccurred, this, &Transport::errorOccurred);
  connect(m_worker, &SerialWorker::gapRecorded, this, [this](ConnectionGap gap) {
    m_gaps.push_back(gap);
    emit gapRecorded(gap);
  });
  connect(m_worker, &SerialWorker::identified, this, [this](quint32 serial) {
    m_serial = serial;
    emit identified(serial);
  });
  connect(m_worker, &SerialWorker::stateChanged, this, [this](TransportState s) { setState(s); });
  m_thread.setObjectName(QStringLiteral("serial %1").arg(m_options.portPath));
  m_thread.start();
}

SerialTransport::~SerialTransport() {
  QMetaObject::invokeMethod(m_worker, &SerialWorker::stop, Qt::BlockingQueuedConnection);
  m_thread.quit();
  m_thread.wait();
}

QString SerialTransport::description() const {
  return QStringLiteral("serial %1 @ %2").arg(m_options.portPath).arg(m_options.baud);
}

QStringList SerialTransport::availablePorts() {
  QStringList ports;
  for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
    ports << info.systemLocation();
  }
  return ports;
}

void SerialTransport::open() {
  m_gaps.clear();
  m_serial.reset();
  QMetaObject::invokeMethod(m_worker, &SerialWorker::start, Qt::QueuedConnection);
}

void SerialTransport::close() {
  QMetaObject::invokeMethod(m_worker, &SerialWorker::stop, Qt::BlockingQueuedConnection);
  // Deliver what the worker reported up to its stop, so that state() is Closed on return.
  QCoreApplication::sendPostedEvents(this, QEvent::MetaCall);
}

void SerialTransport::write(const QByteArray& bytes) {
  QMetaObject::invokeMethod(
      m_worker, [w = m_worker, bytes] { w->write(bytes); }, Qt::QueuedConnection);
}

}  // namespace turmell::acquisition
