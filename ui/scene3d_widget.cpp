#include "ui/scene3d_widget.h"

#include <QMouseEvent>
#include <QWheelEvent>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

namespace uscal::ui {

namespace {

vtkIdType AddPoint(vtkPoints* points, const Eigen::Vector3d& p) {
  return points->InsertNextPoint(p.x(), p.y(), p.z());
}

vtkSmartPointer<vtkPolyData> QuadsData(const std::vector<SceneQuad>& quads) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  for (const SceneQuad& quad : quads) {
    vtkIdType ids[4];
    for (int i = 0; i < 4; ++i) ids[i] = AddPoint(points, quad.corners[i]);
    polys->InsertNextCell(4, ids);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  return data;
}

vtkSmartPointer<vtkPolyData> SegmentsData(const std::vector<SceneSegment>& segments) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (const SceneSegment& segment : segments) {
    vtkIdType ids[2] = {AddPoint(points, segment.from), AddPoint(points, segment.to)};
    lines->InsertNextCell(2, ids);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetLines(lines);
  return data;
}

vtkSmartPointer<vtkPolyData> PointsData(const std::vector<Eigen::Vector3d>& positions) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> vertices;
  for (const Eigen::Vector3d& p : positions) {
    const vtkIdType id = AddPoint(points, p);
    vertices->InsertNextCell(1, &id);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetVerts(vertices);
  return data;
}

// The Tracker frame's axes, 50 mm long: x red, y green, z blue.
std::vector<SceneSegment> TrackerAxis(int axis) {
  SceneSegment segment;
  segment.to[axis] = 50;
  return {segment};
}

}  // namespace

struct Scene3DWidget::Vtk {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;

  vtkSmartPointer<vtkActor> AddActor(vtkPolyData* data, double r, double g, double b,
                                     double opacity) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(data);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(r, g, b);
    actor->GetProperty()->SetOpacity(opacity);
    renderer->AddActor(actor);
    return actor;
  }
};

Scene3DWidget::Scene3DWidget(QWidget* parent) : QOpenGLWidget(parent), vtk_(std::make_unique<Vtk>()) {
  vtk_->window->AddRenderer(vtk_->renderer);
  vtk_->window->SetReadyForRendering(false);
  vtk_->renderer->SetBackground(0.12, 0.13, 0.16);
  // Opaque background: the widget's framebuffer is composited with its alpha, and VTK's
  // default background alpha (0) would let the window show through.
  vtk_->renderer->SetBackgroundAlpha(1.0);
  // Hundreds of translucent scan planes overlap: without sorting the fragments by depth,
  // whichever plane is drawn last wins and the stack looks like a heap of white cards.
  // Depth peeling composites them in depth order (exact up to the number of peels).
  vtk_->renderer->SetUseDepthPeeling(true);
  vtk_->renderer->SetMaximumNumberOfPeels(8);
  vtk_->renderer->SetOcclusionRatio(0.0);
  // Peeling needs an alpha channel and no multisampling: with either missing, Mesa drew no
  // translucent geometry at all.
  vtk_->window->SetAlphaBitPlanes(1);
  vtk_->window->SetMultiSamples(0);
  vtk_->interactor->SetRenderWindow(vtk_->window);
  // The widget renders in paintGL(); the interactor only moves the camera.
  vtk_->interactor->EnableRenderOff();
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  vtk_->interactor->SetInteractorStyle(style);
  setMinimumSize(240, 200);
}

Scene3DWidget::~Scene3DWidget() {
  makeCurrent();
  vtk_->renderer->RemoveAllViewProps();
  vtk_->window->Finalize();
  doneCurrent();
}

