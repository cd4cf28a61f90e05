#include "ui/main_window.h"

#include <QLabel>

namespace uscal::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle("uscal-studio");
  setCentralWidget(new QLabel("uscal-studio", this));
  resize(1280, 800);
}

}  // namespace uscal::ui
