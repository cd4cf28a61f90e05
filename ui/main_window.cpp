#include "ui/main_window.h"

#include <QGroupBox>
#include <QGuiApplication>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QMenuBar>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTabBar>
#include <QVBoxLayout>
#include <algorithm>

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
#include "ui/recording_review.h"
#include "ui/log_panel.h"
#include "ui/pivot_panel.h"
#include "ui/residual_list_widget.h"
#include "ui/results_panel.h"
#include "ui/scene3d_page.h"

namespace uscal::ui {

namespace {

constexpr const char* kSplitterKey = "mainWindow/splitter";

// Which phantom a recording shows, when its source did not say; nullopt when cancelled.
std::optional<Phantom> AskPhantom(QWidget* parent, const QString& path,
                                           Phantom proposed) {
  QStringList names;
  for (Phantom p : kCalibrationPhantoms) names << PhantomName(p);
  bool ok = false;
  const QString chosen = QInputDialog::getItem(
      parent, "Phantom of the recording",
      QString("Which phantom does %1 show?").arg(QFileInfo(path).fileName()), names,
      static_cast<int>(names.indexOf(PhantomName(proposed))), false, &ok);
  if (!ok) return std::nullopt;
  return ParsePhantom(chosen.toStdString());
}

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
      live_calibration_controller_(new LiveCalibrationController(this)),
      evaluation_controller_(new EvaluationController(this)) {
  setWindowTitle("uscal-studio: freehand 3-D ultrasound calibration");
  log_ = new LogPanel(this);  // first, so it sees every line
  banner_ = new QLabel(this);
  banner_->setObjectName("messageBanner");
  banner_->setWordWrap(true);
  banner_->hide();
  splitter_ = new QSplitter(Qt::Horizontal, this);
  splitter_->setObjectName("mainSplitter");
  splitter_->addWidget(BuildSteps());
  splitter_->addWidget(BuildCentre());
  splitter_->addWidget(BuildTabs());
  // The panes keep their widths when their content changes (issue 18: the image must not
  // move under the cursor): each has a fixed least size, so no label or table that grows
  // can push a divider; only the user moves them, and the window remembers where.
  splitter_->setChildrenCollapsible(false);
  splitter_->setStretchFactor(0, 0);
  splitter_->setStretchFactor(1, 3);
  splitter_->setStretchFactor(2, 2);
  splitter_->setSizes({430, 680, 490});
  splitter_->restoreState(QSettings().value(kSplitterKey).toByteArray());
  connect(splitter_, &QSplitter::splitterMoved, this, &MainWindow::RememberLayout);
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(banner_);
  layout->addWidget(splitter_, 1);
  setCentralWidget(central);
  state_label_ = new QLabel(this);
  state_label_->setObjectName("stateLabel");
  state_label_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Preferred);
  statusBar()->addPermanentWidget(state_label_);
  ConnectSignals();
  // After the window's own state slot, so that a new step's clearing of the banner does not
  // hide what the keeper says about the step (a session kept aside).
  keeper_ = new SessionKeeper(controller_, this);
  menuBar()->addMenu(new SessionMenu(keeper_, this));
  connect(keeper_, &SessionKeeper::message, this,
          [this](const QString& message) { ShowBanner(message, false); });
  connect(keeper_, &SessionKeeper::sessionChanged, this, &MainWindow::ShowSessionInTitle);
  // A live calibration keeps its marker beside the session; one left by a killed studio is
  // offered in the Live tab (a read-only window neither writes nor acts on markers).
  connect(keeper_, &SessionKeeper::sessionChanged, this,
          [this](const QString& path, bool read_only) {
            if (live_view_->SetRunMarkerPath(
                    read_only ? QString()
                              : QString::fromStdString(LiveRunMarkerPath(path.toStdString())))) {
              ShowTab(Tab::kLive);
            }
          });
  connect(data_source_, &DataSourceWidget::openSessionRequested, this,
          [this](const QString& path) { OpenSession(path, WhenLocked::kAsk); });
  OnStateChanged(controller_->session().state());
  resize(1600, 1000);
  FitOnScreen();
}

QWidget* MainWindow::BuildSteps() {
  data_source_ = new DataSourceWidget(controller_, this);
  data_source_->setObjectName("dataSource");
  detector_panel_ = new LineDetectorPanel(controller_, this);
  detector_panel_->setObjectName("lineDetectorPanel");
  // Point-target phantoms annotate in step 2 instead (the workspace is built with the centre).
  annotation_workspace_ = new AnnotationWorkspace(controller_, this);
  annotation_workspace_->setObjectName("annotationWorkspace");
  annotation_panel_ = new AnnotationPanel(controller_, annotation_workspace_, this);
  annotation_panel_->setObjectName("annotationPanel");
  step2_pages_ = new QStackedWidget(this);
  step2_pages_->addWidget(detector_panel_);
  step2_pages_->addWidget(annotation_panel_);
  calibrate_panel_ = new CalibratePanel(controller_, this);
  calibrate_panel_->setObjectName("calibratePanel");
  export_panel_ = new ExportPanel(controller_, this);
  export_panel_->setObjectName("exportPanel");
  auto* steps = new QWidget(this);
  auto* layout = new QVBoxLayout(steps);
  layout->addWidget(Step("1. Phantom and data", data_source_, steps));
  step2_box_ = Step("2. ROI and line detection", step2_pages_, steps);
  layout->addWidget(step2_box_);
  layout->addWidget(Step("3. Calibrate", calibrate_panel_, steps));
  layout->addWidget(Step("4. Export or import", export_panel_, steps));
  layout->addStretch(1);
  auto* scroll = new QScrollArea(this);
  scroll->setObjectName("workflowSteps");
  scroll->setWidget(steps);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  // As wide as the widest step needs beside the vertical scroll bar: it never scrolls
  // sideways, so nothing may be cut at its right edge.
  const int needed = steps->minimumSizeHint().width() +
                     scroll->verticalScrollBar()->sizeHint().width() + 2 * scroll->frameWidth();
  scroll->setMinimumSize(std::max(420, needed), 200);
  return scroll;
}

QWidget* MainWindow::BuildCentre() {
  image_view_ = new ImageView(this);
  image_view_->setObjectName("imageView");
  frame_browser_ = new FrameBrowserWidget(controller_, this);
  frame_browser_->setObjectName("frameBrowser");
  auto* centre = new QWidget(this);
  auto* layout = new QVBoxLayout(centre);
  layout->setContentsMargins(0, 0, 0, 0);
  centre_pages_ = new QStackedWidget(this);
  centre_pages_->addWidget(image_view_);
  centre_pages_->addWidget(annotation_workspace_);
  layout->addWidget(centre_pages_, 1);
  layout->addWidget(frame_browser_);
  centre->setMinimumSize(360, 300);
  return centre;
}

QWidget* MainWindow::BuildTabs() {
  review_ = new FrameReviewWidget(controller_, this);
  results_ = new ResultsPanel(controller_, this);
  results_->setObjectName("resultsPanel");
  scene_view_ = new Scene3DPage(this);  // makes its OpenGL view when first shown
  scene_view_->setObjectName("scenePage");
  residual_list_ = new ResidualListWidget(this);
  residual_list_->setObjectName("residualList");
  frames_pages_ = new QStackedWidget(this);
  frames_pages_->addWidget(review_);
  frames_pages_->addWidget(residual_list_);
  live_view_ = new LiveViewWidget(live_controller_, live_calibration_controller_, this);
  live_view_->setObjectName("liveView");
  pivot_panel_ = new PivotPanel(evaluation_controller_, controller_, this);
  pivot_panel_->setObjectName("pivotPanel");
  evaluation_panel_ = new EvaluationPanel(evaluation_controller_, controller_, this);
  evaluation_panel_->setObjectName("evaluationPanel");
  tabs_ = new QTabWidget(this);
  tabs_->setObjectName("resultTabs");
  // In the order of Tab. Every tab is in sight: no scroll arrows (issue 18).
  tabs_->addTab(frames_pages_, "Frames");
  tabs_->addTab(results_, "Results");
  tabs_->addTab(scene_view_, "3-D");
  tabs_->addTab(log_, "Log");
  tabs_->addTab(live_view_, "Live");
  tabs_->addTab(pivot_panel_, "Pivot");
  tabs_->addTab(evaluation_panel_, "Evaluation");
  // The Live tab's image takes the centre while the tab is shown (ShowCentrePage).
  centre_pages_->addWidget(live_view_->image_pane());
  connect(tabs_, &QTabWidget::currentChanged, this, &MainWindow::ShowCentrePage);
  tabs_->setUsesScrollButtons(false);
  tabs_->setDocumentMode(true);
  tabs_->setMinimumSize(std::max(380, tabs_->tabBar()->sizeHint().width() + 8), 300);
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
  // The recording's own phantom (issue 18), asked for when the source did not say.
  connect(live_view_, &LiveViewWidget::openRecordingRequested, this,
          [this](const QString& path, const QString& phantom_name) {
            std::optional<Phantom> phantom =
                ParsePhantom(phantom_name.toStdString());
            if (!phantom) phantom = AskPhantom(this, path, data_source_->phantom());
            if (phantom && controller_->session().RequestLoadSequence(path.toStdString(), *phantom)) {
              ShowTab(Tab::kFrames);
            }
          });
  // A live calibration stopped (or was interrupted): its recording is calibrated in the
  // session, and Results shows it for review; step 4 exports it.
  connect(live_view_, &LiveViewWidget::liveCalibrationReviewRequested, this,
          [this](const QString& path, Phantom phantom, const std::optional<RoiShape>& roi) {
            auto* review = new RecordingReview(controller_, path, phantom, roi, this);
            connect(review, &RecordingReview::finished, this,
                    [this, review](bool ok, const QString& message) {
                      review->deleteLater();
                      if (ok) {
                        ShowTab(Tab::kResults);
                      } else {
                        ShowBanner("The live calibration's recording could not be calibrated in "
                                   "the session: " + message, true);
                      }
                    });
            if (review->Start()) ShowTab(Tab::kFrames);
          });
  // A stylus pivoted live: its poses go to the pivot calibration.
  connect(live_view_, &LiveViewWidget::pivotRecordingRequested, this,
          [this](const QString& path, const QString& tool) {
            ShowTab(Tab::kPivot);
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
  const CalibrationSessionComponent& session = controller_->session();
  state_label_->setText("Session: " + controller_->StateName());
  image_view_->SetRoiEditable(controller_->Accepts(SessionInput::kRequestSetRoi));
  // Every state change clears the banner: a message is about the state it was said in. A
  // failure is reported after the state change it causes, so it stays.
  HideBanner();
  banner_phantom_ = session.document().phantom;
  const bool was_calibrated =
      previous_state_ == SessionState::kCalibrated || previous_state_ == SessionState::kExported;
  previous_state_ = state;
  // Annotating passes through FeaturesReady at every click: the tab stays where it is.
  if (state == SessionState::kFeaturesReady && !session.annotating() && !was_calibrated) {
    ShowTab(Tab::kFrames);
  }
  if (state == SessionState::kCalibrated) {
    scene_view_->SetScene(session.calibration().Scene());
    ShowTab(Tab::kResults);
    calibrated_data_ = session.sequence().get();
  }
  // The steps scroll at 1366 x 768: the action of the state is brought into sight (the
  // export's confirmation included), so the next thing to press is never below the fold.
  const char* action = nullptr;
  switch (state) {
    case SessionState::kFramesLoaded:
      action = session.annotating() ? "annotationProgress" : "detectAllButton";
      break;
    case SessionState::kFeaturesReady:
      // Every click passes through FeaturesReady: the annotation controls stay in sight.
      action = session.annotating() ? nullptr : "calibrateButton";
      break;
    case SessionState::kCalibrated:
    case SessionState::kExported: action = "exportPanel"; break;
    default: break;
  }
  if (action != nullptr) {
    auto* steps = findChild<QScrollArea*>("workflowSteps");
    if (auto* widget = steps != nullptr ? steps->findChild<QWidget*>(action) : nullptr) {
      steps->ensureWidgetVisible(widget, 0, 8);
    }
  }
  // An edit after calibrating: the calibration is not dropped in silence (Results keeps it,
  // greyed) and the banner says what to do.
  if (was_calibrated && calibrated_data_ == session.sequence().get() &&
      (state == SessionState::kFeaturesReady || state == SessionState::kFramesLoaded)) {
    ShowBanner("The features or the options changed after calibrating: the calibration in "
               "Results is stale (greyed). Press Calibrate (step 3) to recalibrate.", false);
  }
}

void MainWindow::OnDocumentChanged() {
  const SessionDocument& document = controller_->session().document();
  if (document.phantom != banner_phantom_) {
    banner_phantom_ = document.phantom;
    HideBanner();  // a message about another phantom's work
  }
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
  ShowCentrePage();
  frames_pages_->setCurrentWidget(annotating ? static_cast<QWidget*>(residual_list_) : review_);
  step2_box_->setTitle(annotating ? "2. Annotate the targets" : "2. ROI and line detection");
}

void MainWindow::ShowCentrePage() {
  // The live image while the Live tab is shown (the session's frame waits behind it), else
  // the session's image or, for point targets, the annotation workspace.
  const bool live = tabs_->currentWidget() == live_view_;
  QWidget* page = live ? live_view_->image_pane()
                  : controller_->session().annotating()
                      ? static_cast<QWidget*>(annotation_workspace_)
                      : image_view_;
  centre_pages_->setCurrentWidget(page);
  frame_browser_->setVisible(!live);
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
  if (sequence.get() != shown_sequence_) {
    shown_sequence_ = sequence.get();
    image_view_->ResetView();  // new data: fitted, automatic window/level
  }
  image_view_->SetRoi(session.document().roi);
  // The live overlay: the detector with the current settings on this frame.
  std::string why;
  const std::optional<LineDetection> detection = session.plane().PreviewDetection(frame, &why);
  const double p = session.document().line_detector.fraction;
  const auto hand = session.document().accepted_by_hand.find(frame);
  const std::optional<bool> by_hand =
      hand != session.document().accepted_by_hand.end() ? std::optional(hand->second) : std::nullopt;
  image_view_->SetDetection(detection, p, by_hand);
  detector_panel_->SetPreviewVerdict(
      detection
          ? QString("Frame %1: %2").arg(frame).arg(DetectionVerdictText(*detection, p, by_hand))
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

void MainWindow::HideBanner() {
  banner_->hide();
  banner_->clear();
}

void MainWindow::ShowTab(Tab tab) { tabs_->setCurrentIndex(static_cast<int>(tab)); }

MainWindow::Tab MainWindow::current_tab() const { return static_cast<Tab>(tabs_->currentIndex()); }

void MainWindow::FitOnScreen() {
  const QScreen* on = screen() != nullptr ? screen() : QGuiApplication::primaryScreen();
  if (on == nullptr) return;
  const QRect room = on->availableGeometry();
  // The frame (title bar, borders) is outside the widget's size.
  const QSize frame = frameGeometry().size() - geometry().size();
  const QSize most(room.width() - frame.width(), room.height() - frame.height());
  if (width() > most.width() || height() > most.height()) {
    resize(std::min(width(), most.width()), std::min(height(), most.height()));
  }
  if (!room.contains(frameGeometry())) {
    move(std::clamp(x(), room.left(), std::max(room.left(), room.right() - frameGeometry().width())),
         std::clamp(y(), room.top(), std::max(room.top(), room.bottom() - frameGeometry().height())));
  }
}

void MainWindow::RememberLayout() { QSettings().setValue(kSplitterKey, splitter_->saveState()); }

void MainWindow::moveEvent(QMoveEvent* event) {
  QMainWindow::moveEvent(event);
  FitOnScreen();
}

void MainWindow::resizeEvent(QResizeEvent* event) {
  QMainWindow::resizeEvent(event);
  FitOnScreen();
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  FitOnScreen();
}

SessionKeeper::Outcome MainWindow::OpenSession(const QString& path, WhenLocked when_locked) {
  return OpenSessionAsking(keeper_, path, when_locked, this);
}

void MainWindow::LoadSimulatedScan() { data_source_->LoadSimulated(); }

void MainWindow::OpenSequence(const QString& path) { data_source_->OpenSequence(path); }

void MainWindow::ShowSessionInTitle(const QString& path, bool read_only) {
  setWindowTitle(QString("%1%2 - uscal-studio: freehand 3-D ultrasound calibration")
                     .arg(QFileInfo(path).fileName(), read_only ? " [read-only]" : ""));
  setWindowFilePath(path);
}

QString MainWindow::banner_text() const { return banner_->isVisible() ? banner_->text() : QString(); }

}  // namespace uscal::ui
