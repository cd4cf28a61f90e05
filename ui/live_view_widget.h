#pragma once
// The "Live" tab of uscal-studio (issue 9): choose a source, connect, watch the video with
// each tool's pose (tracker_from_<tool>, with its PLUS name), the video and tracker rates,
// the received / recorded / dropped counters, the state, each device's health and a failure
// in words; record continuously or capture one frame per trigger (Capture button, space bar,
// foot pedal; the indicator flashes on each trigger); when a recording ends, open it in the
// calibration session, or, when the tracker alone was recorded (poses only), pivot-calibrate
// it. "Live calibrate" (issue 20, LiveCalibrationPanel) records the same way and calibrates
// while the user scans: the video then shows the newest segmented frame's detected line,
// and the panel the coverage, the precision chart, the advice and the stop signal; when it
// stops, the calibration opens in the session for review and export. A run in progress
// leaves a marker beside the session (core/session/live_run_marker.h), so a studio killed mid-scan offers
// the calibration of what was kept at its next start. Buttons are enabled from the
// controllers' Accepts(input) on every state change; the widget only sends requests and
// shows what the components report.
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTimer>
#include <QWidget>

#include "ui/live_calibration_controller.h"
#include "ui/live_controller.h"
#include "core/session/live_run_marker.h"

namespace uscal::ui {

class ImageView;
class LiveCalibrationPanel;
class LivePointOverlay;
class LiveSourceForm;

class LiveViewWidget : public QWidget {
  Q_OBJECT
 public:
  LiveViewWidget(LiveController* controller, LiveCalibrationController* calibration,
                 QWidget* parent = nullptr);

  LiveSourceForm* source_form() { return source_; }
  ImageView* image_view() { return view_; }
  // The live image with its state, rates and counters: the window shows it in its centre
  // while the Live tab is shown (MainWindow), so it is not in this widget's layout.
  QWidget* image_pane() { return image_pane_; }
  // The recording's target (default: uscal-recording.igs.mha in the documents folder).
  void SetRecordingPath(const QString& path);
  // Where a live calibration run keeps its marker (beside the session). A marker already
  // there is a run that did not end (a kill, a crash): its recording is offered for review.
  // Returns true when such a run was found.
  bool SetRunMarkerPath(const QString& path);

 signals:
  // "Calibrate this recording" was pressed for the recording at `path`, of the phantom
  // `phantom` (the simulated source's; empty when the source does not say).
  void openRecordingRequested(const QString& path, const QString& phantom);
  // "Pivot-calibrate this recording" was pressed for a recording of `tool`'s poses alone.
  void pivotRecordingRequested(const QString& path, const QString& tool);
  // "Review this calibration" was pressed: the live calibration's recording at `path`, of
  // `phantom`, with its detector's `roi`, goes to the session to be calibrated there
  // (RecordingReview).
  void liveCalibrationReviewRequested(const QString& path, Phantom phantom,
                                      const std::optional<RoiShape>& roi);

 private:
  void ShowState(AcquisitionState state);
  void EnableButtons();
  void ShowStats();
  void ShowFrame();
  void ShowMessage(const QString& text, bool is_error);
  void FlashTrigger(qint64 triggers);
  void OfferRecording(const QString& path, qint64 frames);
  void StartLiveCalibration();
  // The recording of a run ended (stopped, good enough, the source ended, refused): the
  // live calibration solves what it has and stops.
  void EndLiveRun();
  void OnLiveStateChanged(LiveState state);
  void ShowSegmentedFrame();
  void OfferReview(const QString& text);
  bool LiveRunning() const;
  // A live cross-wire calibration runs: the space bar and the pedal confirm its suggestion.
  bool ConfirmsSuggestions() const;
  // The run's recording can be calibrated in the session (a plane phantom's).
  bool ReviewableRun() const;
  QPushButton* Button(const QString& text, const char* name);

  LiveController* controller_;
  LiveCalibrationController* calibration_;
  LiveCalibrationPanel* calibration_panel_;
  LiveSourceForm* source_;
  QPushButton* connect_;
  QPushButton* disconnect_;
  QPushButton* record_;
  QPushButton* capture_mode_;
  QPushButton* capture_;
  QPushButton* stop_;
  QLineEdit* recording_path_;
  QPushButton* choose_path_;
  ImageView* view_;
  QWidget* image_pane_;
  LivePointOverlay* points_overlay_;  // wire dots, cross-wire suggestion
  QLabel* state_;
  QLabel* video_rate_;
  QLabel* tracker_rate_;
  QLabel* counters_;
  QLabel* poses_;
  QLabel* health_;
  QLabel* failure_;
  QLabel* trigger_indicator_;
  QLabel* message_;
  QTimer* stats_timer_;  // the stats shown after a frame, at most four times a second
  QPushButton* open_recording_;
  QPushButton* pivot_recording_;
  QPushButton* review_calibration_;
  QString finished_path_;
  QString poses_only_tool_;  // of the connection the recording came from; "": images
  QString source_phantom_;   // of the connection (simulated sources only)
  bool record_queued_ = false;  // Record pressed while connecting: starts once connected
  // The live calibration run whose recording is under way (frames go to the calibration).
  bool live_run_ = false;
  bool stop_sent_when_good_ = false;
  LiveRunMarker run_;         // of the newest run (or the interrupted one found at start)
  QString run_marker_path_;   // "": runs leave no marker
  int flash_generation_ = 0;  // the newest flash's, so an older reset does not end it early
};

}  // namespace uscal::ui
