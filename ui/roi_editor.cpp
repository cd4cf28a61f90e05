#include "ui/roi_editor.h"

#include <QPainterPath>
#include <cmath>

#include "core/geometry/fixed_angles.h"

namespace uscal::ui {

namespace {

QPointF ToQt(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

QPolygonF Outline(const RoiShape& shape) {
  QPolygonF polygon;
  const RegionOfInterest region = shape.ToRegion();
  for (const Eigen::Vector2d& p : region.boundary()) polygon << ToQt(p);
  return polygon;
}

// A symmetric sector from its apex and a point on its outer arc; the inner radius starts at
// a sixth of the outer one (the transducer face), the user adjusts it with its handle.
RoiShape SectorFrom(const Eigen::Vector2d& apex, const Eigen::Vector2d& outer) {
  const Eigen::Vector2d offset = outer - apex;
  const double half = std::clamp(std::abs(Degrees(std::atan2(offset.x(), offset.y()))), 5.0, 85.0);
  return RoiShape::Sector(apex, offset.norm() / 6, offset.norm(), -half, half);
}

}  // namespace

void RoiEditor::SetShape(std::optional<RoiShape> shape) {
  if (dragging_) return;  // the user's drag wins over an echo of an earlier edit
  shape_ = std::move(shape);
}

void RoiEditor::SetTool(RoiTool tool) {
  tool_ = tool;
  draft_.clear();
  dragging_.reset();
}

void RoiEditor::CancelDrawing() { draft_.clear(); }

bool RoiEditor::Press(const Eigen::Vector2d& at, double grab) {
  cursor_ = at;
  switch (tool_) {
    case RoiTool::kDrawRectangle:
    case RoiTool::kDrawSector: draft_ = {at, at}; return false;
    case RoiTool::kDrawPolygon:
      if (draft_.size() >= 3 && (at - draft_.front()).norm() <= grab) return ClosePolygon();
      draft_.push_back(at);
      return false;
    case RoiTool::kEdit: break;
  }
  if (!shape_) return false;
  const std::vector<Eigen::Vector2d> handles = shape_->Handles();
  for (size_t i = 0; i < handles.size(); ++i) {
    if ((handles[i] - at).norm() <= grab) {
      dragging_ = static_cast<int>(i);
      drag_changed_ = false;
      return false;
    }
  }
  if (shape_->ToRegion().Contains(at)) {
    dragging_ = -1;
    drag_from_ = at;
    drag_changed_ = false;
  }
  return false;
}

void RoiEditor::Move(const Eigen::Vector2d& at) {
  cursor_ = at;
  if ((tool_ == RoiTool::kDrawRectangle || tool_ == RoiTool::kDrawSector) && draft_.size() == 2) {
    draft_[1] = at;
    return;
  }
  if (!dragging_ || !shape_) return;
  if (*dragging_ >= 0) {
    shape_->MoveHandle(*dragging_, at);
  } else {
    const Eigen::Vector2d delta = at - drag_from_;
    // A rectangle moves by whole pixels: keep the remainder for the next move.
    const Eigen::Vector2d step = shape_->kind == RoiKind::kRectangle
                                     ? Eigen::Vector2d(std::round(delta.x()), std::round(delta.y()))
                                     : delta;
    shape_->Translate(step);
    drag_from_ += step;
  }
  drag_changed_ = true;
}

bool RoiEditor::Release(const Eigen::Vector2d& at) {
  Move(at);
  if ((tool_ == RoiTool::kDrawRectangle || tool_ == RoiTool::kDrawSector) && draft_.size() == 2) {
    const std::optional<RoiShape> drawn = DraftShape();
    draft_.clear();
    if (!drawn || !drawn->IsValid(nullptr)) return false;  // a click, not a drag
    shape_ = drawn;
    tool_ = RoiTool::kEdit;
    return true;
  }
  const bool changed = dragging_.has_value() && drag_changed_;
  dragging_.reset();
  return changed;
}

bool RoiEditor::DoubleClick(const Eigen::Vector2d& at, double grab) {
  (void)at;
  (void)grab;
  return tool_ == RoiTool::kDrawPolygon && ClosePolygon();
}

bool RoiEditor::ClosePolygon() {
  // A double click adds its first click as a vertex: drop repeated points.
  std::vector<Eigen::Vector2d> vertices;
  for (const Eigen::Vector2d& p : draft_) {
    if (vertices.empty() || (p - vertices.back()).norm() > 1e-6) vertices.push_back(p);
  }
  RoiShape polygon = RoiShape::Polygon(vertices);
  if (!polygon.IsValid(nullptr)) return false;
  draft_.clear();
  shape_ = std::move(polygon);
  tool_ = RoiTool::kEdit;
  return true;
}

std::optional<RoiShape> RoiEditor::DraftShape() const {
  if (draft_.size() < 2) return std::nullopt;
  switch (tool_) {
    case RoiTool::kDrawRectangle: return RoiShape::RectangleBetween(draft_[0], draft_[1]);
    case RoiTool::kDrawSector: return SectorFrom(draft_[0], draft_[1]);
    default: return std::nullopt;
  }
}

void RoiEditor::Paint(QPainter* painter, const QTransform& image_to_widget) const {
  painter->save();
  painter->setRenderHint(QPainter::Antialiasing);
  const auto draw_outline = [&](const QPolygonF& outline, const QColor& colour, bool closed) {
    QPen pen(colour, 2);
    pen.setCosmetic(true);
    painter->setPen(pen);
    painter->setBrush(Qt::NoBrush);
    if (closed) {
      painter->drawPolygon(image_to_widget.map(outline));
    } else {
      painter->drawPolyline(image_to_widget.map(outline));
    }
  };
  if (shape_ && !drawing()) {
    draw_outline(Outline(*shape_), QColor(255, 210, 60), true);
    if (tool_ == RoiTool::kEdit) {
      painter->setPen(QPen(Qt::black, 1));
      painter->setBrush(QColor(255, 210, 60));
      for (const Eigen::Vector2d& h : shape_->Handles()) {
        painter->drawRect(QRectF(image_to_widget.map(ToQt(h)) - QPointF(4, 4), QSizeF(8, 8)));
      }
    }
  }
  if (const std::optional<RoiShape> draft = DraftShape()) {
    if (draft->IsValid(nullptr)) draw_outline(Outline(*draft), QColor(120, 220, 255), true);
  } else if (tool_ == RoiTool::kDrawPolygon && !draft_.empty()) {
    QPolygonF open;
    for (const Eigen::Vector2d& p : draft_) open << ToQt(p);
    open << ToQt(cursor_);
    draw_outline(open, QColor(120, 220, 255), false);
  }
  painter->restore();
}

}  // namespace uscal::ui
