#include "turmell/acquisition/Transport.h"

#include "turmell/acquisition/AcquisitionLog.h"

namespace turmell::acquisition {

namespace {

const int kRegistered = [] {
  qRegisterMetaType<TransportState>("turmell::acquisition::TransportState");
  qRegisterMetaType<ConnectionGap>("turmell::acquisition::ConnectionGap");
  return 0;
}();

}  // namespace

const char* stateWord(TransportState state) {
  switch (state) {
    case TransportState::Closed:
      return "closed";
    case TransportState::Connecting:
      return "connecting";
    case TransportState::Connected:
      return "connected";
    case TransportState::Reconnecting:
      return "reconnecting";
    case TransportState::Finished:
      return "finished";
    case TransportState::Failed:
      return "failed";
  }
  return "closed";
}

void Transport::setState(TransportState state) {
  (void)kRegistered;
  if (state == m_state) return;
  m_state = state;
  qCDebug(lcAcquisition) << description() << "->" << stateWord(state);
  emit stateChanged(state);
}

}  // namespace turmell::acquisition
