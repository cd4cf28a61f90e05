#include "app/studio_demo/demo_workflow.h"

#include <QComboBox>
#include <QLineEdit>
#include <QPushButton>
#include <QSplitter>
#include <QTabWidget>
#include <QTimer>

#include "app/demo/studio_demo_files.h"
#include "core/simulation/demo_scans.h"
#include "app/studio_demo/annotation_demo.h"
#include "app/studio_demo/plus_demo.h"
#include "app/studio_demo/window_parts.h"
#include "ui/evaluation_panel.h"
#include "ui/live_view_widget.h"
#include "ui/pivot_panel.h"
#include "ui/scene3d_page.h"
#include "ui/scene3d_widget.h"

namespace uscal::ui {

namespace {

const std::pair<DemoStep, const char*> kStepNames[] = {
    {DemoStep::kLoad, "load"},           {DemoStep::kRoi, "roi"},     {DemoStep::kDetect, "detect"},
    {DemoStep::kCalibrate, "calibrate"}, {DemoStep::kScene, "scene"}, {DemoStep::kExport, "export"},
    {DemoStep::kLive, "live"},           {DemoStep::kPivot, "pivot"}, {DemoStep::kEvaluate, "evaluate"},
    {DemoStep::kAnnotate, "annotate"},   {DemoStep::kResiduals, "residuals"},
    {DemoStep::kWalkthrough, "walkthrough"}, {DemoStep::kCrossWireResults, "crosswire-results"},
    {DemoStep::kCrossWireCalibrated, "crosswire-calibrated"},
    {DemoStep::kPlusSegmented, "plus-segmented"}, {DemoStep::kPlusCorrected, "plus-corrected"},
    {DemoStep::kPlusCalibrated, "plus-calibrated"},
    {DemoStep::kLiveCalibratePoor, "live-calibrate-poor"},
    {DemoStep::kLiveCalibrateGood, "live-calibrate-good"}};

bool IsPlusStep(DemoStep step) {
  return step == DemoStep::kPlusSegmented || step == DemoStep::kPlusCorrected ||
         step == DemoStep::kPlusCalibrated;
}

bool IsAnnotationStep(DemoStep step) {
  return step == DemoStep::kAnnotate || step == DemoStep::kResiduals ||
         step == DemoStep::kWalkthrough || step == DemoStep::kCrossWireResults ||
         step == DemoStep::kCrossWireCalibrated;
}

// 10 frames/s simulated: three seconds of them.
constexpr long long kLiveDemoFrames = 30;
// The live calibration's pictures: the simulated operator who first slides the probe
// without tilting it, then follows the advice; the poor motion once this many solves said so.
constexpr const char* kLiveCalibrationSource = "cambridge";
constexpr const char* kLiveCalibrationOperator = "operator-translation-first";
constexpr int kPoorMotionSolves = 8;

}  // namespace

std::optional<DemoStep> ParseDemoStep(const QString& text) {
  for (const auto& [step, name] : kStepNames) {
    if (text == name) return step;
  }
  return std::nullopt;
}

QString DemoStepNames() {
  QStringList names;
  for (const auto& entry : kStepNames) names << entry.second;
  return names.join("|");
}

DemoWorkflow::DemoWorkflow(MainWindow* window, DemoStep target, QString export_path,
                           QObject* parent)
    : QObject(parent), window_(window), target_(target), export_path_(std::move(export_path)) {
  connect(window_->controller(), &SessionController::stateChanged, this, &DemoWorkflow::Advance);
  connect(window_->controller(), &SessionController::errorOccurred, this,
          [this](const QString& message) { Finish(false, message); });
}

void DemoWorkflow::Start() {
  if (target_ == DemoStep::kLive) return StartLive();
  if (target_ == DemoStep::kLiveCalibratePoor || target_ == DemoStep::kLiveCalibrateGood) {
    return StartLiveCalibration();
  }
  if (target_ == DemoStep::kPivot) return StartPivot();
  if (target_ == DemoStep::kEvaluate) return StartEvaluate();
  if (IsAnnotationStep(target_)) return StartAnnotation();
  if (IsPlusStep(target_)) return StartPlus();
  CalibrationSessionComponent& session = window_->controller()->session();
  if (session.state() == SessionState::kNoData) {
    session.RequestLoadSimulated(DemoOptions(Phantom::kCambridge));
  } else {
    Advance(session.state());
  }
}

void DemoWorkflow::Advance(SessionState state) {
  if (done_ || IsAnnotationStep(target_) || IsPlusStep(target_)) return;  // their drivers do
  CalibrationSessionComponent& session = window_->controller()->session();
  switch (state) {
    case SessionState::kFramesLoaded:
      if (target_ == DemoStep::kLoad) return Finish(true, "frames loaded");
      if (target_ == DemoStep::kRoi) {
        // The step's picture: a hand-drawn polygon ROI and the detector on a random frame.
        const auto sequence = session.sequence();
        const double w = sequence->width, h = sequence->height;
        session.RequestSetRoi(RoiShape::Polygon(
            {{0.06 * w, 0.05 * h}, {0.94 * w, 0.05 * h}, {0.97 * w, 0.95 * h}, {0.03 * w, 0.95 * h}}));
        session.RequestRandomSampleFrame();
        return Finish(true, "ROI drawn");
      }
      session.plane().RequestDetectLines();
      return;
    case SessionState::kFeaturesReady:
      if (target_ == DemoStep::kDetect) return Finish(true, "lines detected");
      session.calibration().RequestCalibrate();
      return;
    case SessionState::kCalibrated:
      if (target_ == DemoStep::kCalibrate) return Finish(true, "calibrated");
      if (target_ == DemoStep::kScene) {
        window_->ShowTab(MainWindow::Tab::kScene);
        WindowPart<Scene3DPage>(window_, "scenePage")->view()->RotateCamera(35, 20);
        return Finish(true, "3-D view");
      }
      session.calibration().RequestExport(export_path_.toStdString(),
                                          CalibrationFileFormat::kIgstkXml);
      return;
    case SessionState::kExported:
      if (target_ == DemoStep::kExport) return Finish(true, "exported to " + export_path_);
      return;
    default: return;
  }
}

LiveController* DemoWorkflow::ShowLiveTabFailingOnErrors() {
  window_->ShowTab(MainWindow::Tab::kLive);
  LiveController* live = window_->live_controller();
  connect(live, &LiveController::errorOccurred, this,
          [this](const QString& message) { Finish(false, message); });
  connect(live, &LiveController::stateChanged, this, [this](AcquisitionState state) {
    if (state == AcquisitionState::kConnectionFailed) {
      Finish(false, QString::fromStdString(window_->live_controller()->stats().failure));
    }
  });
  return live;
}

void DemoWorkflow::StartLive() {
  LiveController* live = ShowLiveTabFailingOnErrors();
  // The picture wants measured rates, which take a couple of seconds of frames (the rates
  // are over the last two seconds): finish on the first frame after that.
  connect(live, &LiveController::frameArrived, this, [this] {
    if (window_->live_controller()->stats().frames_received >= kLiveDemoFrames) {
      Finish(true, "live view connected to the simulated pair");
    }
  });
  DeviceSetOptions source;
  source.simulated = PhantomName(Phantom::kCambridge);
  live->RequestConnect(source);
}

void DemoWorkflow::StartLiveCalibration() {
  LiveController* live = ShowLiveTabFailingOnErrors();
  WindowPart<QTabWidget>(window_, "liveDetailTabs")->setCurrentIndex(1);
  connect(live, &LiveController::stateChanged, this, [this](AcquisitionState state) {
    // Connected: start live-calibrating, as the button does (once).
    auto* start = WindowPart<QPushButton>(window_, "liveCalibrateButton");
    if (state == AcquisitionState::kConnected && start->isEnabled() &&
        window_->live_calibration_controller()->state() == LiveState::kIdle) {
      start->click();
    }
  });
  LiveCalibrationController* calibration = window_->live_calibration_controller();
  connect(calibration, &LiveCalibrationController::statusChanged, this, [this, calibration] {
    const LiveCalibrationStatus& status = calibration->status();
    if (target_ == DemoStep::kLiveCalibrateGood && status.good_enough) {
      return Finish(true, "live calibration good enough");
    }
    // The poor motion pictured once its advice has been shown for a few solves.
    if (target_ == DemoStep::kLiveCalibratePoor && status.solves_done >= kPoorMotionSolves &&
        !status.advice.empty() && !status.good_enough) {
      return Finish(true, "live calibration while the motion is poor");
    }
  });
  connect(calibration, &LiveCalibrationController::stateChanged, this, [this](LiveState state) {
    if (state == LiveState::kStopped) {
      Finish(false, "the live calibration stopped before the picture");
    }
  });
  WindowPart<QLineEdit>(window_, "liveSourceAddress")->setText(kLiveCalibrationSource);
  WindowPart<QComboBox>(window_, "liveProtocol")->setCurrentText(kLiveCalibrationOperator);
  WindowPart<QPushButton>(window_, "liveConnectButton")->click();
}

void DemoWorkflow::StartPivot() {
  window_->ShowTab(MainWindow::Tab::kPivot);
  demo_files_ = std::make_unique<QTemporaryDir>();
  const QString path = demo_files_->filePath("stylus_pivot.igs.mha");
  WritePivotDemoSequence(path.toStdString(), 1);
  EvaluationController* controller = window_->evaluation_controller();
  connect(controller, &EvaluationController::pivotFinished, this, [this, controller] {
    const bool ok = controller->pivot().report().has_value();
    Finish(ok, ok ? "pivot calibrated" : QString::fromStdString(controller->pivot().job().last_error()));
  });
  if (!WindowPart<PivotPanel>(window_, "pivotPanel")->CalibrateFile(path)) Finish(false, "the pivot calibration did not start");
}

void DemoWorkflow::StartEvaluate() {
  window_->ShowTab(MainWindow::Tab::kEvaluation);
  // The picture wants the tables and histograms wide: the divider dragged to the left, as a
  // user would.
  WindowPart<QSplitter>(window_, "mainSplitter")->setSizes({420, 330, 850});
  demo_files_ = std::make_unique<QTemporaryDir>();
  const EvaluationDemoFiles files = WriteEvaluationDemoFiles(demo_files_->path().toStdString(), 1);
  auto* panel = WindowPart<EvaluationPanel>(window_, "evaluationPanel");
  QStringList calibrations;
  for (const std::string& path : files.calibrations) calibrations << QString::fromStdString(path);
  panel->SetMeasure(EvaluationMeasure::kPrecision);
  panel->SetCalibrationFiles(calibrations);
  EvaluationController* controller = window_->evaluation_controller();
  connect(controller, &EvaluationController::evaluationFinished, this, [this, controller] {
    const bool ok = controller->evaluation().report().has_value();
    Finish(ok, ok ? "evaluated" : QString::fromStdString(controller->evaluation().job().last_error()));
  });
  if (!panel->Evaluate()) Finish(false, "the evaluation did not start");
}

void DemoWorkflow::StartAnnotation() {
  using Goal = AnnotationDemo::Goal;
  const Goal goal = target_ == DemoStep::kAnnotate              ? Goal::kAnnotate
                    : target_ == DemoStep::kResiduals           ? Goal::kResiduals
                    : target_ == DemoStep::kCrossWireResults    ? Goal::kResultsBefore
                    : target_ == DemoStep::kCrossWireCalibrated ? Goal::kResultsAfter
                                                                : Goal::kWalkthrough;
  auto* demo = new AnnotationDemo(window_, goal, this);
  connect(demo, &AnnotationDemo::finished, this, [this](bool ok, const QString& message) {
    done_ = true;
    emit finished(ok, message);
  });
  demo->Start();
}

void DemoWorkflow::StartPlus() {
  using Goal = PlusDemo::Goal;
  const Goal goal = target_ == DemoStep::kPlusSegmented   ? Goal::kSegmented
                    : target_ == DemoStep::kPlusCorrected ? Goal::kCorrected
                                                          : Goal::kCalibrated;
  auto* demo = new PlusDemo(window_, goal, plus_data_, this);
  connect(demo, &PlusDemo::finished, this, [this](bool ok, const QString& message) {
    done_ = true;
    emit finished(ok, message);
  });
  demo->Start();
}

void DemoWorkflow::Finish(bool ok, const QString& message) {
  if (done_) return;
  done_ = true;
  // Let the window lay out and paint what the step changed before anyone looks at it.
  QTimer::singleShot(500, this, [this, ok, message] { emit finished(ok, message); });
}

}  // namespace uscal::ui
