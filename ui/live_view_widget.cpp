#include "ui/live_view_widget.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QScrollArea>
#include <QShortcut>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <exception>

#include "core/geometry/frames.h"
#include "core/simulation/truth_json.h"
#include "ui/image_view.h"
#include "ui/live_calibration_panel.h"
#include "ui/live_point_overlay.h"
#include "ui/live_source_form.h"

namespace uscal::ui {

namespace {

// The documents folder, created when missing (a fresh account has none); the application's
// data folder when it cannot be.
QString DefaultRecordingFolder() {
  const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  if (!documents.isEmpty() && QDir().mkpath(documents)) return documents;
  const QString data = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
                       "/recordings";
  QDir().mkpath(data);
  return data;
}

constexpr int kFlashMs = 350;
constexpr int kStatsMs = 250;
const char* kIndicatorIdle = "QLabel { background: #e6e6e6; color: #444; padding: 4px; border-radius: 4px; }";
const char* kIndicatorLit = "QLabel { background: #2ea043; color: white; padding: 4px; border-radius: 4px; "
                            "font-weight: bold; }";

// "tracker_from_probe (ProbeToTracker) at 12.300 s" and the matrix rows, per tool.
QString PoseText(const std::vector<ToolPose>& poses) {
  if (poses.empty()) return "no tracker data yet";
  QStringList lines;
  for (const ToolPose& pose : poses) {
    TransformName name;
    const QString frames = ParsePlusTransformName(pose.transform, &name)
                               ? QString::fromStdString(name.TargetFromSource())
                               : QString::fromStdString(pose.transform);
    lines << QString("%1 (%2) at %3 s%4")
                 .arg(frames, QString::fromStdString(pose.transform))
                 .arg(pose.timestamp, 0, 'f', 3)
                 .arg(pose.status == TransformStatus::kOk ? "" : "  INVALID (tool not seen)");
    for (int r = 0; r < 3; ++r) {
      lines << QString("  %1 %2 %3 %4 mm")
                   .arg(pose.matrix(r, 0), 8, 'f', 4)
                   .arg(pose.matrix(r, 1), 8, 'f', 4)
                   .arg(pose.matrix(r, 2), 8, 'f', 4)
                   .arg(pose.matrix(r, 3), 9, 'f', 2);
    }
  }
  return lines.join("\n");
}

QString HealthText(const std::vector<DeviceHealth>& devices) {
  QStringList lines;
  for (const DeviceHealth& d : devices) {
    QString line = QString::fromStdString(d.device) + ": " +
                   (d.reported ? DeviceStatusName(d.status) : "waiting");
    if (!d.message.empty()) line += " - " + QString::fromStdString(d.message);
    lines << line;
  }
  return lines.isEmpty() ? "no devices" : lines.join("\n");
}

QString Rate(const char* what, double hz, const char* unit) {
  return hz > 0 ? QString("%1: %2 %3").arg(what).arg(hz, 0, 'f', 1).arg(unit)
                : QString("%1: -").arg(what);
}

}  // namespace

LiveViewWidget::LiveViewWidget(LiveController* controller,
                               LiveCalibrationController* calibration, QWidget* parent)
    : QWidget(parent), controller_(controller), calibration_(calibration) {
  source_ = new LiveSourceForm(this);
  calibration_panel_ = new LiveCalibrationPanel(calibration_, this);
  calibration_panel_->setObjectName("liveCalibrationPanel");
  connect_ = Button("Connect", "liveConnectButton");
  disconnect_ = Button("Disconnect", "liveDisconnectButton");
  record_ = Button("Record", "liveRecordButton");
  record_->setToolTip("Record every frame continuously (plane phantoms)");
  capture_mode_ = Button("Capture on trigger", "liveCaptureModeButton");
  capture_mode_->setToolTip("Record one frame per trigger: Capture, the space bar or the pedal "
                            "(wire phantoms)");
  capture_ = Button("Capture (space)", "liveCaptureButton");
  stop_ = Button("Stop", "liveStopButton");
  recording_path_ = new QLineEdit(this);
  recording_path_->setObjectName("liveRecordingPath");
  choose_path_ = Button("...", "liveChooseRecordingPath");
  SetRecordingPath(DefaultRecordingFolder() + "/uscal-recording.igs.mha");
  view_ = new ImageView(this);
  points_overlay_ = new LivePointOverlay(view_);
  view_->setObjectName("liveImageView");
  view_->setMinimumSize(320, 180);
  view_->SetEmptyText("No video yet: choose a source and connect.");
  auto label = [this](const char* name) {
    auto* l = new QLabel(this);
    l->setObjectName(name);
    l->setWordWrap(true);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return l;
  };
  state_ = label("liveStateLabel");
  video_rate_ = label("liveFrameRateLabel");
  tracker_rate_ = label("liveTrackerRateLabel");
  counters_ = label("liveCountersLabel");
  poses_ = label("livePoseReadout");
  poses_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  poses_->setWordWrap(false);
  health_ = label("liveHealthLabel");
  failure_ = label("liveFailureLabel");
  failure_->setStyleSheet("QLabel { color: #86181d; font-weight: bold; }");
  trigger_indicator_ = label("liveTriggerIndicator");
  trigger_indicator_->setStyleSheet(kIndicatorIdle);
  trigger_indicator_->setText("Triggers (pedal, space bar): 0");
  message_ = label("liveMessageLabel");
  stats_timer_ = new QTimer(this);
  stats_timer_->setSingleShot(true);
  stats_timer_->setInterval(kStatsMs);
  connect(stats_timer_, &QTimer::timeout, this, &LiveViewWidget::ShowStats);
  open_recording_ = Button("Calibrate this recording", "liveOpenRecordingButton");
  open_recording_->hide();
  pivot_recording_ = Button("Pivot-calibrate this recording", "livePivotRecordingButton");
  pivot_recording_->hide();
  review_calibration_ = Button("Review this calibration", "liveReviewCalibrationButton");
  review_calibration_->hide();

  auto* connection = new QHBoxLayout;
  connection->addWidget(connect_);
  connection->addWidget(disconnect_);
  auto* path_row = new QHBoxLayout;
  path_row->addWidget(new QLabel("record to", this));
  path_row->addWidget(recording_path_, 1);
  path_row->addWidget(choose_path_);
  auto* recording = new QHBoxLayout;
  recording->addWidget(record_);
  recording->addWidget(capture_mode_);
  recording->addWidget(capture_);
  recording->addWidget(stop_);
  auto* rates = new QGridLayout;
  rates->addWidget(state_, 0, 0);
  rates->addWidget(trigger_indicator_, 0, 1);
  rates->addWidget(video_rate_, 1, 0);
  rates->addWidget(tracker_rate_, 1, 1);
  rates->addWidget(counters_, 2, 0, 1, 2);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(source_);
  layout->addLayout(connection);
  layout->addLayout(path_row);
  layout->addLayout(recording);
  // The image with its rates is a pane of its own, which the window shows in its centre
  // while this tab is shown (the centre's session image is not needed then, and the live
  // image gets the room); below the controls, one of two pages: the live calibration (its
  // mode) or the devices' readouts.
  image_pane_ = new QWidget(this);
  image_pane_->setObjectName("liveImagePane");
  auto* image_layout = new QVBoxLayout(image_pane_);
  image_layout->setContentsMargins(0, 0, 0, 0);
  image_layout->addWidget(view_, 1);
  image_layout->addLayout(rates);
  auto* devices = new QWidget(this);
  auto* devices_layout = new QVBoxLayout(devices);
  devices_layout->setContentsMargins(4, 4, 4, 4);
  devices_layout->addWidget(poses_);
  devices_layout->addWidget(health_);
  devices_layout->addStretch(1);
  auto* details = new QTabWidget(this);
  details->setObjectName("liveDetailTabs");
  details->setDocumentMode(true);
  details->addTab(devices, "Devices");
  // On a small screen (1366 x 768) the live calibration's page scrolls, deliberately and
  // only vertically, instead of squeezing its bars and chart into each other (issue 18).
  auto* calibration_scroll = new QScrollArea(this);
  calibration_scroll->setObjectName("liveCalibrationScroll");
  calibration_scroll->setWidget(calibration_panel_);
  calibration_scroll->setWidgetResizable(true);
  calibration_scroll->setFrameShape(QFrame::NoFrame);
  calibration_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  details->addTab(calibration_scroll, "Live calibrate");
  layout->addWidget(details, 1);
  layout->addWidget(failure_);
  layout->addWidget(message_);
  layout->addWidget(open_recording_);
  layout->addWidget(pivot_recording_);
  layout->addWidget(review_calibration_);

  connect(connect_, &QPushButton::clicked, this, [this] {
    open_recording_->hide();
    pivot_recording_->hide();
    const DeviceSetOptions source = source_->Options();
    poses_only_tool_ = QString::fromStdString(source.poses_only);
    source_phantom_ = QString::fromStdString(source.simulated);
    view_->SetImage(GrayImage());
    view_->SetEmptyText(
        poses_only_tool_.isEmpty()
            ? "No video yet: connecting."
            : QString("Poses only: a frame for every pose of %1, no images.").arg(poses_only_tool_));
    controller_->RequestConnect(source);
  });
  connect(disconnect_, &QPushButton::clicked, controller_, &LiveController::RequestDisconnect);
  connect(record_, &QPushButton::clicked, this, [this] {
    // Pressed while connecting: kept, and started once the devices are connected.
    if (controller_->state() == AcquisitionState::kConnecting) {
      record_queued_ = true;
      ShowMessage("Recording starts as soon as the devices are connected.", false);
      return;
    }
    controller_->RequestStartRecording(recording_path_->text().trimmed());
  });
  connect(capture_mode_, &QPushButton::clicked, this,
          [this] { controller_->RequestStartCapturing(recording_path_->text().trimmed()); });
  connect(capture_, &QPushButton::clicked, controller_, &LiveController::RequestCapture);
  connect(stop_, &QPushButton::clicked, controller_, &LiveController::RequestStop);
  connect(choose_path_, &QPushButton::clicked, this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, "Record to", recording_path_->text(),
                                     "Tracked sequences (*.igs.mha *.igs.mhd *.igs.nrrd)");
    if (!path.isEmpty()) SetRecordingPath(path);
  });
  connect(open_recording_, &QPushButton::clicked, this,
          [this] { emit openRecordingRequested(finished_path_, source_phantom_); });
  connect(pivot_recording_, &QPushButton::clicked, this,
          [this] { emit pivotRecordingRequested(finished_path_, poses_only_tool_); });
  connect(review_calibration_, &QPushButton::clicked, this, [this] {
    review_calibration_->hide();
    emit liveCalibrationReviewRequested(QString::fromStdString(run_.recording), run_.phantom,
                                        run_.roi);
  });
  connect(calibration_panel_, &LiveCalibrationPanel::startRequested, this,
          &LiveViewWidget::StartLiveCalibration);
  // The space bar captures while the live view (or a button in it) has the focus; text
  // fields keep their spaces.
  auto* space = new QShortcut(QKeySequence(Qt::Key_Space), this);
  space->setContext(Qt::WidgetWithChildrenShortcut);
  // During a live cross-wire calibration it (and the pedal) confirms the suggestion instead.
  connect(space, &QShortcut::activated, this, [this] {
    if (!ConfirmsSuggestions()) return controller_->RequestCapture();
    if (calibration_->RequestConfirmSuggestion()) ShowSegmentedFrame();  // the new count
  });
  setFocusPolicy(Qt::StrongFocus);

  connect(controller_, &LiveController::stateChanged, this, [this](AcquisitionState state) {
    ShowState(state);
    ShowStats();
  });
  connect(controller_, &LiveController::frameArrived, this, &LiveViewWidget::ShowFrame);
  connect(controller_, &LiveController::messageArrived, this, [this](const QString& line) {
    ShowMessage(line, false);
    ShowStats();
  });
  connect(controller_, &LiveController::requestRejected, this, [this](const QString& text) {
    // A pedal press while recording confirms, it does not capture: not an error.
    const QString capture =
        AcquisitionRejectionText(controller_->state(), AcquisitionInput::kRequestCapture);
    if (ConfirmsSuggestions() && text == capture) return;
    ShowMessage(text, true);
    // A run whose recording was refused has nothing to calibrate.
    if (live_run_ && controller_->state() != AcquisitionState::kRecording) EndLiveRun();
  });
  connect(controller_, &LiveController::errorOccurred, this,
          [this](const QString& text) { ShowMessage(text, true); });
  connect(controller_, &LiveController::triggered, this, &LiveViewWidget::FlashTrigger);
  connect(controller_, &LiveController::triggered, this, [this] {
    if (ConfirmsSuggestions()) calibration_->RequestConfirmSuggestion();  // the pedal
  });
  connect(controller_, &LiveController::recordingFinished, this, &LiveViewWidget::OfferRecording);
  connect(controller_, &LiveController::recordingFrame, this, [this](const TrackedFrame& frame) {
    if (live_run_) calibration_->AddFrame(frame);
  });
  connect(calibration_, &LiveCalibrationController::stateChanged, this,
          &LiveViewWidget::OnLiveStateChanged);
  connect(calibration_, &LiveCalibrationController::frameSegmented, this,
          &LiveViewWidget::ShowSegmentedFrame);
  connect(calibration_, &LiveCalibrationController::statusChanged, this, [this] {
    // "Stop when good enough": the recording stops, and with it the run.
    if (live_run_ && !stop_sent_when_good_ && calibration_panel_->stop_when_good() &&
        calibration_->status().good_enough) {
      stop_sent_when_good_ = true;
      controller_->RequestStop();
    }
  });
  connect(calibration_, &LiveCalibrationController::requestRejected, this,
          [this](const QString& text) { ShowMessage(text, true); });
  connect(calibration_, &LiveCalibrationController::errorOccurred, this,
          [this](const QString& text) { ShowMessage(text, true); });
  ShowState(controller_->state());
  ShowStats();
}

