#pragma once
// Review of the detected lines (step 3): one row per frame with the detector's verdict and
// why, the consensus against m, and whether the user changed it by hand. Selecting a row
// shows that frame; "Accept / reject" (or a double click) toggles it through the session.
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QWidget>

#include "ui/session_controller.h"

namespace uscal::ui {

class FrameReviewWidget : public QWidget {
  Q_OBJECT
 public:
  FrameReviewWidget(SessionController* controller, QWidget* parent = nullptr);

 signals:
  void frameSelected(int frame);

 private:
  void Refresh();
  void ToggleSelected();

  SessionController* controller_;
  QTableWidget* table_;
  QPushButton* toggle_;
  QLabel* counts_;
};

}  // namespace uscal::ui
