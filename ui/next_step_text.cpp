#include "ui/next_step_text.h"

namespace uscal::ui {

QString NextStepText(const CalibrationSessionComponent& session, bool calibration_failed) {
  const bool points = session.annotating();
  const QString features = points ? "annotate the targets (step 2)"
                                  : "detect the lines in every frame (step 2, Detect all frames)";
  switch (session.state()) {
    case SessionState::kNoData:
      return "No data yet: choose the phantom and load a simulated scan, a recording or a "
             "session (step 1).";
    case SessionState::kLoading: return "Loading the data...";
    case SessionState::kDetecting: return "Detecting the lines...";
    case SessionState::kCalibrating: return "Calibrating...";
    case SessionState::kImporting: return "Reading the calibration file...";
    case SessionState::kExporting: return "Writing the calibration file...";
    case SessionState::kFramesLoaded:
      if (points) {
        return QString("No calibration yet: %1, then press Calibrate (step 3). %2.")
            .arg(features, QString::fromStdString(session.points().running_calibration().status));
      }
      return QString("No calibration yet: %1, then press Calibrate (step 3).").arg(features);
    case SessionState::kFeaturesReady:
      if (calibration_failed) {
        return QString("No calibration: the last attempt failed (above). Change the %1 or the "
                       "options, then press Calibrate again (step 3).")
            .arg(points ? "annotations" : "frames or the detector");
      }
      if (points) {
        return QString("Ready to calibrate: press Calibrate (step 3). %1; running "
                       "calibration: %2.")
            .arg(QString::fromStdString(session.points().Progress().Text()),
                 QString::fromStdString(session.points().running_calibration().status));
      }
      return "Ready to calibrate: press Calibrate (step 3).";
    case SessionState::kCalibrated:
    case SessionState::kExported: return "Calibrated.";
  }
  return {};
}

}  // namespace uscal::ui
