#pragma once

#include <QElapsedTimer>
#include <QTimer>
#include <vector>

#include "turmell/acquisition/RawStreamFile.h"
#include "turmell/acquisition/Transport.h"

// Plays a recorded stream back through the Transport interface: a recording (RawStreamWriter
// format) with its own host times, or a bare device byte stream (as `turmell-cli simulate`
// writes), paced by the device time of its sample frames. Real time or as fast as possible.
// Commands written to a replay are ignored. At the end the state becomes Finished.
namespace turmell::acquisition {

struct ReplayOptions {
  bool realTime = false;
  double speed = 1.0;     // real time only: 2 plays twice as fast
  int chunkBytes = 4096;  // as fast as possible: bytes per event-loop turn
};

class ReplayTransport : public Transport {
  Q_OBJECT

 public:
  explicit ReplayTransport(QString path, ReplayOptions options = {}, QObject* parent = nullptr);

  QString description() const override;
  // After open(): how the file was read (a damaged recording still plays what was read).
  const QString& problem() const { return m_problem; }

 public slots:
  void open() override;
  void close() override;
  void write(const QByteArray& bytes) override;

 private:
  struct Chunk {
    qint64 hostTime_us;
    QByteArray bytes;
  };
  void step();

  QString m_path;
  ReplayOptions m_options;
  QString m_problem;
  std::vector<Chunk> m_chunks;
  std::size_t m_next = 0;
  QTimer m_timer;
  QElapsedTimer m_clock;
};

}  // namespace turmell::acquisition
