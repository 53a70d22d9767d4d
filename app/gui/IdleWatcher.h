#pragma once

#include <QApplication>
#include <QEvent>
#include <QObject>
#include <QTimer>

// Emits idle() once the application has had no key press, mouse movement or click for
// `interval` ms (the idle lock, issue 18). Watches every window of the application through an
// event filter; 0 ms never fires.
namespace turmell::app {

class IdleWatcher : public QObject {
  Q_OBJECT

 public:
  explicit IdleWatcher(QObject* parent = nullptr) : QObject(parent) {
    m_timer.setSingleShot(true);
    connect(&m_timer, &QTimer::timeout, this, &IdleWatcher::idle);
    qApp->installEventFilter(this);
  }
  ~IdleWatcher() override { qApp->removeEventFilter(this); }

  void setInterval(int ms) {
    m_interval = ms;
    restart();
  }
  int interval() const { return m_interval; }
  void restart() {
    if (m_interval > 0)
      m_timer.start(m_interval);
    else
      m_timer.stop();
  }

 signals:
  void idle();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    switch (event->type()) {
      case QEvent::KeyPress:
      case QEvent::MouseButtonPress:
      case QEvent::MouseMove:
      case QEvent::Wheel:
      case QEvent::TouchBegin:
        if (m_interval > 0) m_timer.start(m_interval);
        break;
      default:
        break;
    }
    return QObject::eventFilter(watched, event);
  }

 private:
  QTimer m_timer;
  int m_interval = 0;
};

}  // namespace turmell::app
