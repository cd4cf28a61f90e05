#pragma once
// The Qt face of the LiveCalibrationComponent (core/session/live_calibration_component.h),
// as LiveController is the acquisition's: owns the component and its QtJobRunner, hands it
// the recorded frames, and turns its events (delivered on the GUI thread by the runner) into
// Qt signals. The component segments and solves on the runner's threads; this object never
// computes.
#include <QObject>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>

#include "core/data/tracked_frame.h"
#include "core/session/live_calibration_component.h"
#include "ui/qt_job_runner.h"

namespace uscal::ui {

class LiveCalibrationController : public QObject {
  Q_OBJECT
 public:
  explicit LiveCalibrationController(QObject* parent = nullptr);
  ~LiveCalibrationController() override;

  // Sets the options and starts a run; false (with requestRejected or errorOccurred) when
  // the component refuses either.
  bool RequestStart(const LiveCalibrationOptions& options);
  // One recorded frame, in time order.
  void AddFrame(const TrackedFrame& frame);
  bool RequestStop();
  // The cross-wire: the suggestion on screen (the newest segmented frame's) is confirmed.
  bool RequestConfirmSuggestion() { return component_->RequestConfirmSuggestion(); }
  // After a run stopped: its calibration and status beside `recording` (NAME.calibration.xml,
  // IGSTK XML as `uscal record --calibration-out` writes it, and NAME.live.json, the status
  // as `--report` writes it), both or neither. Returns the paths written; none when the
  // run determined no calibration, or (with `error`) when they cannot be written.
  QStringList KeepCalibration(const QString& recording, QString* error) const;

  LiveState state() const { return component_->state(); }
  const LiveCalibrationStatus& status() const { return component_->status(); }
  const LiveCalibrationOptions& options() const { return component_->options(); }
  // Whether the state accepts `input` (buttons).
  bool Accepts(LiveInput input) const;
  // The newest segmented frame's detection (the overlay of the live image).
  const std::optional<LiveSegmentedFrame>& segmented() const { return segmented_; }

 signals:
  void stateChanged(LiveState state);
  void statusChanged();
  void frameSegmented();
  void requestRejected(const QString& message);
  void errorOccurred(const QString& message);

 private:
  LiveCalibrationEvents MakeEvents();

  QtJobRunner runner_;  // first: outlives the component, which is destroyed before it
  std::unique_ptr<LiveCalibrationComponent> component_;
  std::optional<LiveSegmentedFrame> segmented_;
};

}  // namespace uscal::ui
