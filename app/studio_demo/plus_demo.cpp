#include "app/studio_demo/plus_demo.h"

#include <QComboBox>
#include <QFileInfo>
#include <QTimer>

#include "app/studio_demo/window_parts.h"
#include "ui/annotation_workspace.h"
#include "ui/calibrate_panel.h"
#include "ui/data_source_widget.h"

namespace uscal::ui {

namespace {
constexpr const char* kConfig = "PlusDeviceSet_fCal_Sim_SpatialCalibration_2.0.xml";
constexpr const char* kCalibration = "fCal_Test_Calibration_3NWires_fCal2.0.igs.mha";
constexpr const char* kValidation = "fCal_Test_Validation_3NWires_fCal2.0.igs.mha";
}  // namespace

PlusDemo::PlusDemo(MainWindow* window, Goal goal, QString data_dir, QObject* parent)
    : QObject(parent), window_(window), goal_(goal), data_dir_(std::move(data_dir)) {
  SessionController* controller = window_->controller();
  connect(controller, &SessionController::annotationResultsChanged, this, [this] {
    const CalibrationSessionComponent& session = window_->controller()->session();
    if (session.document().wires_segmented && !session.points().segmentation_busy()) OnSegmented();
  });
  connect(controller, &SessionController::stateChanged, this, [this](SessionState state) {
    if (goal_ == Goal::kCalibrated && state == SessionState::kCalibrated) {
      window_->ShowTab(MainWindow::Tab::kResults);
      Finish(true, "calibrated and validated");
    }
  });
  connect(controller, &SessionController::errorOccurred, this,
          [this](const QString& message) { Finish(false, message); });
}

QString PlusDemo::DataFile(const char* name) const { return data_dir_ + "/" + name; }

void PlusDemo::Start() {
  for (const char* name : {kConfig, kCalibration, kValidation}) {
    if (!QFileInfo::exists(DataFile(name))) {
      return Finish(false, DataFile(name) + " is absent: give the folder of PLUS's fCal 2.0 "
                                            "test data with --plus-data DIR");
    }
  }
  auto* phantom = WindowPart<QComboBox>(window_, "phantomChoice");
  phantom->setCurrentIndex(phantom->findData(static_cast<int>(Phantom::kWire)));
  if (!WindowPart<DataSourceWidget>(window_, "dataSource")->SetPhantomDefinition(DataFile(kConfig))) {
    return;  // the error event finishes
  }
  window_->OpenSequence(DataFile(kCalibration));
}

void PlusDemo::OnSegmented() {
  if (reviewed_) return;
  reviewed_ = true;
  window_->ShowTab(MainWindow::Tab::kFrames);
  auto* workspace = WindowPart<AnnotationWorkspace>(window_, "annotationWorkspace");
  workspace->SetCurrentFrame(kShownFrame);
  CalibrationSessionComponent& session = window_->controller()->session();
  if (goal_ == Goal::kSegmented) return Finish(true, "segmented on loading");
  if (goal_ == Goal::kCorrected) {
    const AnnotatedPoint dot = session.document().annotations.at(kShownFrame).points.at(4);
    session.points().RequestAnnotate(kShownFrame, dot.u + 4, dot.v, dot.label);
    return Finish(true, "one dot corrected");
  }
  if (!WindowPart<CalibratePanel>(window_, "calibratePanel")
           ->SetValidationRecording(DataFile(kValidation))) {
    return;
  }
  session.calibration().RequestCalibrate();
}

void PlusDemo::Finish(bool ok, const QString& message) {
  if (done_) return;
  done_ = true;
  // Let the window lay out and paint before anyone looks at it.
  QTimer::singleShot(500, this, [this, ok, message] { emit finished(ok, message); });
}

}  // namespace uscal::ui
