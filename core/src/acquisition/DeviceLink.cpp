#include "turmell/acquisition/DeviceLink.h"

#include "turmell/acquisition/AcquisitionLog.h"
#include "turmell/protocol/Encoder.h"

namespace turmell::acquisition {

namespace {

QByteArray toBytes(const std::vector<std::uint8_t>& v) {
  return QByteArray(reinterpret_cast<const char*>(v.data()), static_cast<qsizetype>(v.size()));
}

}  // namespace

DeviceLink::DeviceLink(const device::DeviceProfile& profile, PipelineOptions pipeline,
                       JerkTriggerOptions trigger, QObject* parent)
    : QObject(parent), m_pipeline(profile, pipeline), m_trigger(trigger) {
  qRegisterMetaType<Sample>("turmell::acquisition::Sample");
  qRegisterMetaType<TrialWindow>("turmell::acquisition::TrialWindow");
}

DeviceLink::~DeviceLink() { setTransport(nullptr); }

void DeviceLink::setTransport(Transport* transport) {
  if (m_transport != nullptr) disconnect(m_transport, nullptr, this, nullptr);
  m_transport = transport;
  if (transport == nullptr) return;
  connect(transport, &Transport::bytesReceived, this, &DeviceLink::onBytes);
  connect(transport, &Transport::stateChanged, this, &DeviceLink::onState);
  connect(transport, &QObject::destroyed, this, [this] { m_transport = nullptr; });
  if (transport->state() == TransportState::Connected) onState(TransportState::Connected);
}

void DeviceLink::onState(TransportState state) {
  if (state == TransportState::Connected) {
    requestIdentity();
    if (m_wantStreaming) send(protocol::Command::StartStreaming);
  } else if (state == TransportState::Finished) {
    finish();
  }
}

void DeviceLink::send(protocol::Command command, quint16 value) {
  if (m_transport == nullptr) return;
  m_transport->write(
      toBytes(protocol::encodeCommand(protocol::makeCommand(command, ++m_token, value))));
}

void DeviceLink::startStreaming() {
  m_wantStreaming = true;
  send(protocol::Command::StartStreaming);
}

void DeviceLink::stopStreaming() {
  m_wantStreaming = false;
  send(protocol::Command::StopStreaming);
}

void DeviceLink::requestIdentity() { send(protocol::Command::Identify); }
void DeviceLink::requestStatus() { send(protocol::Command::GetStatus); }
void DeviceLink::setRate(quint16 rate_hz) { send(protocol::Command::SetRate, rate_hz); }
void DeviceLink::setFilterAlpha(quint16 alpha_q8) {
  send(protocol::Command::SetFilterAlpha, alpha_q8);
}
void DeviceLink::readCalibration() { send(protocol::Command::ReadCalibration); }

void DeviceLink::writeCalibration(const protocol::CalibrationBlock& block) {
  if (m_transport == nullptr) return;
  m_transport->write(
      toBytes(protocol::encodeCommand(protocol::makeWriteCalibration(++m_token, block))));
}

void DeviceLink::onBytes(const QByteArray& bytes, qint64 hostTime_us) {
  m_out.clear();
  m_pipeline.feed(
      std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                                    static_cast<std::size_t>(bytes.size())),
      hostTime_us, m_out);
  dispatch();
}

void DeviceLink::finish() {
  m_out.clear();
  m_pipeline.finish(m_out);
  dispatch();
  if (auto trial = m_trigger.flush()) emit trialEnded(*trial);
}

void DeviceLink::dispatch() {
  for (const protocol::DecodedFrame& f : m_out.otherFrames) {
    // The trigger notices a reboot by itself (the device clock restarts).
    if (f.newBoot) emit deviceRebooted(f.header.bootId);
    if (const auto* id = f.identify()) {
      m_identity = *id;
      emit identified(*id);
    } else if (const auto* st = f.deviceStatus()) {
      emit statusReceived(*st);
    } else if (const auto* r = f.reply()) {
      emit replyReceived(*r);
    } else if (const auto* c = f.calibration()) {
      emit calibrationReceived(*c);
    }
  }
  for (const Sample& s : m_out.samples) {
    emit sampleReady(s);
    switch (m_trigger.feed(s.deviceTime_us, s.accel_g[0], s.accel_g[1])) {
      case TriggerEvent::Started:
        emit trialStarted(s.deviceTime_us);
        break;
      case TriggerEvent::Ended:
        emit trialEnded(m_trigger.lastTrial());
        break;
      case TriggerEvent::None:
      case TriggerEvent::Discarded:
        break;
    }
  }
  emit countersChanged();
}

}  // namespace turmell::acquisition