QPushButton* LiveViewWidget::Button(const QString& text, const char* name) {
  auto* button = new QPushButton(text, this);
  button->setObjectName(name);
  return button;
}

void LiveViewWidget::SetRecordingPath(const QString& path) { recording_path_->setText(path); }

void LiveViewWidget::ShowState(AcquisitionState state) {
  // The label and the buttons change together, when the transition reaches this thread.
  const bool ended = state == AcquisitionState::kSourceEnded;
  state_->setText(QString("State: %1%2").arg(AcquisitionStateName(state),
                                             ended ? " (the source has ended)" : ""));
  if (ended) {
    ShowMessage("The source has ended: every frame of it was delivered. Connect again to "
                "start it over.", false);
  }
  if (record_queued_ && state != AcquisitionState::kConnecting) {
    record_queued_ = false;
    if (state == AcquisitionState::kConnected && !controller_->source_ended()) {
      controller_->RequestStartRecording(recording_path_->text().trimmed());
    } else if (state != AcquisitionState::kRecording) {
      ShowMessage("The recording asked for while connecting did not start: the connection "
                  "did not succeed.", true);
    }
  }
  EnableButtons();
}

void LiveViewWidget::EnableButtons() {
  const LiveController& c = *controller_;
  connect_->setEnabled(c.Accepts(AcquisitionInput::kRequestConnect));
  disconnect_->setEnabled(c.Accepts(AcquisitionInput::kRequestDisconnect));
  record_->setEnabled(c.Accepts(AcquisitionInput::kRequestStartRecording) ||
                      (c.state() == AcquisitionState::kConnecting && !record_queued_));
  capture_mode_->setEnabled(c.Accepts(AcquisitionInput::kRequestStartCapturing));
  capture_->setEnabled(c.Accepts(AcquisitionInput::kRequestCapture));
  stop_->setEnabled(c.Accepts(AcquisitionInput::kRequestStop));
  // A new recording's target can be chosen whenever one can start.
  const bool can_start = record_->isEnabled() || capture_mode_->isEnabled();
  recording_path_->setEnabled(can_start || connect_->isEnabled());
  choose_path_->setEnabled(recording_path_->isEnabled());
  source_->SetEditable(connect_->isEnabled());
  calibration_panel_->SetStartEnabled(c.Accepts(AcquisitionInput::kRequestStartRecording));
}

