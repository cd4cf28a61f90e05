#pragma once
// The Pivot tab (issue 8, "Pointer and pivot"): choose a recording of the stylus turned about
// a fixed point (a tracked sequence with <Tool>ToTracker, or a poses CSV), run the pivot
// calibration off the GUI thread, see the tip in the stylus frame, the pivot in the tracker
// frame, the RMS and Detmer 1994's per-axis spread, and hand the tip to the pointer method
// ("Use for pointer calibration" -> RequestSetStylusTip). The solver settings fill the same
// PivotOptions as `uscal pivot`'s flags. All figures come from the core's PivotReport.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QWidget>

#include "ui/evaluation_controller.h"
#include "ui/session_controller.h"

namespace uscal::ui {

class PivotPanel : public QWidget {
  Q_OBJECT
 public:
  PivotPanel(EvaluationController* controller, SessionController* session,
             QWidget* parent = nullptr);

  // What the Run button does, on `path` (the file field is set to it).
  bool CalibrateFile(const QString& path);
  // The same on a recording of `tool`'s poses (the Live tab's, poses only).
  bool CalibrateRecording(const QString& path, const QString& tool);
  // What "Use for pointer calibration" does.
  bool UseTipForPointer();
  PivotOptions Options() const;

 private:
  void ShowError(const QString& message);  // empty: hidden
  void ShowState();
  void ShowReport();

  EvaluationController* controller_;
  SessionController* session_;
  QLineEdit* path_;
  QLineEdit* tool_;
  QComboBox* solver_;
  QCheckBox* ransac_;
  QDoubleSpinBox* threshold_;
  QPushButton* browse_;
  QPushButton* run_;
  QPushButton* use_tip_;
  QLabel* state_;
  QLabel* summary_;
  QLabel* error_;
  QTableWidget* axes_;
  QPlainTextEdit* full_report_;
};

}  // namespace uscal::ui
