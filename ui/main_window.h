#pragma once
// uscal-studio's window: the plane-phantom workflow in four steps down the left (phantom
// and data, ROI and line detection, calibration, export), the current frame in the middle
// (ImageView over FrameBrowserWidget), and on the right the frame review, the results with
// the residual plot, the 3-D view, the log and the live acquisition view (scanning, then
// "Calibrate this recording" opens the recording in the session). The window only wires widgets to the
// SessionController: each widget sends requests and enables itself from the session's
// state; errors and refused requests are shown in words in the banner at the top.
#include <QLabel>
#include <QMainWindow>
#include <QTabWidget>

#include "ui/live_controller.h"
#include "ui/session_controller.h"

namespace uscal::ui {

class CalibratePanel;
class DataSourceWidget;
class ExportPanel;
class FrameBrowserWidget;
class FrameReviewWidget;
class ImageView;
class LineDetectorPanel;
class LiveViewWidget;
class LogPanel;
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
  // The right-hand tabs: "Frames", "Results", "3-D view", "Log", "Live".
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
  QTabWidget* tabs_ = nullptr;
  QLabel* banner_ = nullptr;
  QLabel* state_label_ = nullptr;
  int shown_sample_frame_ = -1;
};

}  // namespace uscal::ui