void LiveViewWidget::ShowStats() {
  const AcquisitionStats stats = controller_->stats();
  const char* frames = poses_only_tool_.isEmpty() ? "Video" : "Frames (one per pose)";
  video_rate_->setText(Rate(frames, stats.video_rate_hz, "frames/s"));
  tracker_rate_->setText(Rate("Tracker", stats.tracker_rate_hz, "Hz"));
  counters_->setText(QString("%1 received, %2 recorded, %3 dropped, %4 without pose%5")
                         .arg(stats.frames_received)
                         .arg(stats.frames_recorded)
                         .arg(stats.frames_dropped)
                         .arg(stats.frames_without_pose)
                         .arg(stats.recording_path.empty()
                                  ? QString()
                                  : " - recording to " + QString::fromStdString(stats.recording_path)));
  poses_->setText(PoseText(stats.last_poses));
  health_->setText(HealthText(stats.devices));
  failure_->setText(stats.failure.empty() ? QString()
                                          : "Failure: " + QString::fromStdString(stats.failure));
  failure_->setVisible(!stats.failure.empty());
}

void LiveViewWidget::ShowFrame() {
  // The video at its own rate; while a live calibration runs, the newest segmented frame's
  // line is drawn over it (ShowSegmentedFrame), otherwise none.
  const auto& frame = controller_->latest_frame();
  if (frame && !frame->image.empty()) view_->SetImage(frame->image);  // poses only: no image
  if (!LiveRunning() && view_->detection()) view_->SetDetection(std::nullopt, 0);
  if (!LiveRunning() && points_overlay_->frame()) points_overlay_->SetFrame(std::nullopt);
  // The rates and counters at most every kStatsMs, not with every frame: each new text
  // lays its labels out again, which at 30 frames/s cost the GUI thread more than the image.
  if (!stats_timer_->isActive()) stats_timer_->start();
}

