#include "ui/annotation_view.h"

#include <QLineF>
#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace uscal::ui {

namespace {

constexpr int kMagnifierSize = 200;  // widget pixels
constexpr int kMagnifierMargin = 10;

}  // namespace

std::optional<AnnotationCommand> AnnotationCommandForKey(const QKeyEvent& event) {
  if (event.matches(QKeySequence::Undo)) return AnnotationCommand::kUndo;
  if (event.matches(QKeySequence::Redo)) return AnnotationCommand::kRedo;
  const Qt::KeyboardModifiers mods = event.modifiers() & ~Qt::KeypadModifier;
  if (event.key() == Qt::Key_Y && mods == Qt::ControlModifier) return AnnotationCommand::kRedo;
  if (event.key() == Qt::Key_Z && mods == (Qt::ControlModifier | Qt::ShiftModifier)) {
    return AnnotationCommand::kRedo;
  }
  if (mods != Qt::NoModifier && mods != Qt::ShiftModifier) return std::nullopt;
  switch (event.key()) {
    case Qt::Key_Right:
    case Qt::Key_N: return AnnotationCommand::kNext;
    case Qt::Key_Left:
    case Qt::Key_P: return AnnotationCommand::kPrevious;
    case Qt::Key_S: return AnnotationCommand::kSkip;
    case Qt::Key_U:
    case Qt::Key_Tab: return AnnotationCommand::kNextUnannotated;
    case Qt::Key_Return:
    case Qt::Key_Enter: return AnnotationCommand::kAcceptSuggestion;
    default: return std::nullopt;
  }
}

AnnotationView::AnnotationView(QWidget* parent) : ImageView(parent) {
  setCursor(Qt::CrossCursor);
}

void AnnotationView::SetOverlay(AnnotationOverlay overlay) {
  overlay_ = std::move(overlay);
  update();
}

QRect AnnotationView::MagnifierRect() const {
  if (!cursor_ || shown_image().isNull()) return {};
  // Top right, or top left when the cursor is under the top-right corner.
  const int right_x = width() - kMagnifierSize - kMagnifierMargin;
  const bool cursor_there = cursor_->x() > right_x - kMagnifierMargin &&
                            cursor_->y() < kMagnifierSize + 2 * kMagnifierMargin;
  return QRect(cursor_there ? kMagnifierMargin : right_x, kMagnifierMargin, kMagnifierSize,
               kMagnifierSize);
}

void AnnotationView::ShowMagnifierAt(double u, double v) {
  cursor_ = ImageToWidget().map(QPointF(u, v));
  update();
}

void AnnotationView::PaintMarks(QPainter* painter, const QTransform& image_to_widget) const {
  painter->save();
  painter->setRenderHint(QPainter::Antialiasing);
  if (overlay_.suggestion) {
    const QPointF at = image_to_widget.map(QPointF(overlay_.suggestion->u, overlay_.suggestion->v));
    QPen pen(QColor(0, 220, 255), 1.5, Qt::DashLine);
    painter->setPen(pen);
    painter->setBrush(Qt::NoBrush);
    painter->drawEllipse(at, 9, 9);
    painter->drawPoint(at);
  }
  for (const AnnotatedPoint& point : overlay_.annotation.points) {
    const bool dragged = drag_ && drag_->moved && drag_->label == point.label && cursor_;
    const QPointF at = dragged ? *cursor_ : image_to_widget.map(QPointF(point.u, point.v));
    // A residual that stands out is what a wrong click looks like: red.
    const PointResidual* residual = nullptr;
    for (const PointResidual& r : overlay_.residuals) {
      if (r.label == point.label && r.u == point.u && r.v == point.v) residual = &r;
    }
    const bool suspicious = residual && overlay_.stands_out_above_mm > 0 &&
                            residual->residual_mm > overlay_.stands_out_above_mm;
    const QColor colour = suspicious               ? QColor(255, 70, 70)
                          : point.from_suggestion ? QColor(255, 200, 40)
                                                  : QColor(120, 255, 90);
    painter->setPen(QPen(QColor(0, 0, 0, 160), 4));
    painter->drawLine(at + QPointF(-8, 0), at + QPointF(8, 0));
    painter->drawLine(at + QPointF(0, -8), at + QPointF(0, 8));
    painter->setPen(QPen(colour, 1.5));
    painter->drawLine(at + QPointF(-8, 0), at + QPointF(8, 0));
    painter->drawLine(at + QPointF(0, -8), at + QPointF(0, 8));
    QString text = QString::fromStdString(point.label);
    if (residual) {
      text += QString(text.isEmpty() ? "%1 mm" : " %1 mm").arg(residual->residual_mm, 0, 'f', 2);
    }
    if (!text.isEmpty()) painter->drawText(at + QPointF(10, -8), text);
  }
  painter->restore();
}

