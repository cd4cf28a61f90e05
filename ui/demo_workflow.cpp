#include "ui/demo_workflow.h"

#include <QTimer>

#include "core/simulation/demo_scans.h"
#include "ui/live_view_widget.h"
#include "ui/scene3d_widget.h"

namespace uscal::ui {

namespace {

const std::pair<DemoStep, const char*> kStepNames[] = {
    {DemoStep::kLoad, "load"},           {DemoStep::kRoi, "roi"},     {DemoStep::kDetect, "detect"},
    {DemoStep::kCalibrate, "calibrate"}, {DemoStep::kScene, "scene"}, {DemoStep::kExport, "export"},
    {DemoStep::kLive, "live"}};

// 10 frames/s simulated: three seconds of them.
constexpr long long kLiveDemoFrames = 30;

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
  CalibrationSessionComponent& session = window_->controller()->session();
  if (session.state() == SessionState::kNoData) {
    session.RequestLoadSimulated(DemoOptions(SimulatedPhantom::kCambridge));
  } else {
    Advance(session.state());
  }
}

void DemoWorkflow::Advance(SessionState state) {
  if (done_) return;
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
      session.RequestDetectLines();
      return;
    case SessionState::kFeaturesReady:
      if (target_ == DemoStep::kDetect) return Finish(true, "lines detected");
      session.RequestCalibrate();
      return;
    case SessionState::kCalibrated:
      if (target_ == DemoStep::kCalibrate) return Finish(true, "calibrated");
      if (target_ == DemoStep::kScene) {
        window_->ShowTab("3-D view");
        window_->scene_view()->RotateCamera(35, 20);
        return Finish(true, "3-D view");
      }
      session.RequestExport(export_path_.toStdString(), CalibrationFileFormat::kIgstkXml);
      return;
    case SessionState::kExported:
      if (target_ == DemoStep::kExport) return Finish(true, "exported to " + export_path_);
      return;
    default: return;
  }
}

void DemoWorkflow::StartLive() {
  window_->ShowTab("Live");
  LiveController* live = window_->live_controller();
  connect(live, &LiveController::errorOccurred, this,
          [this](const QString& message) { Finish(false, message); });
  connect(live, &LiveController::stateChanged, this, [this](AcquisitionState state) {
    if (state == AcquisitionState::kConnectionFailed) {
      Finish(false, QString::fromStdString(window_->live_controller()->stats().failure));
    }
  });
  // The picture wants measured rates, which take a couple of seconds of frames (the rates
  // are over the last two seconds): finish on the first frame after that.
  connect(live, &LiveController::frameArrived, this, [this] {
    if (window_->live_controller()->stats().frames_received >= kLiveDemoFrames) {
      Finish(true, "live view connected to the simulated pair");
    }
  });
  DeviceSetOptions source;
  source.simulated = PhantomName(SimulatedPhantom::kCambridge);
  live->RequestConnect(source);
}

void DemoWorkflow::Finish(bool ok, const QString& message) {
  if (done_) return;
  done_ = true;
  // Let the window lay out and paint what the step changed before anyone looks at it.
  QTimer::singleShot(500, this, [this, ok, message] { emit finished(ok, message); });
}

}  // namespace uscal::ui