bool LiveViewWidget::ReviewableRun() const {
  return LiveFeaturesOf(run_.phantom) == LiveFeatures::kLines;
}

bool LiveViewWidget::ConfirmsSuggestions() const {
  return LiveRunning() && calibration_->options().features() == LiveFeatures::kSuggestions;
}

bool LiveViewWidget::LiveRunning() const {
  const LiveState state = calibration_->state();
  return state == LiveState::kCollecting || state == LiveState::kSolving ||
         state == LiveState::kStopping;
}

void LiveViewWidget::StartLiveCalibration() {
  const QString path = recording_path_->text().trimmed();
  if (!controller_->Accepts(AcquisitionInput::kRequestStartRecording)) {
    ShowMessage(AcquisitionRejectionText(controller_->state(),
                                         AcquisitionInput::kRequestStartRecording), true);
    return;
  }
  LiveCalibrationOptions options;
  QString why;
  if (!calibration_panel_->Options(&options, &why)) {
    ShowMessage(why, true);
    return;
  }
  // Beside the recording, where `uscal record --live-calibrate` keeps them.
  const bool lines = options.features() == LiveFeatures::kLines;
  options.observations_path =
      PathBesideSequence(path.toStdString(), lines ? ".lines.csv" : ".points.csv");
  options.calibration.source = options.observations_path;
  if (!calibration_->RequestStart(options)) return;  // refused in words (the signals)
  run_ = LiveRunMarker{path.toStdString(), options.observations_path, options.phantom,
                       options.target_mm, calibration_panel_->roi()};
  QString error;
  if (!run_marker_path_.isEmpty()) {
    try {
      WriteLiveRunMarker(run_marker_path_.toStdString(), run_);
    } catch (const std::exception& e) {
      ShowMessage("The live calibration runs, but a kill would not be offered for review at "
                  "the next start: " + QString::fromStdString(e.what()), true);
    }
  }
  open_recording_->hide();
  pivot_recording_->hide();
  review_calibration_->hide();
  live_run_ = true;
  stop_sent_when_good_ = false;
  controller_->SetForwardRecordingFrames(true);
  controller_->RequestStartRecording(path);
}

