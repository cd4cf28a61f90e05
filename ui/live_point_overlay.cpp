#include "ui/live_point_overlay.h"

#include <QEvent>
#include <QPainter>

#include "ui/image_view.h"

namespace uscal::ui {

namespace {

const QColor kDot(80, 230, 120);
const QColor kCandidate(170, 170, 180);
const QColor kSuggestion(255, 210, 60);

}  // namespace

LivePointOverlay::LivePointOverlay(ImageView* view) : QWidget(view), view_(view) {
  setObjectName("livePointOverlay");
  setAttribute(Qt::WA_TransparentForMouseEvents);
  setAttribute(Qt::WA_NoSystemBackground);
  setGeometry(view->rect());
  view->installEventFilter(this);  // follows the view's size
}

bool LivePointOverlay::eventFilter(QObject* watched, QEvent* event) {
  if (watched == view_ && event->type() == QEvent::Resize) setGeometry(view_->rect());
  return QWidget::eventFilter(watched, event);
}

void LivePointOverlay::SetFrame(const std::optional<LiveSegmentedFrame>& frame,
                                long long confirmed) {
  frame_ = frame;
  if (frame_ && frame_->features == LiveFeatures::kLines) frame_.reset();
  confirmed_ = confirmed;
  update();
}

QString LivePointOverlay::Caption() const {
  if (!frame_) return {};
  if (frame_->features == LiveFeatures::kWireDots) {
    return frame_->wires.ok()
               ? QString("%1 labelled dots").arg(frame_->wires.dots.size())
               : QString("not segmented: %1").arg(QString::fromStdString(frame_->wires.status));
  }
  const QString kept = QString(" (%1 confirmed)").arg(confirmed_);
  return frame_->suggestions.empty() ? "no cross suggested in this frame" + kept
                                     : "press space or the pedal to confirm" + kept;
}

void LivePointOverlay::paintEvent(QPaintEvent*) {
  if (!frame_) return;
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  const QTransform to_widget = view_->ImageToWidget();
  auto at = [&to_widget](double u, double v) { return to_widget.map(QPointF(u, v)); };
  QPointF caption_at(12, 22);
  if (frame_->features == LiveFeatures::kWireDots) {
    const WireSegmentation& wires = frame_->wires;
    painter.setPen(QPen(kCandidate, 1));
    for (const DotCandidate& candidate : wires.candidates) {
      painter.drawEllipse(at(candidate.position.x(), candidate.position.y()), 3, 3);
    }
    painter.setPen(QPen(kDot, 2));
    for (const LabelledWireDot& dot : wires.dots) {
      const QPointF p = at(dot.position.x(), dot.position.y());
      painter.drawEllipse(p, 6, 6);
      painter.drawText(p + QPointF(8, -8), QString::fromStdString(dot.label));
    }
  } else if (!frame_->suggestions.empty()) {
    const PointTargetCandidate& best = frame_->suggestions.front();
    const QPointF p = at(best.u, best.v);
    painter.setPen(QPen(kSuggestion, 2));
    painter.drawEllipse(p, 10, 10);
    painter.drawLine(p + QPointF(-16, 0), p + QPointF(-6, 0));
    painter.drawLine(p + QPointF(6, 0), p + QPointF(16, 0));
    painter.drawLine(p + QPointF(0, -16), p + QPointF(0, -6));
    painter.drawLine(p + QPointF(0, 6), p + QPointF(0, 16));
    caption_at = p + QPointF(18, -14);
  }
  const QString caption = Caption();
  const QRectF band(caption_at.x() - 4, caption_at.y() - painter.fontMetrics().ascent() - 3,
                    painter.fontMetrics().horizontalAdvance(caption) + 8,
                    painter.fontMetrics().height() + 6);
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(0, 0, 0, 160));
  painter.drawRect(band);
  painter.setPen(frame_->features == LiveFeatures::kWireDots ? kDot : kSuggestion);
  painter.drawText(caption_at, caption);
}

}  // namespace uscal::ui