void AnnotationView::PaintMagnifier(QPainter* painter) const {
  const QRect box = MagnifierRect();
  if (box.isEmpty()) return;
  const QTransform view = ImageToWidget();
  const QPointF under = view.inverted().map(*cursor_);
  // The magnifier's own image-to-widget transform: the point under the cursor at the box's
  // centre, kMagnification times the view's scale.
  QTransform magnified;
  magnified.translate(box.center().x() + 0.5, box.center().y() + 0.5);
  magnified.scale(view.m11() * kMagnification, view.m22() * kMagnification);
  magnified.translate(-under.x(), -under.y());
  painter->save();
  painter->setClipRect(box);
  painter->fillRect(box, QColor(20, 20, 24));
  painter->save();
  painter->setTransform(magnified, true);
  const QImage& image = shown_image();
  painter->drawImage(QRectF(-0.5, -0.5, image.width(), image.height()), image);
  painter->restore();
  PaintMarks(painter, magnified);
  const QPointF centre(box.center().x() + 0.5, box.center().y() + 0.5);
  painter->setPen(QPen(QColor(255, 220, 0, 200), 1));
  painter->drawLine(centre + QPointF(-14, 0), centre + QPointF(-4, 0));
  painter->drawLine(centre + QPointF(4, 0), centre + QPointF(14, 0));
  painter->drawLine(centre + QPointF(0, -14), centre + QPointF(0, -4));
  painter->drawLine(centre + QPointF(0, 4), centre + QPointF(0, 14));
  painter->setClipping(false);
  painter->setPen(QPen(QColor(255, 220, 0), 2));
  painter->drawRect(box);
  painter->drawText(box.adjusted(6, 0, 0, -4), Qt::AlignBottom | Qt::AlignLeft,
                    QString("(%1, %2) x%3")
                        .arg(under.x(), 0, 'f', 1)
                        .arg(under.y(), 0, 'f', 1)
                        .arg(kMagnification));
  painter->restore();
}

void AnnotationView::paintEvent(QPaintEvent* event) {
  ImageView::paintEvent(event);
  if (shown_image().isNull()) return;
  QPainter painter(this);
  PaintMarks(&painter, ImageToWidget());
  if (overlay_.annotation.skipped) {
    painter.setPen(QColor(255, 190, 60));
    painter.drawText(rect().adjusted(10, 10, -10, -10), Qt::AlignBottom | Qt::AlignLeft,
                     overlay_.skipped_reason.isEmpty() ? QString("skipped: no target visible")
                                                       : overlay_.skipped_reason);
  }
  PaintMagnifier(&painter);
}

void AnnotationView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton && !shown_image().isNull()) {
    const QTransform view = ImageToWidget();
    for (const AnnotatedPoint& point : overlay_.annotation.points) {
      const QPointF mark = view.map(QPointF(point.u, point.v));
      if (QLineF(mark, event->position()).length() <= kGrabPx) {
        drag_ = Drag{point.label, event->position(), false};
        return;
      }
    }
    // Not rounded: the click's own position in image coordinates.
    const Eigen::Vector2d at = WidgetToImage(event->position());
    emit pointClicked(at.x(), at.y());
    return;
  }
  ImageView::mousePressEvent(event);
}

void AnnotationView::mouseMoveEvent(QMouseEvent* event) {
  cursor_ = event->position();
  if (drag_ && QLineF(drag_->pressed, event->position()).length() > 2) drag_->moved = true;
  if (drag_) update();
  ImageView::mouseMoveEvent(event);
}

void AnnotationView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || !drag_) return ImageView::mouseReleaseEvent(event);
  const Drag drag = *drag_;
  drag_.reset();
  const Eigen::Vector2d at = WidgetToImage(drag.moved ? event->position() : drag.pressed);
  // A press on a point without moving is a click there, as before.
  if (drag.moved) {
    emit pointDragged(QString::fromStdString(drag.label), at.x(), at.y());
  } else {
    emit pointClicked(at.x(), at.y());
  }
}

void AnnotationView::leaveEvent(QEvent* event) {
  cursor_.reset();
  update();
  ImageView::leaveEvent(event);
}

void AnnotationView::keyPressEvent(QKeyEvent* event) {
  if (const auto command = AnnotationCommandForKey(*event)) {
    emit commandRequested(*command);
    return;
  }
  ImageView::keyPressEvent(event);
}

bool AnnotationView::focusNextPrevChild(bool) { return false; }

}  // namespace uscal::ui
