#include "ui/main_window.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QScrollArea>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QVBoxLayout>

#include "ui/annotation_panel.h"
#include "ui/annotation_workspace.h"
#include "ui/calibrate_panel.h"
#include "ui/data_source_widget.h"
#include "ui/detection_overlay.h"
#include "ui/evaluation_panel.h"
#include "ui/export_panel.h"
#include "ui/frame_browser_widget.h"
#include "ui/frame_review_widget.h"
#include "ui/image_view.h"
#include "ui/line_detector_panel.h"
#include "ui/live_view_widget.h"
#include "ui/log_panel.h"
#include "ui/pivot_panel.h"
#include "ui/residual_list_widget.h"
#include "ui/results_panel.h"
#include "ui/scene3d_widget.h"

namespace uscal::ui {

namespace {

QGroupBox* Step(const QString& title, QWidget* content, QWidget* parent) {
  auto* box = new QGroupBox(title, parent);
  auto* layout = new QVBoxLayout(box);
  layout->addWidget(content);
  return box;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      controller_(new SessionController(this)),
      live_controller_(new LiveController(this)),
      evaluation_controller_(new EvaluationController(this)) {
  setWindowTitle("uscal-studio: freehand 3-D ultrasound calibration");
  log_ = new LogPanel(this);  // first, so it sees every line
  banner_ = new QLabel(this);
  banner_->setObjectName("messageBanner");
  banner_->setWordWrap(true);
  banner_->hide();
  auto* splitter = new QSplitter(Qt::Horizontal, this);
  splitter->addWidget(BuildSteps());
  splitter->addWidget(BuildCentre());
  splitter->addWidget(BuildTabs());
  splitter->setStretchFactor(0, 0);
  splitter->setStretchFactor(1, 3);
  splitter->setStretchFactor(2, 2);
  splitter->setSizes({430, 680, 490});
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(banner_);
  layout->addWidget(splitter, 1);
  setCentralWidget(central);
  state_label_ = new QLabel(this);
  state_label_->setObjectName("stateLabel");
  statusBar()->addPermanentWidget(state_label_);
  ConnectSignals();
  OnStateChanged(controller_->session().state());
  resize(1600, 1000);
}

QWidget* MainWindow::BuildSteps() {
  data_source_ = new DataSourceWidget(controller_, this);
  detector_panel_ = new LineDetectorPanel(controller_, this);
  // Point-target phantoms annotate in step 2 instead (the workspace is built with the centre).
  annotation_workspace_ = new AnnotationWorkspace(controller_, this);
  annotation_workspace_->setObjectName("annotationWorkspace");
  annotation_panel_ = new AnnotationPanel(controller_, annotation_workspace_, this);
  annotation_panel_->setObjectName("annotationPanel");
  step2_pages_ = new QStackedWidget(this);
  step2_pages_->addWidget(detector_panel_);
  step2_pages_->addWidget(annotation_panel_);
  calibrate_panel_ = new CalibratePanel(controller_, this);
  export_panel_ = new ExportPanel(controller_, this);
  auto* steps = new QWidget(this);
  auto* layout = new QVBoxLayout(steps);
  layout->addWidget(Step("1. Phantom and data", data_source_, steps));
  step2_box_ = Step("2. ROI and line detection", step2_pages_, steps);
  layout->addWidget(step2_box_);
  layout->addWidget(Step("3. Calibrate", calibrate_panel_, steps));
  layout->addWidget(Step("4. Export or import", export_panel_, steps));
  layout->addStretch(1);
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(steps);
  scroll->setWidgetResizable(true);
  scroll->setMinimumWidth(420);
  return scroll;
}

QWidget* MainWindow::BuildCentre() {
  image_view_ = new ImageView(this);
  image_view_->setObjectName("imageView");
  frame_browser_ = new FrameBrowserWidget(controller_, this);
  auto* centre = new QWidget(this);
  auto* layout = new QVBoxLayout(centre);
  layout->setContentsMargins(0, 0, 0, 0);
  centre_pages_ = new QStackedWidget(this);
  centre_pages_->addWidget(image_view_);
  centre_pages_->addWidget(annotation_workspace_);
  layout->addWidget(centre_pages_, 1);
  layout->addWidget(frame_browser_);
  return centre;
}

QWidget* MainWindow::BuildTabs() {
  review_ = new FrameReviewWidget(controller_, this);
  results_ = new ResultsPanel(controller_, this);
  scene_view_ = new Scene3DWidget(this);
  scene_view_->setObjectName("sceneView");
  tabs_ = new QTabWidget(this);
  tabs_->setObjectName("resultTabs");
  tabs_->addTab(review_, "Frames");
  tabs_->addTab(results_, "Results");
  residual_list_ = new ResidualListWidget(this);
  residual_list_->setObjectName("residualList");
  tabs_->addTab(residual_list_, "Residuals");
  tabs_->addTab(scene_view_, "3-D view");
  tabs_->addTab(log_, "Log");
  live_view_ = new LiveViewWidget(live_controller_, this);
  live_view_->setObjectName("liveView");
  tabs_->addTab(live_view_, "Live");
  pivot_panel_ = new PivotPanel(evaluation_controller_, controller_, this);
  pivot_panel_->setObjectName("pivotPanel");
  tabs_->addTab(pivot_panel_, "Pivot");
  evaluation_panel_ = new EvaluationPanel(evaluation_controller_, controller_, this);
  evaluation_panel_->setObjectName("evaluationPanel");
  tabs_->addTab(evaluation_panel_, "Evaluation");
  return tabs_;
}

void MainWindow::ConnectSignals() {
  connect(controller_, &SessionController::stateChanged, this, &MainWindow::OnStateChanged);
  connect(controller_, &SessionController::documentChanged, this, &MainWindow::OnDocumentChanged);
  connect(controller_, &SessionController::errorOccurred, this,
          [this](const QString& message) { ShowBanner(message, true); });
  connect(controller_, &SessionController::requestRejected, this,
          [this](const QString& message) { ShowBanner(message, false); });
  // From scanning to calibrating: the finished recording becomes the session's data.
  connect(live_view_, &LiveViewWidget::openRecordingRequested, this, [this](const QString& path) {
    if (controller_->session().RequestLoadSequence(path.toStdString(), data_source_->phantom())) {
      ShowTab("Frames");
    }
  });
  // A stylus pivoted live: its poses go to the pivot calibration.
  connect(live_view_, &LiveViewWidget::pivotRecordingRequested, this,
          [this](const QString& path, const QString& tool) {
            ShowTab("Pivot");
            pivot_panel_->CalibrateRecording(path, tool);
          });
  connect(frame_browser_, &FrameBrowserWidget::currentFrameChanged, this, &MainWindow::ShowFrame);
  connect(annotation_workspace_, &AnnotationWorkspace::currentFrameChanged, frame_browser_,
          &FrameBrowserWidget::SetCurrentFrame);
  connect(residual_list_, &ResidualListWidget::frameSelected, frame_browser_,
          &FrameBrowserWidget::SetCurrentFrame);
  connect(controller_, &SessionController::annotationResultsChanged, this, [this] {
    residual_list_->SetRunningCalibration(controller_->session().points().running_calibration());
  });
  connect(review_, &FrameReviewWidget::frameSelected, frame_browser_,
          &FrameBrowserWidget::SetCurrentFrame);
  connect(image_view_, &ImageView::roiEdited, this, [this](const RoiShape& roi) {
    // A refused ROI (outside the image, degenerate) snaps back to the session's.
    if (!controller_->session().RequestSetRoi(roi)) {
      image_view_->SetRoi(controller_->session().document().roi);
    }
  });
  connect(detector_panel_, &LineDetectorPanel::roiToolChosen, image_view_, &ImageView::SetRoiTool);
  connect(detector_panel_, &LineDetectorPanel::resetRoiRequested, this, [this] {
    const auto sequence = controller_->session().sequence();
    if (sequence) {
      controller_->session().RequestSetRoi(RoiShape::DefaultFor(sequence->width, sequence->height));
    }
  });
}

void MainWindow::OnStateChanged(SessionState state) {
  state_label_->setText("Session: " + controller_->StateName());
  image_view_->SetRoiEditable(controller_->Accepts(SessionInput::kRequestSetRoi));
  // Annotating passes through FeaturesReady at every click: the tab stays where it is.
  if (state == SessionState::kFeaturesReady && !controller_->session().annotating()) {
    tabs_->setCurrentWidget(review_);
  }
  if (state == SessionState::kCalibrated) {
    scene_view_->SetScene(controller_->session().calibration().Scene());
    tabs_->setCurrentWidget(results_);
  }
  // A new step clears a message about the previous one, except the failure that caused it.
  if (state == SessionState::kLoading || state == SessionState::kDetecting ||
      state == SessionState::kCalibrating) {
    banner_->hide();
  }
}

void MainWindow::OnDocumentChanged() {
  const SessionDocument& document = controller_->session().document();
  if (document.sample_frame != shown_sample_frame_) {
    shown_sample_frame_ = document.sample_frame;
    frame_browser_->SetCurrentFrame(document.sample_frame);
  }
  ShowFrame(frame_browser_->current_frame());
}

void MainWindow::ShowWorkflowStep2() {
  const bool annotating = controller_->session().annotating();
  step2_pages_->setCurrentWidget(annotating ? static_cast<QWidget*>(annotation_panel_) : detector_panel_);
  // The step is as tall as the page shown, not as the tallest page.
  annotation_panel_->setSizePolicy(QSizePolicy::Preferred, annotating ? QSizePolicy::Preferred : QSizePolicy::Ignored);
  detector_panel_->setSizePolicy(QSizePolicy::Preferred, annotating ? QSizePolicy::Ignored : QSizePolicy::Preferred);
  centre_pages_->setCurrentWidget(annotating ? static_cast<QWidget*>(annotation_workspace_) : image_view_);
  step2_box_->setTitle(annotating ? "2. Annotate the targets" : "2. ROI and line detection");
}

void MainWindow::ShowFrame(int frame) {
  const CalibrationSessionComponent& session = controller_->session();
  ShowWorkflowStep2();
  if (session.annotating()) return annotation_workspace_->SetCurrentFrame(frame);
  const auto sequence = session.sequence();
  if (!sequence || frame < 0 || frame >= session.frame_count()) {
    image_view_->SetImage(GrayImage());
    image_view_->SetRoi(std::nullopt);
    image_view_->SetDetection(std::nullopt, 0);
    return;
  }
  image_view_->SetImage(sequence->frames[frame].image);
  image_view_->SetRoi(session.document().roi);
  // The live overlay: the detector with the current settings on this frame.
  std::string why;
  const std::optional<LineDetection> detection = session.plane().PreviewDetection(frame, &why);
  const double p = session.document().line_detector.fraction;
  image_view_->SetDetection(detection, p);
  detector_panel_->SetPreviewVerdict(
      detection ? QString("Frame %1: %2").arg(frame).arg(DetectionVerdictText(*detection, p))
                : QString::fromStdString(why));
}

void MainWindow::ShowBanner(const QString& message, bool is_error) {
  banner_->setText(message);
  banner_->setStyleSheet(is_error
                             ? "QLabel { background: #fde7e9; color: #86181d; padding: 6px; "
                               "font-weight: bold; }"
                             : "QLabel { background: #fff5d6; color: #6a4b00; padding: 6px; }");
  banner_->show();
  statusBar()->showMessage(message, 15000);
}

void MainWindow::ShowTab(const QString& title) {
  for (int i = 0; i < tabs_->count(); ++i) {
    if (tabs_->tabText(i) == title) tabs_->setCurrentIndex(i);
  }
}

QString MainWindow::banner_text() const { return banner_->isVisible() ? banner_->text() : QString(); }

}  // namespace uscal::ui
