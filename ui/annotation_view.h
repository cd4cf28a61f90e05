#pragma once
// The frame of a point-target scan for clicking (issue 8): an ImageView (zoom, pan,
// window/level) where the left button places the target at the click's sub-pixel image
// position, with a magnifier inset around the cursor, the detector's suggestion drawn as a
// dashed cyan ring, the clicked points as crosses with their wire and their residual in the
// running calibration (automatic ones, not yet edited, in amber), and the annotation keys
// (AnnotationCommandForKey). A press on a point and a drag moves it. The view only reports
// clicks, drags and keys; AnnotationWorkspace turns them into session requests.
#include <QKeyEvent>
#include <optional>
#include <vector>

#include "core/segmentation/point_target_detector.h"
#include "core/session/calibration_session_component.h"
#include "ui/image_view.h"

namespace uscal::ui {

enum class AnnotationCommand {
  kNext,
  kPrevious,
  kSkip,
  kUndo,
  kRedo,
  kNextUnannotated,
  kAcceptSuggestion
};

// Right/N next, Left/P previous, S skip, Ctrl+Z undo, Ctrl+Shift+Z or Ctrl+Y redo, U or Tab
// next unannotated, Enter accept the suggestion (and go on). nullopt for other keys.
std::optional<AnnotationCommand> AnnotationCommandForKey(const QKeyEvent& event);

// What the view draws over the frame.
struct AnnotationOverlay {
  std::optional<PointTargetCandidate> suggestion;
  FrameAnnotation annotation;
  std::vector<PointResidual> residuals;  // this frame's, from the running calibration
  double stands_out_above_mm = 0;        // RunningCalibration::stands_out_above_mm()
  // Why a skipped frame is skipped when the automatic segmentation rejected it.
  QString skipped_reason;
};

class AnnotationView : public ImageView {
  Q_OBJECT
 public:
  explicit AnnotationView(QWidget* parent = nullptr);

  void SetOverlay(AnnotationOverlay overlay);
  const AnnotationOverlay& overlay() const { return overlay_; }
  // Where the magnifier is drawn (empty while the cursor is outside the image).
  QRect MagnifierRect() const;
  // Puts the magnifier over image point (u, v) as if the cursor were there (demo pictures).
  void ShowMagnifierAt(double u, double v);
  // The magnifier shows the image this many times larger than the view does.
  static constexpr double kMagnification = 4;

 signals:
  void pointClicked(double u, double v);
  // A point of `label` dragged to (u, v).
  void pointDragged(const QString& label, double u, double v);
  void commandRequested(AnnotationCommand command);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  // Tab is an annotation key here, not a focus change.
  bool focusNextPrevChild(bool next) override;

 private:
  // The marks (suggestion, points, residuals) through `image_to_widget`.
  void PaintMarks(QPainter* painter, const QTransform& image_to_widget) const;
  void PaintMagnifier(QPainter* painter) const;

  AnnotationOverlay overlay_;
  std::optional<QPointF> cursor_;  // widget coordinates
  // The point under the left button's press, while it is held: dragged when it moves.
  struct Drag {
    std::string label;
    QPointF pressed;  // widget coordinates
    bool moved = false;
  };
  std::optional<Drag> drag_;
  // A point grabbed within this many widget pixels of its mark.
  static constexpr double kGrabPx = 8;
};

}  // namespace uscal::ui
