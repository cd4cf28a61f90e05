#pragma once
// uscal-studio's window: the plane-phantom workflow in four steps down the left (phantom
// and data, ROI and line detection, calibration, export), the current frame in the middle
// (ImageView over FrameBrowserWidget), and on the right the frame review, the results with
// the residual plot, the 3-D view, the log and the live acquisition view (scanning, then
// "Calibrate this recording" opens the recording in the session). The window only wires widgets to the
// SessionController: each widget sends requests and enables itself from the session's
// state; errors and refused requests are shown in words in the banner at the top.
#include <QGroupBox>
#include <QLabel>
#include <QMainWindow>
#include <QStackedWidget>
#include <QTabWidget>

#include "ui/evaluation_controller.h"
#include "ui/live_controller.h"
#include "ui/session_controller.h"

namespace uscal::ui {

class AnnotationPanel;
class AnnotationWorkspace;
class CalibratePanel;
class DataSourceWidget;
class EvaluationPanel;
class ExportPanel;
class FrameBrowserWidget;
class FrameReviewWidget;
class ImageView;
class LineDetectorPanel;
class LiveViewWidget;
class LogPanel;
class PivotPanel;
class ResidualListWidget;
class ResultsPanel;
class Scene3DWidget;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);

  SessionController* controller() { return controller_; }
  DataSourceWidget* data_source() { return data_source_; }
  ImageView* image_view() { return image_view_; }
  FrameBrowserWidget* frame_browser() { return frame_browser_; }
  LineDetectorPanel* line_detector_panel() { return detector_panel_; }
  CalibratePanel* calibrate_panel() { return calibrate_panel_; }
  ExportPanel* export_panel() { return export_panel_; }
  Scene3DWidget* scene_view() { return scene_view_; }
  LiveController* live_controller() { return live_controller_; }
  LiveViewWidget* live_view() { return live_view_; }
  // Point-target phantoms: step 2 and the centre annotate (issue 8); the "Residuals" tab.
  AnnotationPanel* annotation_panel() { return annotation_panel_; }
  AnnotationWorkspace* annotation_workspace() { return annotation_workspace_; }
  ResidualListWidget* residual_list() { return residual_list_; }
  EvaluationController* evaluation_controller() { return evaluation_controller_; }
  PivotPanel* pivot_panel() { return pivot_panel_; }
  EvaluationPanel* evaluation_panel() { return evaluation_panel_; }
  // The right-hand tabs: "Frames", "Results", "Residuals", "3-D view", "Log", "Live", "Pivot",
  // "Evaluation".
  void ShowTab(const QString& title);
  // What the banner says now (empty when hidden).
  QString banner_text() const;

 private:
  QWidget* BuildSteps();
  QWidget* BuildCentre();
  QWidget* BuildTabs();
  void ConnectSignals();
  void OnStateChanged(SessionState state);
  void OnDocumentChanged();
  void ShowFrame(int frame);
  // Line detection (plane phantoms) or annotation (point targets) in step 2 and the centre.
  void ShowWorkflowStep2();
  void ShowBanner(const QString& message, bool is_error);

  SessionController* controller_;
  LiveController* live_controller_;
  DataSourceWidget* data_source_ = nullptr;
  LineDetectorPanel* detector_panel_ = nullptr;
  CalibratePanel* calibrate_panel_ = nullptr;
  ExportPanel* export_panel_ = nullptr;
  ImageView* image_view_ = nullptr;
  FrameBrowserWidget* frame_browser_ = nullptr;
  FrameReviewWidget* review_ = nullptr;
  ResultsPanel* results_ = nullptr;
  Scene3DWidget* scene_view_ = nullptr;
  LogPanel* log_ = nullptr;
  LiveViewWidget* live_view_ = nullptr;
  AnnotationPanel* annotation_panel_ = nullptr;
  AnnotationWorkspace* annotation_workspace_ = nullptr;
  ResidualListWidget* residual_list_ = nullptr;
  QStackedWidget* step2_pages_ = nullptr;
  QStackedWidget* centre_pages_ = nullptr;
  QGroupBox* step2_box_ = nullptr;
  EvaluationController* evaluation_controller_;
  PivotPanel* pivot_panel_ = nullptr;
  EvaluationPanel* evaluation_panel_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QLabel* banner_ = nullptr;
  QLabel* state_label_ = nullptr;
  int shown_sample_frame_ = -1;
};

}  // namespace uscal::ui
