#include "turmell/acquisition/SimulatedTransport.h"

#include <cmath>

#include "turmell/acquisition/AcquisitionLog.h"
#include "turmell/acquisition/RawStreamFile.h"

namespace turmell::acquisition {

SimulatedTransport::SimulatedTransport(SimulatorOptions device, SimulatedTransportOptions options,
                                       QObject* parent)
    : Transport(parent),
      m_options(options),
      m_device(std::make_unique<SimulatedDevice>(std::move(device))) {
  m_timer.setTimerType(Qt::PreciseTimer);
  connect(&m_timer, &QTimer::timeout, this, &SimulatedTransport::tick);
}

SimulatedTransport::~SimulatedTransport() = default;

QString SimulatedTransport::description() const {
  return QStringLiteral("simulated device (%1, seed %2%3)")
      .arg(QString::fromLatin1(trialKindName(m_device->options().trial)))
      .arg(m_device->options().seed)
      .arg(m_options.realTime ? QStringLiteral(", real time") : QStringLiteral(", fast"));
}

qint64 SimulatedTransport::hostTime_us() const {
  return m_hostStart_us + static_cast<qint64>(m_device->now_us() - m_simStart_us);
}

void SimulatedTransport::open() {
  if (state() == TransportState::Connected) return;
  setState(TransportState::Connecting);
  // Opening the port resets the Mega; the first open is the power-on the device already did.
  if (m_openedOnce) m_device->reset();
  m_openedOnce = true;
  m_hostStart_us = hostNow_us();
  m_simStart_us = m_device->now_us();
  m_clock.start();
  m_down = false;
  m_device->setLinkUp(true);
  setState(TransportState::Connected);
  deliver(m_device->advanceTo(m_device->now_us()));
  m_timer.start(m_options.realTime ? m_options.tick_ms : 0);
}

void SimulatedTransport::close() {
  m_timer.stop();
  if (state() != TransportState::Finished) setState(TransportState::Closed);
}

void SimulatedTransport::write(const QByteArray& bytes) {
  if (state() != TransportState::Connected) return;
  m_device->receive(
      std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                                    static_cast<std::size_t>(bytes.size())));
  emit bytesWritten(bytes, hostTime_us());
}

void SimulatedTransport::deliver(const std::vector<std::uint8_t>& bytes) {
  if (bytes.empty() || m_down) return;
  emit bytesReceived(
      QByteArray(reinterpret_cast<const char*>(bytes.data()), static_cast<qsizetype>(bytes.size())),
      hostTime_us());
}

void SimulatedTransport::tick() {
  std::uint64_t target = m_device->now_us();
  if (m_options.realTime) {
    target =
        std::max(target, m_simStart_us + static_cast<std::uint64_t>(m_clock.nsecsElapsed() / 1000));
  } else {
    target += static_cast<std::uint64_t>(std::llround(m_options.fastStep_ms * 1000.0));
  }
  bool finished = false;
  if (!m_options.realTime && m_options.stopAt_s) {
    const auto stop = static_cast<std::uint64_t>(std::llround(*m_options.stopAt_s * 1e6));
    if (target >= stop) {
      target = std::max(stop, m_device->now_us());
      finished = true;
    }
  }
  // A scripted disconnect: the link drops, bytes are lost, then the port reopens.
  if (m_options.disconnectAt_s && !m_disconnectDone) {
    const auto down = static_cast<std::uint64_t>(std::llround(*m_options.disconnectAt_s * 1e6));
    const auto up =
        down + static_cast<std::uint64_t>(std::llround(m_options.disconnectFor_s * 1e6));
    if (!m_down && target >= down) {
      deliver(m_device->advanceTo(std::max(down, m_device->now_us())));
      m_down = true;
      m_device->setLinkUp(false);
      m_lost_us = hostTime_us();
      qCInfo(lcAcquisition) << description() << "simulated link loss";
      emit errorOccurred(QStringLiteral("simulated device: link lost"));
      setState(TransportState::Reconnecting);
    }
    if (m_down && target >= up) {
      m_device->advanceTo(up);
      m_down = false;
      m_disconnectDone = true;
      m_device->setLinkUp(true);
      m_device->reset();
      setState(TransportState::Connected);
      emit gapRecorded(ConnectionGap{m_lost_us, hostTime_us()});
    }
  }
  deliver(m_device->advanceTo(target));
  if (finished) {
    m_timer.stop();
    setState(TransportState::Finished);
  }
}

}  // namespace turmell::acquisition
