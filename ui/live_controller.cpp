#include "ui/live_controller.h"

#include <QMetaObject>

#include "core/util/errors.h"

namespace uscal::ui {

namespace {

bool IsRecordingState(AcquisitionState state) {
  return state == AcquisitionState::kRecording || state == AcquisitionState::kCapturing ||
         state == AcquisitionState::kStopping;
}

// What a rejected request would need first, by the state it was sent in.
QString Advice(AcquisitionState state) {
  switch (state) {
    case AcquisitionState::kIdle: return "connect first";
    case AcquisitionState::kConnecting: return "wait until the devices are connected";
    case AcquisitionState::kConnectionFailed: return "connect again or disconnect";
    case AcquisitionState::kConnected: return "start a recording (Record or Capture on trigger) first";
    case AcquisitionState::kRecording:
    case AcquisitionState::kCapturing: return "stop the recording first";
    case AcquisitionState::kStopping: return "wait until the recording is written";
    case AcquisitionState::kSourceEnded:
      return "the source has ended (every frame of it was delivered); connect again to start "
             "it over";
  }
  return {};
}

QString RequestWords(AcquisitionInput input) {
  switch (input) {
    case AcquisitionInput::kRequestConnect: return "Connecting";
    case AcquisitionInput::kRequestDisconnect: return "Disconnecting";
    case AcquisitionInput::kRequestStartRecording: return "Recording";
    case AcquisitionInput::kRequestStartCapturing: return "Capturing on trigger";
    case AcquisitionInput::kRequestCapture: return "Capturing a frame";
    case AcquisitionInput::kRequestStop: return "Stopping";
    default: return QString(AcquisitionInputName(input));
  }
}

}  // namespace

QString AcquisitionRejectionText(AcquisitionState state, AcquisitionInput input) {
  return QString("%1 is not possible now (state %2): %3.")
      .arg(RequestWords(input), AcquisitionStateName(state), Advice(state));
}

LiveController::LiveController(QObject* parent) : QObject(parent) {}

LiveController::~LiveController() { component_.reset(); }

AcquisitionObserver LiveController::MakeObserver() {
  // Each callback runs on the acquisition thread and only posts to the GUI thread; `this`
  // is the context, so nothing runs once the controller is gone (the component, joined in
  // the destructor, never calls after that either).
  AcquisitionObserver observer;
  observer.on_transition = [this](AcquisitionState from, AcquisitionInput, AcquisitionState to) {
    QMetaObject::invokeMethod(this, [this, from, to] { OnTransition(from, to); },
                              Qt::QueuedConnection);
  };
  observer.on_rejected = [this](AcquisitionState state, AcquisitionInput input) {
    QMetaObject::invokeMethod(
        this, [this, state, input] { emit requestRejected(AcquisitionRejectionText(state, input)); },
        Qt::QueuedConnection);
  };
  observer.on_message = [this](const std::string& line) {
    const QString text = QString::fromStdString(line);
    QMetaObject::invokeMethod(this, [this, text] { emit messageArrived(text); }, Qt::QueuedConnection);
  };
  observer.on_frame = [this](const TrackedFrame& frame) {
    {
      std::lock_guard<std::mutex> lock(newest_mutex_);
      newest_ = frame;  // shares the image's pixels
    }
    if (!frame_posted_.exchange(true)) {
      QMetaObject::invokeMethod(this, [this] { TakeNewestFrame(); }, Qt::QueuedConnection);
    }
  };
  observer.on_recorded = [this](const TrackedFrame& frame, long long) {
    // Queued in order with the transitions: the GUI sees every recorded frame before the
    // end of its recording.
    if (!forward_recording_frames_.load()) return;
    QMetaObject::invokeMethod(this, [this, frame] { emit recordingFrame(frame); },
                              Qt::QueuedConnection);
  };
  return observer;
}

void LiveController::TakeNewestFrame() {
  frame_posted_.store(false);
  {
    std::lock_guard<std::mutex> lock(newest_mutex_);
    if (!newest_) return;
    latest_frame_ = std::move(newest_);
    newest_.reset();
  }
  const qint64 triggers = stats().triggers;
  if (triggers != triggers_seen_) {
    triggers_seen_ = triggers;
    emit triggered(triggers);
  }
  emit frameArrived();
}

void LiveController::OnTransition(AcquisitionState from, AcquisitionState to) {
  const AcquisitionStats now = stats();
  if (now.triggers != triggers_seen_) {
    triggers_seen_ = now.triggers;
    emit triggered(now.triggers);
  }
  emit stateChanged(to);
  if (IsRecordingState(from) && !IsRecordingState(to)) {
    emit recordingFinished(recording_path_, now.frames_recorded);
  }
}

void LiveController::RequestConnect(const DeviceSetOptions& source) {
  const AcquisitionState current = state();
  if (component_ && current != AcquisitionState::kIdle &&
      current != AcquisitionState::kConnectionFailed &&
      current != AcquisitionState::kSourceEnded) {
    component_->RequestConnect();  // rejected and reported by the component
    return;
  }
  std::vector<std::shared_ptr<Device>> devices;
  try {
    devices = MakeDeviceSet(source);
  } catch (const InputError& e) {
    emit errorOccurred(QString::fromStdString(e.what()));
    return;
  }
  // The space bar and the capture button are one more trigger device, so they count as
  // triggers (the indicator flashes) and are refused outside capturing like the pedal.
  manual_trigger_ = std::make_shared<ManualTrigger>("space bar");
  devices.push_back(manual_trigger_);
  component_.reset();  // joins the previous one's thread before its replacement starts
  latest_frame_.reset();
  triggers_seen_ = 0;
  component_ = std::make_unique<AcquisitionComponent>(ForDeviceSet(source, AcquisitionOptions{}), devices,
                                                      MakeObserver());
  component_->RequestConnect();
}

void LiveController::RequestDisconnect() {
  if (component_) component_->RequestDisconnect();
}

void LiveController::StartRecording(const QString& path, bool on_trigger) {
  if (!component_) {
    emit requestRejected(AcquisitionRejectionText(
        AcquisitionState::kIdle, on_trigger ? AcquisitionInput::kRequestStartCapturing
                                            : AcquisitionInput::kRequestStartRecording));
    return;
  }
  RecordingOptions recording;
  recording.path = path.toStdString();
  recording_path_ = path;
  if (on_trigger) {
    component_->RequestStartCapturing(recording);
  } else {
    component_->RequestStartRecording(recording);
  }
}

void LiveController::RequestStartRecording(const QString& path) { StartRecording(path, false); }
void LiveController::RequestStartCapturing(const QString& path) { StartRecording(path, true); }

void LiveController::RequestCapture() {
  // Delivered only while the devices run; the component decides whether it captures.
  if (!manual_trigger_ || !manual_trigger_->Fire()) {
    emit requestRejected(AcquisitionRejectionText(state(), AcquisitionInput::kRequestCapture));
  }
}

void LiveController::RequestStop() {
  if (component_) component_->RequestStop();
}

bool LiveController::Accepts(AcquisitionInput input) const {
  if (!component_) return input == AcquisitionInput::kRequestConnect;
  return component_->Accepts(input);
}

AcquisitionState LiveController::state() const {
  return component_ ? component_->state() : AcquisitionState::kIdle;
}

AcquisitionStats LiveController::stats() const {
  return component_ ? component_->stats() : AcquisitionStats{};
}

}  // namespace uscal::ui