void LiveViewWidget::EndLiveRun() {
  live_run_ = false;
  controller_->SetForwardRecordingFrames(false);
  calibration_->RequestStop();
}

void LiveViewWidget::OnLiveStateChanged(LiveState state) {
  if (state != LiveState::kStopped) return;
  if (!run_marker_path_.isEmpty()) RemoveLiveRunMarker(run_marker_path_.toStdString());
  const QString recording = QString::fromStdString(run_.recording);
  const LiveCalibrationStatus& status = calibration_->status();
  QString error;
  const QStringList kept = calibration_->KeepCalibration(recording, &error);
  if (!error.isEmpty()) {
    ShowMessage("The live calibration could not be kept beside the recording: " + error, true);
  } else if (!kept.isEmpty()) {
    const QString observations =
        QString::fromStdString(calibration_->options().observations_path);
    ShowMessage(QString("Kept beside the recording: its observations %1, the calibration %2 and "
                        "its report %3.")
                    .arg(QFileInfo(observations).fileName(), QFileInfo(kept[0]).fileName(),
                         QFileInfo(kept[1]).fileName()),
                false);
  }
  // The session's review re-detects lines: the point phantoms' calibration stays in the files
  // kept beside the recording (`uscal calibrate --points` reads their observations).
  if (status.frames_received > 0 && QFileInfo::exists(recording) && ReviewableRun()) {
    OfferReview(QString("Review this calibration in the session: %1 (%2 frames)")
                    .arg(QFileInfo(recording).fileName())
                    .arg(status.frames_received));
  }
}

