#include "ui/roi_numbers_widget.h"

#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace uscal::ui {

RoiNumbersWidget::RoiNumbersWidget(SessionController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  auto box = [this](const char* name, const char* tip) {
    auto* spin = new QSpinBox(this);
    spin->setObjectName(name);
    spin->setRange(0, 100000);
    spin->setKeyboardTracking(false);  // one request per finished number
    spin->setToolTip(tip);
    connect(spin, qOverload<int>(&QSpinBox::valueChanged), this, &RoiNumbersWidget::Send);
    return spin;
  };
  x_ = box("roiX", "Left column of the rectangle, pixels");
  y_ = box("roiY", "Top row of the rectangle, pixels");
  width_ = box("roiWidth", "Width, pixels");
  height_ = box("roiHeight", "Height, pixels");
  note_ = new QLabel(this);
  note_->setObjectName("roiNumbersNote");
  note_->setWordWrap(true);
  note_->setStyleSheet("QLabel { color: #555; }");
  auto* row = new QHBoxLayout;
  row->setContentsMargins(0, 0, 0, 0);
  for (auto [label, spin] : {std::pair{"x", x_}, std::pair{"y", y_}, std::pair{"w", width_},
                             std::pair{"h", height_}}) {
    row->addWidget(new QLabel(label, this));
    row->addWidget(spin, 1);
  }
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(row);
  layout->addWidget(note_);
  connect(controller_, &SessionController::documentChanged, this, &RoiNumbersWidget::ShowDocument);
  connect(controller_, &SessionController::stateChanged, this, &RoiNumbersWidget::ShowDocument);
  ShowDocument();
}

void RoiNumbersWidget::ShowDocument() {
  const std::optional<RoiShape>& roi = controller_->session().document().roi;
  const bool editable = controller_->Accepts(SessionInput::kRequestSetRoi) && roi.has_value();
  const bool rectangle = roi && roi->kind == RoiKind::kRectangle;
  int x = 0, y = 0, w = 0, h = 0;
  if (rectangle) {
    x = roi->rectangle.x, y = roi->rectangle.y, w = roi->rectangle.width, h = roi->rectangle.height;
  } else if (roi) {
    // The bounding box of the handles (a sector's arc ends and apex: close enough to read).
    double left = 1e9, top = 1e9, right = -1e9, bottom = -1e9;
    for (const Eigen::Vector2d& p : roi->Handles()) {
      left = std::min(left, p.x()), right = std::max(right, p.x());
      top = std::min(top, p.y()), bottom = std::max(bottom, p.y());
    }
    x = static_cast<int>(std::floor(left)), y = static_cast<int>(std::floor(top));
    w = static_cast<int>(std::ceil(right - left)), h = static_cast<int>(std::ceil(bottom - top));
  }
  for (auto [spin, value] : {std::pair{x_, x}, std::pair{y_, y}, std::pair{width_, w},
                             std::pair{height_, h}}) {
    const QSignalBlocker block(spin);
    spin->setValue(value);
    spin->setEnabled(editable && rectangle);
  }
  note_->setVisible(roi && !rectangle);
  if (roi && !rectangle) {
    note_->setText(QString("A %1: its handles span these numbers. Press Rectangle to type a "
                           "rectangle instead.").arg(RoiKindName(roi->kind)));
  }
}

void RoiNumbersWidget::Send() {
  // Cut at the image's border: typing the origin before the size (225, then 350) must not
  // be refused for the old size that no longer fits.
  const auto sequence = controller_->session().sequence();
  const int x = x_->value(), y = y_->value();
  const int width = sequence ? std::min(width_->value(), sequence->width - x) : width_->value();
  const int height =
      sequence ? std::min(height_->value(), sequence->height - y) : height_->value();
  const RoiShape typed = RoiShape::Rectangle(x, y, width, height);
  // A refused rectangle (empty, the origin outside the image) snaps back; the banner says
  // why. An accepted one is shown as cut.
  controller_->session().RequestSetRoi(typed);
  ShowDocument();
}

}  // namespace uscal::ui
