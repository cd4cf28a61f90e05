#include "ui/live_calibration_controller.h"

#include <exception>

#include "core/simulation/truth_json.h"
#include "core/util/atomic_file.h"

namespace uscal::ui {

LiveCalibrationController::LiveCalibrationController(QObject* parent)
    : QObject(parent),
      component_(std::make_unique<LiveCalibrationComponent>(&runner_, MakeEvents())) {}

LiveCalibrationController::~LiveCalibrationController() { component_.reset(); }

LiveCalibrationEvents LiveCalibrationController::MakeEvents() {
  // The runner delivers every event on the GUI thread; `this` outlives the component.
  LiveCalibrationEvents events;
  events.state_changed = [this](LiveState, LiveInput, LiveState to) { emit stateChanged(to); };
  events.request_rejected = [this](const LiveRejection& rejection) {
    emit requestRejected(QString::fromStdString(rejection.message));
  };
  events.error = [this](const std::string& message) {
    emit errorOccurred(QString::fromStdString(message));
  };
  events.status_changed = [this](const LiveCalibrationStatus&) { emit statusChanged(); };
  events.frame_segmented = [this](const LiveSegmentedFrame& frame) {
    segmented_ = frame;
    emit frameSegmented();
  };
  return events;
}

bool LiveCalibrationController::RequestStart(const LiveCalibrationOptions& options) {
  if (!component_->RequestSetOptions(options)) return false;
  if (!component_->RequestStart()) return false;
  segmented_.reset();
  return true;
}

void LiveCalibrationController::AddFrame(const TrackedFrame& frame) {
  component_->RequestAddFrame(frame);  // a refusal is reported by requestRejected
}

bool LiveCalibrationController::RequestStop() { return component_->RequestStop(); }

QStringList LiveCalibrationController::KeepCalibration(const QString& recording,
                                                       QString* error) const {
  const LiveCalibrationStatus& final_status = status();
  if (state() != LiveState::kStopped || !final_status.calibration) return {};
  const std::string base = recording.toStdString();
  const std::string xml = PathBesideSequence(base, ".calibration.xml");
  const std::string json = PathBesideSequence(base, ".live.json");
  const CalibrationReport& report = *final_status.calibration;
  try {
    WriteFilesAtomically(
        {{xml, LiveCalibrationXml(report, options().phantom, xml)}, {json, final_status.ToJson()}});
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return {};
  }
  return {QString::fromStdString(xml), QString::fromStdString(json)};
}

bool LiveCalibrationController::Accepts(LiveInput input) const {
  return component_->machine().Accepts(input);
}

}  // namespace uscal::ui