void LiveViewWidget::OfferReview(const QString& text) {
  // The live run's recording replaces "Calibrate this recording": one offer, one action.
  open_recording_->hide();
  review_calibration_->setText(text);
  review_calibration_->show();
}

void LiveViewWidget::ShowSegmentedFrame() {
  // The segmenter works in batches off the GUI thread, so the line is that of a frame at most
  // one batch older than the video's (about 0.1 s at 30 frames/s): the video keeps its full
  // rate instead of waiting for each batch (issue 20: at least 25 of 30 frames/s shown).
  const auto& segmented = calibration_->segmented();
  if (!LiveRunning() || !segmented) return;
  if (segmented->features != LiveFeatures::kLines) {
    return points_overlay_->SetFrame(segmented, calibration_->status().frames_with_features);
  }
  view_->SetDetection(segmented->detection, calibration_->options().detector.fraction);
}

bool LiveViewWidget::SetRunMarkerPath(const QString& path) {
  run_marker_path_ = path;
  if (path.isEmpty()) return false;
  std::optional<LiveRunMarker> found;
  try {
    found = ReadLiveRunMarker(path.toStdString());
  } catch (const std::exception& e) {  // left for the user to look at, never acted on
    ShowMessage(QString("A live calibration's marker could not be read, so nothing is offered "
                        "from it: %1").arg(QString::fromStdString(e.what())), true);
    return false;
  }
  const QString recording = found ? QString::fromStdString(found->recording) : QString();
  if (!found || !QFileInfo::exists(recording)) return false;
  run_ = *found;
  calibration_panel_->SetPhantom(run_.phantom);
  ShowMessage(QString("A live calibration did not end (the studio was closed or killed while "
                      "scanning): its recording %1 and its observations were kept.")
                  .arg(recording), false);
  if (ReviewableRun()) {
    OfferReview(QString("Calibrate what was kept: %1").arg(QFileInfo(recording).fileName()));
  }
  return true;
}

void LiveViewWidget::ShowMessage(const QString& text, bool is_error) {
  message_->setText(text);
  message_->setStyleSheet(is_error ? "QLabel { background: #fff5d6; color: #6a4b00; padding: 4px; }"
                                   : "QLabel { color: #333; }");
}

void LiveViewWidget::FlashTrigger(qint64 triggers) {
  trigger_indicator_->setText(QString("Triggers (pedal, space bar): %1").arg(triggers));
  trigger_indicator_->setStyleSheet(kIndicatorLit);
  const int generation = ++flash_generation_;
  QTimer::singleShot(kFlashMs, this, [this, generation] {
    if (generation == flash_generation_) trigger_indicator_->setStyleSheet(kIndicatorIdle);
  });
}

void LiveViewWidget::OfferRecording(const QString& path, qint64 frames) {
  if (live_run_) {
    EndLiveRun();  // its review is offered once the calibration has stopped
    return;
  }
  if (frames <= 0 || !QFileInfo::exists(path)) return;  // no frame: no file
  finished_path_ = path;
  // Poses alone cannot be calibrated as a scan: they are a pivot calibration's input.
  QPushButton* offer = poses_only_tool_.isEmpty() ? open_recording_ : pivot_recording_;
  offer->setText(QString("%1 this recording: %2 (%3 %4)")
                     .arg(poses_only_tool_.isEmpty() ? "Calibrate" : "Pivot-calibrate")
                     .arg(QFileInfo(path).fileName())
                     .arg(frames)
                     .arg(poses_only_tool_.isEmpty() ? "frames" : "poses"));
  offer->show();
}

}  // namespace uscal::ui
