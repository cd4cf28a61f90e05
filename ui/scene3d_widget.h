#pragma once
// The 3-D view (architecture.md, "Qt"; shared/docs/vtk-qt6.md): VTK rendering into a Qt6
// QOpenGLWidget through vtkGenericOpenGLRenderWindow (Debian's VTK Qt module is Qt5, so it
// is never linked). Shows a CalibrationScene; the mouse rotates (left), pans (middle or
// shift+left) and zooms (wheel, right) through VTK's trackball camera style.
#include <QOpenGLWidget>
#include <memory>

#include "core/session/calibration_scene.h"

namespace uscal::ui {

class Scene3DWidget : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit Scene3DWidget(QWidget* parent = nullptr);
  ~Scene3DWidget() override;

  // Replaces what is shown and frames the camera on it.
  void SetScene(const CalibrationScene& scene);
  // Camera azimuth/elevation in degrees (tests and screenshots use it to show depth).
  void RotateCamera(double azimuth_deg, double elevation_deg);

 protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void ForwardMouse(QMouseEvent* event, unsigned long vtk_event);

  bool fit_camera_ = false;  // a new scene waits for the camera to be fitted to it

  // VTK stays inside the .cpp: no VTK header reaches the rest of ui/.
  struct Vtk;
  std::unique_ptr<Vtk> vtk_;
};

}  // namespace uscal::ui
