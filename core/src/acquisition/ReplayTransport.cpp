#include "turmell/acquisition/ReplayTransport.h"

#include <QFile>
#include <QFileInfo>
#include <algorithm>

#include "turmell/acquisition/AcquisitionLog.h"
#include "turmell/protocol/Decoder.h"

namespace turmell::acquisition {

ReplayTransport::ReplayTransport(QString path, ReplayOptions options, QObject* parent)
    : Transport(parent), m_path(std::move(path)), m_options(options) {
  connect(&m_timer, &QTimer::timeout, this, &ReplayTransport::step);
}

QString ReplayTransport::description() const {
  return QStringLiteral("replay %1 (%2)")
      .arg(m_path, m_options.realTime ? QStringLiteral("real time")
                                      : QStringLiteral("as fast as possible"));
}

void ReplayTransport::open() {
  m_timer.stop();
  setState(TransportState::Connecting);
  m_chunks.clear();
  m_next = 0;
  m_problem.clear();
  QFile f(m_path);
  if (!f.open(QIODevice::ReadOnly)) {
    const QString message = QStringLiteral("cannot read %1: %2").arg(m_path, f.errorString());
    emit errorOccurred(message);
    setState(TransportState::Failed);
    return;
  }
  const QByteArray all = f.readAll();
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(all.constData()),
                                            static_cast<std::size_t>(all.size()));
  if (looksLikeRecording(bytes)) {
    const RawStream s = parseRawStream(bytes);
    if (!s.usable()) {
      emit errorOccurred(QStringLiteral("%1: %2").arg(m_path, s.message));
      setState(TransportState::Failed);
      return;
    }
    if (s.status != RawStreamStatus::Ok) {
      m_problem = s.message;
      qCWarning(lcAcquisition) << m_path << s.message;
      emit errorOccurred(QStringLiteral("%1: %2 (playing what was read)").arg(m_path, s.message));
    }
    for (const RawRecord& r : s.records) {
      if (r.kind != RecordKind::DeviceBytes) continue;
      m_chunks.push_back({r.hostTime_us, QByteArray(reinterpret_cast<const char*>(r.data.data()),
                                                    static_cast<qsizetype>(r.data.size()))});
    }
  } else {
    // A bare byte stream: one chunk per frame, timed by the sample frames' device clock.
    const qint64 start_us = hostNow_us();
    std::vector<protocol::DecodedFrame> frames;
    protocol::Decoder decoder;
    decoder.feed(bytes, frames);
    decoder.finish(frames);
    std::size_t from = 0;
    qint64 t = 0;
    bool haveDevice = false;
    std::uint64_t lastDevice_us = 0;
    for (const auto& fr : frames) {
      if (const auto* s = fr.sample(); s != nullptr) {
        (void)s;
        if (haveDevice && !fr.newBoot && fr.deviceTime_us >= lastDevice_us) {
          t += static_cast<qint64>(fr.deviceTime_us - lastDevice_us);
        }
        haveDevice = true;
        lastDevice_us = fr.deviceTime_us;
      }
      const std::size_t to = static_cast<std::size_t>(fr.streamOffset + fr.wireBytes);
      if (to <= from) continue;
      m_chunks.push_back(
          {start_us + t, all.mid(static_cast<qsizetype>(from), static_cast<qsizetype>(to - from))});
      from = to;
    }
    if (from < bytes.size()) {
      m_chunks.push_back({start_us + t, all.mid(static_cast<qsizetype>(from))});
    }
  }
  setState(TransportState::Connected);
  m_clock.start();
  m_timer.start(m_options.realTime ? 2 : 0);
}

void ReplayTransport::close() {
  m_timer.stop();
  if (state() != TransportState::Finished && state() != TransportState::Failed) {
    setState(TransportState::Closed);
  }
}

void ReplayTransport::write(const QByteArray& bytes) {
  qCDebug(lcAcquisition) << description() << "ignores" << bytes.size() << "written bytes";
}

void ReplayTransport::step() {
  if (m_options.realTime) {
    const qint64 first = m_chunks.empty() ? 0 : m_chunks.front().hostTime_us;
    const double elapsed_us = m_clock.nsecsElapsed() / 1000.0 * std::max(m_options.speed, 1e-3);
    while (m_next < m_chunks.size() && m_chunks[m_next].hostTime_us - first <= elapsed_us) {
      emit bytesReceived(m_chunks[m_next].bytes, m_chunks[m_next].hostTime_us);
      ++m_next;
    }
  } else {
    // Coalesce small chunks up to chunkBytes per turn; each keeps its own host time.
    qsizetype sent = 0;
    while (m_next < m_chunks.size() && sent < m_options.chunkBytes) {
      sent += m_chunks[m_next].bytes.size();
      emit bytesReceived(m_chunks[m_next].bytes, m_chunks[m_next].hostTime_us);
      ++m_next;
    }
  }
  if (m_next >= m_chunks.size()) {
    m_timer.stop();
    setState(TransportState::Finished);
  }
}

}  // namespace turmell::acquisition
