#pragma once
// The Qt face of the AcquisitionComponent (devices/acquisition_component.h), as
// SessionController is the calibration session's: owns the component, sends it the live
// view's requests and turns its observer callbacks, which run on the acquisition thread,
// into Qt signals emitted on the GUI thread (queued calls). It never computes: what the view
// shows is the component's state, stats and frames. Video frames are coalesced: only the
// newest one waits for the GUI thread, so a busy GUI shows fewer frames instead of queueing.
#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>

#include "core/data/tracked_frame.h"
#include "devices/acquisition_component.h"
#include "devices/device_set.h"
#include "devices/manual_trigger.h"

namespace uscal::ui {

class LiveController : public QObject {
  Q_OBJECT
 public:
  explicit LiveController(QObject* parent = nullptr);
  ~LiveController() override;  // stops the component (a recording keeps its frames)

  // Makes the devices of `source` and connects them. The devices are fixed per connection:
  // a new component is built when the current one is Idle, ConnectionFailed or SourceEnded
  // (or absent); otherwise the request goes to the current component, which rejects it. A
  // source that cannot be built (a malformed address, a bad playback file) is reported by
  // errorOccurred.
  void RequestConnect(const DeviceSetOptions& source);
  void RequestDisconnect();
  void RequestStartRecording(const QString& path);
  void RequestStartCapturing(const QString& path);
  void RequestCapture();
  void RequestStop();

  // Whether the component's state accepts `input`; without a component only connecting.
  bool Accepts(AcquisitionInput input) const;
  AcquisitionState state() const;
  AcquisitionStats stats() const;
  // A finite source (the simulated scan, a playback) delivered everything: the component's
  // SourceEnded state, in which it refuses recording in words until the next connection.
  bool source_ended() const { return state() == AcquisitionState::kSourceEnded; }
  // The newest paired frame shown (none before the first).
  const std::optional<TrackedFrame>& latest_frame() const { return latest_frame_; }
  // While on, every frame written to the recording is also handed, in order and none
  // skipped, to recordingFrame (the live calibration's input); the video shown stays
  // coalesced.
  void SetForwardRecordingFrames(bool forward) { forward_recording_frames_.store(forward); }

 signals:
  void stateChanged(AcquisitionState state);
  // A new frame is in latest_frame(); the stats have moved on too.
  void frameArrived();
  // One line from the component (device status, recording results).
  void messageArrived(const QString& line);
  // A request the state did not accept, in words with what to do.
  void requestRejected(const QString& message);
  void errorOccurred(const QString& message);
  void triggered(qint64 triggers);
  // A recording ended (stopped, limit, source ended, device failure) with `frames` in `path`.
  void recordingFinished(const QString& path, qint64 frames);
  // A frame written to the recording (SetForwardRecordingFrames): every one, in order.
  void recordingFrame(const TrackedFrame& frame);

 private:
  AcquisitionObserver MakeObserver();
  void OnTransition(AcquisitionState from, AcquisitionState to);
  void TakeNewestFrame();
  void StartRecording(const QString& path, bool on_trigger);

  std::shared_ptr<ManualTrigger> manual_trigger_;  // the space bar and the capture button
  std::unique_ptr<AcquisitionComponent> component_;
  QString recording_path_;  // of the recording requested last
  qint64 triggers_seen_ = 0;
  std::optional<TrackedFrame> latest_frame_;
  // Written on the acquisition thread, taken on the GUI thread.
  std::mutex newest_mutex_;
  std::optional<TrackedFrame> newest_;
  std::atomic<bool> frame_posted_{false};
  std::atomic<bool> forward_recording_frames_{false};
};

// "Recording is not possible now (state Idle): connect first." for a rejected request.
QString AcquisitionRejectionText(AcquisitionState state, AcquisitionInput input);

}  // namespace uscal::ui
