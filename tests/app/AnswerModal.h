#pragma once

// Answers the next modal dialog of type T for the app tests: exec() blocks the caller, so a timer
// polls for the dialog and runs `answer` on it. The returned flag says whether it came.
#include <QApplication>
#include <QTimer>
#include <functional>
#include <memory>

namespace turmell::test {

template <typename T>
std::shared_ptr<bool> answerNextModal(std::function<void(T&)> answer) {
  auto answered = std::make_shared<bool>(false);
  auto* poll = new QTimer(qApp);
  poll->setInterval(50);
  QObject::connect(poll, &QTimer::timeout, [poll, answered, answer] {
    auto* dialog = qobject_cast<T*>(QApplication::activeModalWidget());
    if (!dialog || !dialog->isVisible()) return;
    poll->stop();
    poll->deleteLater();
    answer(*dialog);
    *answered = true;
  });
  poll->start();
  return answered;
}

}  // namespace turmell::test
