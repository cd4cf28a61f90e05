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
#include <QSplitter>
#include <QStackedWidget>
#include <QTabWidget>

#include "ui/evaluation_controller.h"
#include "ui/live_calibration_controller.h"
#include "ui/live_controller.h"
#include "ui/session_controller.h"
#include "ui/session_keeper.h"
#include "ui/session_menu.h"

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
class Scene3DPage;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);

  // The window's parts a user drives (widgets are not handed out: tests and the demo
  // drivers find them by object name, as a user finds them by their labels).
  SessionController* controller() { return controller_; }
  LiveController* live_controller() { return live_controller_; }
  LiveCalibrationController* live_calibration_controller() { return live_calibration_controller_; }
  EvaluationController* evaluation_controller() { return evaluation_controller_; }
  // The right-hand tabs, in their order. kFrames shows the frame review (plane phantoms) or
  // the running calibration's residuals (point targets): one tab per job, never both.
  enum class Tab { kFrames, kResults, kScene, kLog, kLive, kPivot, kEvaluation };
  void ShowTab(Tab tab);
  Tab current_tab() const;
  // What the banner says now (empty when hidden).
  QString banner_text() const;
  // Makes `path` the session: restored when it exists, autosaved into, locked against a
  // second window (asked, or read-only, when another instance holds it).
  SessionKeeper::Outcome OpenSession(const QString& path, WhenLocked when_locked);
  bool session_read_only() const { return keeper_->read_only(); }
  // The simulated scan of the phantom chosen in step 1 (the embedded demo).
  void LoadSimulatedScan();
  // Opens a tracked sequence showing the phantom chosen in step 1.
  void OpenSequence(const QString& path);

 private:
  QWidget* BuildSteps();
  QWidget* BuildCentre();
  QWidget* BuildTabs();
  void ConnectSignals();
  void OnStateChanged(SessionState state);
  void OnDocumentChanged();
  void ShowFrame(int frame);
  // Line detection (plane phantoms) or annotation (point targets) in step 2 and the centre.
  void ShowCentrePage();
  void ShowWorkflowStep2();
  void ShowBanner(const QString& message, bool is_error);
  void HideBanner();
  // Keeps the window inside the screen's available geometry (issue 18).
  void FitOnScreen();
  void RememberLayout();
  void moveEvent(QMoveEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void ShowSessionInTitle(const QString& path, bool read_only);

  SessionController* controller_;
  LiveController* live_controller_;
  LiveCalibrationController* live_calibration_controller_;
  DataSourceWidget* data_source_ = nullptr;
  LineDetectorPanel* detector_panel_ = nullptr;
  CalibratePanel* calibrate_panel_ = nullptr;
  ExportPanel* export_panel_ = nullptr;
  ImageView* image_view_ = nullptr;
  FrameBrowserWidget* frame_browser_ = nullptr;
  FrameReviewWidget* review_ = nullptr;
  ResultsPanel* results_ = nullptr;
  Scene3DPage* scene_view_ = nullptr;
  LogPanel* log_ = nullptr;
  LiveViewWidget* live_view_ = nullptr;
  AnnotationPanel* annotation_panel_ = nullptr;
  AnnotationWorkspace* annotation_workspace_ = nullptr;
  ResidualListWidget* residual_list_ = nullptr;
  QStackedWidget* step2_pages_ = nullptr;
  QStackedWidget* centre_pages_ = nullptr;
  QStackedWidget* frames_pages_ = nullptr;  // the Frames tab: review or residuals
  QSplitter* splitter_ = nullptr;
  QGroupBox* step2_box_ = nullptr;
  EvaluationController* evaluation_controller_;
  SessionKeeper* keeper_ = nullptr;
  PivotPanel* pivot_panel_ = nullptr;
  EvaluationPanel* evaluation_panel_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QLabel* banner_ = nullptr;
  QLabel* state_label_ = nullptr;
  int shown_sample_frame_ = -1;
  const TrackedSequence* shown_sequence_ = nullptr;  // whose frames the image view shows
  // What the banner's message was about: a new phantom or new data clears it.
  Phantom banner_phantom_ = Phantom::kCambridge;
  SessionState previous_state_ = SessionState::kNoData;
  const TrackedSequence* calibrated_data_ = nullptr;  // whose calibration Results shows
};

}  // namespace uscal::ui
