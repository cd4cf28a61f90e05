#pragma once
// The 3-D tab's page: holds the newest CalibrationScene and makes its Scene3DWidget only
// when the page is first shown. A QOpenGLWidget anywhere in a window makes Qt compose the
// whole window through OpenGL on every repaint; on a machine without a GPU (Mesa's llvmpipe)
// that composition took more CPU than everything else of a live calibration together and
// cost the Live tab a fifth of its frames (docs/live-calibration.md, "Speed"). So a user who
// never opens the 3-D view never pays for it.
#include <QWidget>
#include <optional>

#include "core/session/calibration_scene.h"

namespace uscal::ui {

class Scene3DWidget;

class Scene3DPage : public QWidget {
  Q_OBJECT
 public:
  explicit Scene3DPage(QWidget* parent = nullptr);

  // Shown at once when the view exists, else when it is made.
  void SetScene(const CalibrationScene& scene);
  // The view, made now if it was not yet (object name "sceneView").
  Scene3DWidget* view();
  bool view_made() const { return view_ != nullptr; }

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  Scene3DWidget* view_ = nullptr;
  std::optional<CalibrationScene> scene_;
};

}  // namespace uscal::ui
