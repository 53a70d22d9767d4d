#pragma once

#include <QMainWindow>

namespace turmell::ui {

// The application's main window. It shows what the core computes and owns no logic of its own;
// app/ hands it the objects it works with.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
};

}  // namespace turmell::ui
