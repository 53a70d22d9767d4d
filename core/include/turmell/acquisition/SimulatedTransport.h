#pragma once

#include <QElapsedTimer>
#include <QTimer>
#include <memory>
#include <optional>

#include "turmell/acquisition/SimulatedDevice.h"
#include "turmell/acquisition/Transport.h"

// The built-in simulated Turmell-Meter behind the Transport interface: the product's default
// without hardware. It runs the SimulatedDevice on a timer, in real time or as fast as the event
// loop allows, answers commands and can simulate a disconnect (the link drops, then the "port"
// is reopened and the device reboots, as a Mega does when its port opens).
namespace turmell::acquisition {

struct SimulatedTransportOptions {
  bool realTime = true;
  int tick_ms = 5;            // timer period (real time) — bytes arrive in chunks this long
  double fastStep_ms = 50.0;  // simulated time per tick when not real time
  std::optional<double> disconnectAt_s;  // simulation time of a link loss
  double disconnectFor_s = 1.0;
  std::optional<double> stopAt_s;  // not real time: finish (state Finished) at this time
};

class SimulatedTransport : public Transport {
  Q_OBJECT

 public:
  explicit SimulatedTransport(SimulatorOptions device = {}, SimulatedTransportOptions options = {},
                              QObject* parent = nullptr);
  ~SimulatedTransport() override;

  QString description() const override;
  SimulatedDevice& device() { return *m_device; }
  const SimulatedDevice& device() const { return *m_device; }

 public slots:
  void open() override;
  void close() override;
  void write(const QByteArray& bytes) override;

 private:
  void tick();
  void deliver(const std::vector<std::uint8_t>& bytes);
  qint64 hostTime_us() const;

  SimulatedTransportOptions m_options;
  std::unique_ptr<SimulatedDevice> m_device;
  QTimer m_timer;
  QElapsedTimer m_clock;
  qint64 m_hostStart_us = 0;
  std::uint64_t m_simStart_us = 0;
  bool m_openedOnce = false;
  bool m_down = false;
  bool m_disconnectDone = false;
  qint64 m_lost_us = 0;
};

}  // namespace turmell::acquisition
