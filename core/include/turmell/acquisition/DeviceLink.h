#pragma once

#include <QObject>
#include <optional>

#include "turmell/acquisition/JerkTrigger.h"
#include "turmell/acquisition/Pipeline.h"
#include "turmell/acquisition/Transport.h"
#include "turmell/protocol/WireProtocol.h"

// The live device link for the application: a Transport's bytes go through the Pipeline, each
// sample through the JerkTrigger, and everything comes out as Qt signals on the link's thread.
// It also speaks the protocol's commands and, after every (re)connect, asks for the identity and
// restarts streaming if it was on. It does not own the transport.
namespace turmell::acquisition {

class DeviceLink : public QObject {
  Q_OBJECT

 public:
  DeviceLink(const device::DeviceProfile& profile, PipelineOptions pipeline = {},
             JerkTriggerOptions trigger = {}, QObject* parent = nullptr);
  ~DeviceLink() override;

  // Attaches a transport (detaching the previous one); nullptr detaches.
  void setTransport(Transport* transport);
  Transport* transport() const { return m_transport; }

  const Pipeline& pipeline() const { return m_pipeline; }
  const PipelineCounters& counters() const { return m_pipeline.counters(); }
  JerkTrigger& trigger() { return m_trigger; }
  // The last identity the device announced.
  std::optional<protocol::IdentifyPayload> identity() const { return m_identity; }

 public slots:
  // Commands; each is sent with a fresh token (the reply comes as replyReceived).
  void startStreaming();
  void stopStreaming();
  void requestIdentity();
  void requestStatus();
  void setRate(quint16 rate_hz);
  void setFilterAlpha(quint16 alpha_q8);
  void readCalibration();
  void writeCalibration(const protocol::CalibrationBlock& block);
  // The end of the input (replay finished): flushes the decoder and ends a trial in progress.
  void finish();

 signals:
  void sampleReady(const turmell::acquisition::Sample& sample);
  void identified(const turmell::protocol::IdentifyPayload& identity);
  void statusReceived(const turmell::protocol::StatusPayload& status);
  void replyReceived(const turmell::protocol::ReplyPayload& reply);
  void calibrationReceived(const turmell::protocol::CalibrationPayload& calibration);
  // A new boot of the device was seen (the Mega reset: reconnect, power loss).
  void deviceRebooted(quint16 bootId);
  void trialStarted(quint64 start_us);
  void trialEnded(const turmell::acquisition::TrialWindow& trial);
  // After each batch of bytes (for counters in a status bar).
  void countersChanged();

 private:
  void onBytes(const QByteArray& bytes, qint64 hostTime_us);
  void onState(TransportState state);
  void send(protocol::Command command, quint16 value = 0);
  void dispatch();

  Pipeline m_pipeline;
  JerkTrigger m_trigger;
  PipelineOutput m_out;
  Transport* m_transport = nullptr;
  std::optional<protocol::IdentifyPayload> m_identity;
  bool m_wantStreaming = false;
  std::uint8_t m_token = 0;
};

}  // namespace turmell::acquisition

Q_DECLARE_METATYPE(turmell::acquisition::Sample)
Q_DECLARE_METATYPE(turmell::acquisition::TrialWindow)
