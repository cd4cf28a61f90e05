#include "ui/image_view.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <array>
#include <cmath>

#include "ui/detection_overlay.h"

namespace uscal::ui {

ImageView::ImageView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(320, 240);
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setAutoFillBackground(false);
}

void ImageView::SetImage(const GrayImage& image) {
  const bool same_size = image.width() == image_.width() && image.height() == image_.height();
  image_ = image;
  ++image_serial_;
  if (image_.empty()) {
    qimage_ = QImage();
  } else {
    // No copy: the QImage reads the sequence's pixels, which image_ keeps alive.
    qimage_ = QImage(image_.data(), image_.width(), image_.height(), image_.width(),
                     QImage::Format_Indexed8);
    RebuildColourTable();
  }
  if (!same_size) ResetView();
  update();
}

void ImageView::SetRoi(const std::optional<RoiShape>& roi) {
  editor_.SetShape(roi);
  update();
}

void ImageView::SetRoiEditable(bool editable) {
  roi_editable_ = editable;
  if (!editable) editor_.SetTool(RoiTool::kEdit);
  update();
}

void ImageView::SetRoiTool(RoiTool tool) {
  editor_.SetTool(tool);
  setCursor(tool == RoiTool::kEdit ? Qt::ArrowCursor : Qt::CrossCursor);
  update();
}

void ImageView::SetDetection(const std::optional<LineDetection>& detection, double fraction_p,
                             std::optional<bool> by_hand) {
  detection_ = detection;
  fraction_p_ = fraction_p;
  by_hand_ = by_hand;
  update();
}

void ImageView::SetWindowLevel(double window, double level) {
  automatic_window_ = false;
  window_ = std::clamp(window, 1.0, 512.0);
  level_ = std::clamp(level, 0.0, 255.0);
  RebuildColourTable();
  update();
  emit windowLevelChanged(window_, level_);
}

void ImageView::ResetView() {
  zoom_ = 1;
  pan_ = QPointF(0, 0);
  AutoWindowLevel();
}

void ImageView::AutoWindowLevel() {
  automatic_window_ = true;
  window_ = 255;
  level_ = 127.5;
  if (!image_.empty()) {
    // Display only: a histogram of the shown frame's grey levels, nothing the session uses.
    std::array<long long, 256> histogram{};
    const uint8_t* pixel = image_.data();
    const long long count = static_cast<long long>(image_.width()) * image_.height();
    for (long long i = 0; i < count; ++i) ++histogram[pixel[i]];
    const auto level_at = [&](double percentile) {
      const long long wanted = static_cast<long long>(percentile / 100 * (count - 1));
      long long seen = 0;
      for (int grey = 0; grey < 256; ++grey) {
        seen += histogram[grey];
        if (seen > wanted) return grey;
      }
      return 255;
    };
    const int low = level_at(kLowPercentile), high = level_at(kHighPercentile);
    window_ = std::max(high - low, 1);
    level_ = (low + high) / 2.0;
  }
  RebuildColourTable();
  update();
  emit windowLevelChanged(window_, level_);
}

QString ImageView::WindowLevelText() const {
  return QString("grey %1-%2 (%3)")
      .arg(std::max(0.0, level_ - window_ / 2), 0, 'f', 0)
      .arg(std::min(255.0, level_ + window_ / 2), 0, 'f', 0)
      .arg(automatic_window_ ? "automatic; right-drag to change"
                             : "by hand; A: automatic");
}

void ImageView::RebuildColourTable() {
  if (qimage_.isNull()) return;
  QVector<QRgb> table(256);
  const double low = level_ - window_ / 2;
  for (int i = 0; i < 256; ++i) {
    const int grey = static_cast<int>(std::clamp((i - low) / window_ * 255.0, 0.0, 255.0));
    table[i] = qRgb(grey, grey, grey);
    table_[i] = table[i];
  }
  ++table_serial_;
  qimage_.setColorTable(table);
}

QTransform ImageView::ImageToWidget() const {
  if (image_.empty()) return QTransform();
  const double fit = std::min(width() / static_cast<double>(image_.width()),
                              height() / static_cast<double>(image_.height()));
  const double scale = fit * zoom_;
  // Image centre at the widget centre, plus the pan; pixel centres at integer coordinates.
  const QPointF centre((image_.width() - 1) / 2.0, (image_.height() - 1) / 2.0);
  QTransform transform;
  transform.translate(width() / 2.0 + pan_.x(), height() / 2.0 + pan_.y());
  transform.scale(scale, scale);
  transform.translate(-centre.x(), -centre.y());
  return transform;
}

