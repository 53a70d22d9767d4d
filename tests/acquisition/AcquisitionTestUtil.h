#pragma once

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QStandardPaths>
#include <QString>
#include <QThread>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

// Helpers for the acquisition tests: running the event loop until something happens, and a
// socat pseudo-terminal pair that can be taken away and brought back (an unplugged device).
namespace turmell::acquisition::test {

using Bytes = std::vector<std::uint8_t>;

inline QByteArray toQt(const Bytes& b) {
  return QByteArray(reinterpret_cast<const char*>(b.data()), static_cast<qsizetype>(b.size()));
}
inline std::span<const std::uint8_t> asSpan(const QByteArray& b) {
  return {reinterpret_cast<const std::uint8_t*>(b.constData()), static_cast<std::size_t>(b.size())};
}

// Runs the event loop until `done` is true or `timeout_ms` passed; returns done().
inline bool waitFor(const std::function<bool()>& done, int timeout_ms = 10000) {
  QDeadlineTimer deadline(timeout_ms);
  while (!done()) {
    if (deadline.hasExpired()) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    QThread::msleep(1);
  }
  return true;
}

// socat -d -d pty,raw,echo=0,link=A pty,raw,echo=0,link=B
class PtyPair {
 public:
  explicit PtyPair(const QString& dir) : m_a(dir + "/ttyA"), m_b(dir + "/ttyB") {}
  ~PtyPair() { stop(); }

  static bool available() { return !QStandardPaths::findExecutable("socat").isEmpty(); }

  const QString& a() const { return m_a; }
  const QString& b() const { return m_b; }

  bool start() {
    stop();
    m_process = std::make_unique<QProcess>();
    m_process->setProgram(QStandardPaths::findExecutable("socat"));
    m_process->setArguments({QStringLiteral("pty,raw,echo=0,link=") + m_a,
                             QStringLiteral("pty,raw,echo=0,link=") + m_b});
    m_process->start();
    if (!m_process->waitForStarted(5000)) return false;
    return waitFor([this] { return QFileInfo::exists(m_a) && QFileInfo::exists(m_b); }, 5000);
  }

  void stop() {
    if (!m_process) return;
    m_process->terminate();
    if (!m_process->waitForFinished(3000)) {
      m_process->kill();
      m_process->waitForFinished(3000);
    }
    m_process.reset();
    waitFor([this] { return !QFileInfo::exists(m_a) && !QFileInfo::exists(m_b); }, 3000);
  }

 private:
  QString m_a, m_b;
  std::unique_ptr<QProcess> m_process;
};

}  // namespace turmell::acquisition::test
