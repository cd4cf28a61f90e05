#include "ui/live_calibration_controller.h"

#include <exception>

#include "core/io/igstk_xml.h"
#include "core/simulation/truth_json.h"
#include "core/util/atomic_file.h"

namespace uscal::ui {

namespace {

// Frames kept for the overlay: a few seconds at 30 frames/s, more than the segmenter lags.
constexpr size_t kRecentFrames = 120;

}  // namespace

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
  events.frame_segmented = [this](const LiveSegmentedFrame& frame) { OnFrameSegmented(frame); };
  return events;
}

bool LiveCalibrationController::RequestStart(const LiveCalibrationOptions& options) {
  if (!component_->RequestSetOptions(options)) return false;
  if (!component_->RequestStart()) return false;
  frames_added_ = 0;
  recent_.clear();
  segmented_image_.reset();
  segmented_.reset();
  return true;
}

void LiveCalibrationController::AddFrame(const TrackedFrame& frame) {
  if (!component_->RequestAddFrame(frame)) return;  // refused and reported
  recent_.emplace_back(frames_added_++, frame);
  while (recent_.size() > kRecentFrames) recent_.pop_front();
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
        {{xml, CalibrationXmlText(report.probe_from_image, report.rms_mm,
                                  std::string("US calibration - ") +
                                      PhantomName(options().phantom) + " phantom (uscal, live)",
                                  xml)},
         {json, final_status.ToJson()}});
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return {};
  }
  return {QString::fromStdString(xml), QString::fromStdString(json)};
}

bool LiveCalibrationController::Accepts(LiveInput input) const {
  return component_->machine().Accepts(input);
}

void LiveCalibrationController::OnFrameSegmented(const LiveSegmentedFrame& frame) {
  while (!recent_.empty() && recent_.front().first < frame.index) recent_.pop_front();
  if (!recent_.empty() && recent_.front().first == frame.index) {
    segmented_image_ = recent_.front().second;
  } else {
    segmented_image_.reset();
  }
  segmented_ = frame;
  emit frameSegmented();
}

}  // namespace uscal::ui
