#include "ui/frame_status_strip.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace uscal::ui {

FrameStatusStrip::FrameStatusStrip(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(18);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setToolTip("Frames: grey left, green annotated, amber skipped, red tick: large residual. Click to go there.");
}

void FrameStatusStrip::SetStatuses(std::vector<FrameStatus> statuses, std::vector<bool> suspicious,
                                   int current) {
  statuses_ = std::move(statuses);
  suspicious_ = std::move(suspicious);
  current_ = current;
  update();
}

int FrameStatusStrip::FrameAt(double x) const {
  if (statuses_.empty() || width() <= 0) return -1;
  const int n = static_cast<int>(statuses_.size());
  return std::clamp(static_cast<int>(std::floor(x / width() * n)), 0, n - 1);
}

QPoint FrameStatusStrip::CellCentre(int frame) const {
  const double cell = statuses_.empty() ? 0 : width() / static_cast<double>(statuses_.size());
  return QPoint(static_cast<int>((frame + 0.5) * cell), height() / 2);
}

void FrameStatusStrip::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(40, 40, 46));
  const int n = static_cast<int>(statuses_.size());
  if (n == 0) return;
  const double cell = width() / static_cast<double>(n);
  for (int i = 0; i < n; ++i) {
    QColor colour(95, 95, 105);
    if (statuses_[i] == FrameStatus::kAnnotated) colour = QColor(70, 190, 90);
    if (statuses_[i] == FrameStatus::kSkipped) colour = QColor(230, 170, 40);
    const QRectF box(i * cell, 2, std::max(1.0, cell - (cell > 4 ? 1 : 0)), height() - 4);
    painter.fillRect(box, colour);
    if (i < static_cast<int>(suspicious_.size()) && suspicious_[i]) {
      painter.fillRect(QRectF(box.left(), 2, box.width(), 4), QColor(255, 60, 60));
    }
  }
  if (current_ >= 0 && current_ < n) {
    painter.setPen(QPen(Qt::white, 2));
    painter.drawRect(QRectF(current_ * cell, 1, std::max(2.0, cell), height() - 2));
  }
}

void FrameStatusStrip::mousePressEvent(QMouseEvent* event) {
  const int frame = FrameAt(event->position().x());
  if (frame >= 0) emit frameClicked(frame);
}

}  // namespace uscal::ui
