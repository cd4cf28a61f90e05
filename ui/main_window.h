#pragma once
#include <QMainWindow>

namespace uscal::ui {

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
};

}  // namespace uscal::ui
