#pragma once
// Walks the plane workflow on the embedded demo (a simulated Cambridge scan, seed 1) up to
// a chosen step, through the same requests the buttons send, driven by the session's state
// signals (no waiting loops). `uscal-studio --demo --screenshot FILE --screenshot-step STEP`
// uses it to picture each step for docs/screenshots; GUI tests use it to get to a step.
#include <QObject>
#include <QString>
#include <QTemporaryDir>
#include <memory>
#include <optional>

#include "ui/main_window.h"

namespace uscal::ui {

// kLive: the Live tab connected to the simulated device pair, frames flowing. kPivot and
// kEvaluate: the Pivot and Evaluation tabs on simulated files written by the core into a
// temporary folder (app/demo/studio_demo_files.h).
// kAnnotate, kResiduals, kWalkthrough, kCrossWireResults (Results before calibrating),
// kCrossWireCalibrated (after): the simulated cross-wire scan annotated (AnnotationDemo).
// kPlusSegmented, kPlusCorrected, kPlusCalibrated: PLUS's fCal 2.0 recordings (PlusDemo).
// kLiveCalibratePoor, kLiveCalibrateGood: the Live tab live-calibrating the simulated
// Cambridge scan whose operator first slides the probe without tilting it, then follows the
// advice; pictured while the motion is poor (the advice names it), and at "good enough".
enum class DemoStep {
  kLoad, kRoi, kDetect, kCalibrate, kScene, kExport, kLive, kPivot, kEvaluate,
  kAnnotate, kResiduals, kWalkthrough, kCrossWireResults, kCrossWireCalibrated,
  kPlusSegmented, kPlusCorrected, kPlusCalibrated, kLiveCalibratePoor, kLiveCalibrateGood
};

// "load", "roi", "detect", "calibrate", "scene", "export", "live", "pivot", "evaluate";
// nullopt for anything else.
std::optional<DemoStep> ParseDemoStep(const QString& text);
QString DemoStepNames();

class DemoWorkflow : public QObject {
  Q_OBJECT
 public:
  // `export_path` is where the export step writes the IGSTK XML.
  DemoWorkflow(MainWindow* window, DemoStep target, QString export_path, QObject* parent = nullptr);

  // Where the PLUS steps find PLUS's fCal 2.0 files (default ../shared/data).
  void SetPlusDataFolder(const QString& folder) { plus_data_ = folder; }
  // Loads the demo scan (or starts from the state a restored session reached).
  void Start();

 signals:
  // The target step was reached and shown; `ok` is false when a step failed.
  void finished(bool ok, const QString& message);

 private:
  void Advance(SessionState state);
  // The Live tab shown; a source that fails ends the demo with its failure.
  LiveController* ShowLiveTabFailingOnErrors();
  void StartLive();
  void StartLiveCalibration();
  void StartPivot();
  void StartEvaluate();
  void StartAnnotation();
  void StartPlus();
  void Finish(bool ok, const QString& message);

  MainWindow* window_;
  DemoStep target_;
  QString export_path_;
  QString plus_data_ = "../shared/data";
  bool done_ = false;
  std::unique_ptr<QTemporaryDir> demo_files_;  // the pivot and evaluation steps' inputs
};

}  // namespace uscal::ui
