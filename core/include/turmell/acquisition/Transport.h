#pragma once

#include <QByteArray>
#include <QObject>
#include <QString>
#include <QtGlobal>

// One interface for every source of device bytes: the serial port, the simulated device and the
// replay of a recording. A transport delivers bytes with the host time they arrived, writes
// commands, and reports its state and errors as signals; it never opens a dialog and never
// throws. Host times are µs since the Unix epoch (see hostNow_us()).
namespace turmell::acquisition {

enum class TransportState {
  Closed,        // not started, or closed by the user
  Connecting,    // opening, waiting for the device's identity
  Connected,     // bytes flow
  Reconnecting,  // the link was lost (or could not be opened); retrying
  Finished,      // a replay reached its end
  Failed,        // cannot go on (wrong device, unreadable recording); see the error
};

// closed, connecting, connected, reconnecting, finished, failed.
const char* stateWord(TransportState state);

// A period without data: from the moment the link was lost to the moment bytes flowed again.
struct ConnectionGap {
  qint64 lost_us = 0;
  qint64 restored_us = 0;
};

class Transport : public QObject {
  Q_OBJECT

 public:
  explicit Transport(QObject* parent = nullptr) : QObject(parent) {}
  ~Transport() override = default;

  TransportState state() const { return m_state; }
  // One line for logs and recordings: kind and parameters ("serial /dev/ttyACM0 @ 1000000").
  virtual QString description() const = 0;

 public slots:
  // Starts delivering bytes (asynchronously: watch stateChanged).
  virtual void open() = 0;
  virtual void close() = 0;
  // Sends bytes to the device (a command's wire bytes). Dropped while not connected.
  virtual void write(const QByteArray& bytes) = 0;

 signals:
  void bytesReceived(const QByteArray& bytes, qint64 hostTime_us);
  // Emitted after write() put bytes on the link (for recorders).
  void bytesWritten(const QByteArray& bytes, qint64 hostTime_us);
  void stateChanged(turmell::acquisition::TransportState state);
  // One line naming the problem; the transport keeps its state machine going.
  void errorOccurred(const QString& message);
  // After a reconnect: the period without data.
  void gapRecorded(turmell::acquisition::ConnectionGap gap);

 protected:
  void setState(TransportState state);

 private:
  TransportState m_state = TransportState::Closed;
};

}  // namespace turmell::acquisition

Q_DECLARE_METATYPE(turmell::acquisition::TransportState)
Q_DECLARE_METATYPE(turmell::acquisition::ConnectionGap)