void Scene3DWidget::SetScene(const CalibrationScene& scene) {
  vtk_->renderer->RemoveAllViewProps();
  vtk_->AddActor(QuadsData(scene.scan_planes), 0.35, 0.65, 1.0, 0.18);
  auto outlines = vtk_->AddActor(QuadsData(scene.scan_planes), 0.45, 0.75, 1.0, 0.6);
  outlines->GetProperty()->SetRepresentationToWireframe();
  vtk_->AddActor(QuadsData(scene.phantom_planes), 1.0, 0.8, 0.3, 0.35);
  auto wires = vtk_->AddActor(SegmentsData(scene.phantom_wires), 1.0, 0.8, 0.3, 1.0);
  wires->GetProperty()->SetLineWidth(3);
  auto points = vtk_->AddActor(PointsData(scene.feature_points), 1.0, 0.3, 0.3, 1.0);
  points->GetProperty()->SetPointSize(4);
  const double colours[3][3] = {{1, 0.2, 0.2}, {0.2, 1, 0.2}, {0.3, 0.5, 1}};
  for (int axis = 0; axis < 3; ++axis) {
    auto actor = vtk_->AddActor(SegmentsData(TrackerAxis(axis)), colours[axis][0], colours[axis][1],
                          colours[axis][2], 1.0);
    actor->GetProperty()->SetLineWidth(2);
  }
  // Fitted when next painted: the widget may be hidden now (another tab) with a size, and
  // so an aspect ratio, that is not the one it will be shown with.
  fit_camera_ = true;
  update();
}

void Scene3DWidget::RotateCamera(double azimuth_deg, double elevation_deg) {
  vtkCamera* camera = vtk_->renderer->GetActiveCamera();
  camera->Azimuth(azimuth_deg);
  camera->Elevation(elevation_deg);
  camera->OrthogonalizeViewUp();
  vtk_->renderer->ResetCameraClippingRange();
  update();
}

void Scene3DWidget::initializeGL() {
  vtk_->window->SetOwnContext(false);
  vtk_->window->SetFrameBlitModeToBlitToCurrent();
  vtk_->window->InitializeFromCurrentContext();
}

void Scene3DWidget::resizeGL(int width, int height) {
  const int w = static_cast<int>(width * devicePixelRatioF());
  const int h = static_cast<int>(height * devicePixelRatioF());
  vtk_->window->SetSize(w, h);
  vtk_->interactor->SetSize(w, h);
}

void Scene3DWidget::paintGL() {
  if (fit_camera_) {
    vtk_->renderer->ResetCamera();
    fit_camera_ = false;
  }
  vtk_->window->SetReadyForRendering(true);
  vtk_->window->SetIsCurrent(true);
  vtk_->window->Render();
  vtk_->window->SetReadyForRendering(false);
}

void Scene3DWidget::ForwardMouse(QMouseEvent* event, unsigned long vtk_event) {
  const double ratio = devicePixelRatioF();
  const QPointF p = event->position();
  vtk_->interactor->SetEventInformationFlipY(static_cast<int>(p.x() * ratio),
                                        static_cast<int>(p.y() * ratio),
                                        (event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                        (event->modifiers() & Qt::ShiftModifier) ? 1 : 0);
  vtk_->interactor->InvokeEvent(vtk_event, event);
  update();
}

void Scene3DWidget::mousePressEvent(QMouseEvent* event) {
  switch (event->button()) {
    case Qt::LeftButton: ForwardMouse(event, vtkCommand::LeftButtonPressEvent); break;
    case Qt::MiddleButton: ForwardMouse(event, vtkCommand::MiddleButtonPressEvent); break;
    case Qt::RightButton: ForwardMouse(event, vtkCommand::RightButtonPressEvent); break;
    default: break;
  }
}

void Scene3DWidget::mouseReleaseEvent(QMouseEvent* event) {
  switch (event->button()) {
    case Qt::LeftButton: ForwardMouse(event, vtkCommand::LeftButtonReleaseEvent); break;
    case Qt::MiddleButton: ForwardMouse(event, vtkCommand::MiddleButtonReleaseEvent); break;
    case Qt::RightButton: ForwardMouse(event, vtkCommand::RightButtonReleaseEvent); break;
    default: break;
  }
}

void Scene3DWidget::mouseMoveEvent(QMouseEvent* event) {
  ForwardMouse(event, vtkCommand::MouseMoveEvent);
}

void Scene3DWidget::wheelEvent(QWheelEvent* event) {
  vtk_->interactor->InvokeEvent(event->angleDelta().y() > 0 ? vtkCommand::MouseWheelForwardEvent
                                                       : vtkCommand::MouseWheelBackwardEvent,
                           event);
  update();
}

}  // namespace uscal::ui
