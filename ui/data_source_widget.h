#pragma once
// Step 1: which phantom the frames show and where they come from: the simulated device
// (the default, in-process: no files, no hardware), a recorded sequence (.igs.mha/.igs.mhd),
// or a saved session; for a recorded wire phantom, its definition file. Live devices are in
// the Live tab (ui/live_view_widget.h).
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QWidget>

#include "ui/elided_label.h"
#include "ui/session_controller.h"

namespace uscal::ui {

// The phantoms of Prager 1998 and Yaniv 2011 that a calibration can use, plane phantoms
// first (the workflow this window completes).
inline constexpr Phantom kCalibrationPhantoms[] = {
    Phantom::kCambridge, Phantom::kSingleWall, Phantom::kCrossWire,
    Phantom::kThreeWire, Phantom::kWire,       Phantom::kPointer};

class DataSourceWidget : public QWidget {
  Q_OBJECT
 public:
  DataSourceWidget(SessionController* controller, QWidget* parent = nullptr);

  Phantom phantom() const;
  // The simulated scan of the chosen phantom, seed and frame count.
  void LoadSimulated();
  void OpenSequence(const QString& path);
  // What "Phantom definition..." does with the file chosen (formats.md 2.3).
  bool SetPhantomDefinition(const QString& path);

 signals:
  // "Open session...": the window makes the file the session (it autosaves there).
  void openSessionRequested(const QString& path);

 private:
  void ShowState();
  void ShowDocument();
  void ShowPhantomDefinition();

  SessionController* controller_;
  QComboBox* phantom_;
  QSpinBox* seed_;
  QSpinBox* frames_;
  QPushButton* simulate_;
  QPushButton* open_sequence_;
  QPushButton* open_session_;
  QPushButton* phantom_definition_;
  ElidedLabel* phantom_definition_label_;  // one line: the buttons below stay put
  QLabel* source_;
};

}  // namespace uscal::ui
