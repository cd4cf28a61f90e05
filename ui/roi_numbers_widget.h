#pragma once
// The ROI as numbers beside the handles (issue 18): origin x, y and size width, height in
// pixels, as PLUS writes a clip rectangle (ClipRectangleOrigin 225 40, ClipRectangleSize 350
// 510) and as `uscal detect-lines --roi X,Y,W,H` takes it. Typing a rectangle sends it to
// the session like a drawn one, cut at the image's border (a refused one snaps back); a
// polygon or a sector shows its bounding numbers read-only.
#include <QLabel>
#include <QSpinBox>
#include <QWidget>

#include "ui/session_controller.h"

namespace uscal::ui {

class RoiNumbersWidget : public QWidget {
  Q_OBJECT
 public:
  RoiNumbersWidget(SessionController* controller, QWidget* parent = nullptr);

 private:
  void ShowDocument();
  void Send();

  SessionController* controller_;
  QSpinBox* x_;
  QSpinBox* y_;
  QSpinBox* width_;
  QSpinBox* height_;
  QLabel* note_;
};

}  // namespace uscal::ui