Eigen::Vector2d ImageView::WidgetToImage(const QPointF& point) const {
  const QPointF p = ImageToWidget().inverted().map(point);
  return {p.x(), p.y()};
}

void ImageView::SetEmptyText(const QString& text) {
  empty_text_ = text;
  update();
}

double ImageView::GrabRadius() const {
  const double scale = ImageToWidget().m11();
  return scale > 0 ? 8.0 / scale : 8.0;
}

void ImageView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(20, 20, 24));
  if (qimage_.isNull()) {
    painter.setPen(QColor(180, 180, 190));
    // Wrapped inside a margin: the pane may be narrow (its divider dragged toward the
    // controls to give a tab room).
    painter.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                     empty_text_);
    return;
  }
  if (painted_serial_ != image_serial_) {
    painted_serial_ = image_serial_;
    ++new_images_painted_;
  }
  const QTransform transform = ImageToWidget();  // a scale and a shift: pixel (u, v) at
  const ScreenKey key{image_serial_, table_serial_, transform.m11(), transform.dx(),
                      transform.dy(), rect()};  // (dx + scale u, dy + scale v)
  if (!(key == screen_key_)) {
    screen_rect_ = RenderGrayImage(image_, table_, key.scale, key.offset_x, key.offset_y,
                                   key.target, &screen_);
    screen_key_ = key;
  }
  if (!screen_rect_.isEmpty()) painter.drawImage(screen_rect_.topLeft(), screen_);
  if (detection_) PaintLineDetection(&painter, transform, *detection_, fraction_p_, by_hand_);
  editor_.Paint(&painter, transform);
  // The window/level readout, bottom left, on a dark band.
  const QString readout = WindowLevelText();
  const QRectF band(6, height() - painter.fontMetrics().height() - 12,
                    painter.fontMetrics().horizontalAdvance(readout) + 12,
                    painter.fontMetrics().height() + 6);
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(0, 0, 0, 150));
  painter.drawRect(band);
  painter.setPen(QColor(200, 200, 210));
  painter.drawText(band, Qt::AlignCenter, readout);
}

void ImageView::mousePressEvent(QMouseEvent* event) {
  drag_last_ = event->position();
  if (event->button() == Qt::MiddleButton) {
    drag_ = Drag::kPan;
  } else if (event->button() == Qt::RightButton) {
    drag_ = Drag::kWindowLevel;
  } else if (event->button() == Qt::LeftButton && roi_editable_ && !image_.empty()) {
    drag_ = Drag::kRoi;
    if (editor_.Press(WidgetToImage(event->position()), GrabRadius())) {
      emit roiEdited(*editor_.shape());
    }
  }
  update();
}

void ImageView::mouseMoveEvent(QMouseEvent* event) {
  const QPointF delta = event->position() - drag_last_;
  drag_last_ = event->position();
  switch (drag_) {
    case Drag::kPan: pan_ += delta; break;
    case Drag::kWindowLevel: SetWindowLevel(window_ + delta.x(), level_ - delta.y()); break;
    case Drag::kRoi:
    case Drag::kNone: editor_.Move(WidgetToImage(event->position())); break;
  }
  update();
}

void ImageView::mouseReleaseEvent(QMouseEvent* event) {
  if (drag_ == Drag::kRoi && event->button() == Qt::LeftButton) {
    if (editor_.Release(WidgetToImage(event->position()))) {
      setCursor(Qt::ArrowCursor);
      emit roiEdited(*editor_.shape());
    }
  }
  drag_ = Drag::kNone;
  update();
}

void ImageView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton && roi_editable_ &&
      editor_.DoubleClick(WidgetToImage(event->position()), GrabRadius())) {
    setCursor(Qt::ArrowCursor);
    emit roiEdited(*editor_.shape());
  }
  update();
}

void ImageView::wheelEvent(QWheelEvent* event) {
  if (image_.empty()) return;
  // Zoom about the cursor: the image point under it stays under it.
  const Eigen::Vector2d under = WidgetToImage(event->position());
  const double factor = std::pow(1.0015, event->angleDelta().y());
  zoom_ = std::clamp(zoom_ * factor, 0.2, 40.0);
  const QPointF moved = ImageToWidget().map(QPointF(under.x(), under.y()));
  pan_ += event->position() - moved;
  update();
}

void ImageView::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_A && event->modifiers() == Qt::NoModifier && !image_.empty()) {
    AutoWindowLevel();
    return;
  }
  if (event->key() == Qt::Key_Escape && editor_.drawing()) {
    editor_.CancelDrawing();
    update();
    return;
  }
  QWidget::keyPressEvent(event);
}

}  // namespace uscal::ui
