#pragma once
// Mouse editing of the ROI over the image (Prager 1998, Appendix: "the graphical interface
// also allows the user to draw the ROI"): draw a rectangle (drag), a polygon (click the
// vertices, double-click or click the first vertex to close) or a sector (drag from the
// apex to a point of the outer arc), then drag any handle or the whole shape. Works in image
// coordinates; the view converts mouse positions and says how far a handle may be grabbed.
// The shape geometry itself lives in core (RoiShape): this class only maps gestures to it.
#include <QPainter>
#include <QTransform>
#include <optional>
#include <vector>

#include "core/session/roi_shape.h"

namespace uscal::ui {

enum class RoiTool { kEdit, kDrawRectangle, kDrawPolygon, kDrawSector };

class RoiEditor {
 public:
  void SetShape(std::optional<RoiShape> shape);
  const std::optional<RoiShape>& shape() const { return shape_; }
  // Starting a drawing tool discards a half-drawn shape; kEdit edits the current one.
  void SetTool(RoiTool tool);
  RoiTool tool() const { return tool_; }
  bool drawing() const { return !draft_.empty(); }

  // Mouse gestures in image pixels; `grab` is the handle pick radius in pixels. Each
  // returns true when the finished shape changed (the view then reports it).
  bool Press(const Eigen::Vector2d& at, double grab);
  void Move(const Eigen::Vector2d& at);
  bool Release(const Eigen::Vector2d& at);
  bool DoubleClick(const Eigen::Vector2d& at, double grab);
  // Drops a half-drawn shape (Escape).
  void CancelDrawing();

  // Outline, handles and the shape being drawn, with `image_to_widget` (handles keep their
  // size on screen).
  void Paint(QPainter* painter, const QTransform& image_to_widget) const;

 private:
  bool ClosePolygon();
  std::optional<RoiShape> DraftShape() const;

  std::optional<RoiShape> shape_;
  RoiTool tool_ = RoiTool::kEdit;
  // Points of the shape being drawn (rectangle: 2 corners; polygon: the vertices so far;
  // sector: apex and the outer point), plus where the mouse is.
  std::vector<Eigen::Vector2d> draft_;
  Eigen::Vector2d cursor_ = Eigen::Vector2d::Zero();
  // The edit in progress: a handle index, or -1 to move the whole shape.
  std::optional<int> dragging_;
  Eigen::Vector2d drag_from_ = Eigen::Vector2d::Zero();
  bool drag_changed_ = false;
};

}  // namespace uscal::ui
