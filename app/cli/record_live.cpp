#include "app/cli/record_live.h"

#include <cstdio>
#include <utility>
#include <vector>

#include "app/cli/exit_codes.h"
#include "app/cli/progress_line.h"
#include "core/io/igstk_xml.h"
#include "core/simulation/simulator.h"
#include "core/simulation/truth_json.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace uscal::cli {

LiveRecording::LiveRecording(const LiveRecordArguments& args, const std::string& recording_path,
                             std::function<void()> stop)
    : args_(args), recording_path_(recording_path), stop_(std::move(stop)), runner_(2) {
  const std::optional<Phantom> phantom = ParsePhantom(args.phantom);
  if (!phantom) {
    throw InputError("--live-calibrate: '" + args.phantom +
                     "' is not one of single-wall, cambridge");
  }
  LiveCalibrationOptions options;
  options.phantom = *phantom;
  options.needs = CoverageNeedsFor(*phantom);
  options.target_mm = args.target_mm;
  options.max_condition = args.max_condition;
  options.solve_every_frames = args.solve_every;
  options.solve_every_s = args.solve_every_s;
  options.detector.roi = ParseRoi(args.roi);
  options.observations_path = PathBesideSequence(recording_path, ".lines.csv");
  options.calibration.source = options.observations_path;
  options.calibration.near_edge_echo = args.near_edge_echo;
  options.calibration.near_edge_half_width_mm = args.near_edge_half_width_mm;
  std::string why;
  if (!options.IsValid(&why)) throw InputError("--live-calibrate: " + why);
  LiveCalibrationEvents events;
  events.status_changed = [this](const LiveCalibrationStatus& status) {
    PrintLineAboveProgress("live: " + status.BriefReport());
    if (status.good_enough && args_.stop_when_good && !stop_sent_) {
      stop_sent_ = true;
      PrintLineAboveProgress("live: good enough; stopping (--stop-when-good)");
      stop_();
    }
  };
  // Before the start a refusal is the command's one error line; after it, a status line.
  events.error = [this](const std::string& message) {
    if (!started_) {
      start_error_ = message;
      return;
    }
    PrintLineAboveProgress("live: " + message);
  };
  events.request_rejected = [](const LiveRejection& rejection) {
    PrintLineAboveProgress("live: " + rejection.message);
  };
  component_ = std::make_unique<LiveCalibrationComponent>(&runner_, std::move(events));
  if (!component_->RequestSetOptions(options) || !component_->RequestStart()) {
    throw InputError(start_error_.empty() ? "--live-calibrate: the live calibration could not start"
                                          : start_error_);
  }
  started_ = true;
}

void LiveRecording::Attach(AcquisitionObserver* observer) {
  observer->on_recorded = [this](const TrackedFrame& frame, long long) {
    runner_.PostToOwner([this, frame] { component_->RequestAddFrame(frame); });
  };
}

void LiveRecording::Pump() { runner_.RunPosted(0); }

int LiveRecording::Finish(const DeviceSetOptions& source) {
  // Every recorded frame was posted before the recording ended: run them, then the last solve.
  while (runner_.RunPosted(0) > 0) {
  }
  component_->RequestStop();
  while (component_->state() != LiveState::kStopped) runner_.RunPosted(0.1);
  const LiveCalibrationStatus& status = component_->status();
  std::printf("%s", status.FullReport().c_str());
  std::printf("observations: %s (%lld frames)\n",
              component_->options().observations_path.c_str(), status.frames_segmented);

  std::vector<std::pair<std::string, std::string>> outputs;
  if (!args_.report.empty()) outputs.emplace_back(args_.report, status.ToJson());
  if (!source.simulated.empty()) {
    // The truth of the scan the device played: the simulator is deterministic for its
    // options, and the truth does not depend on the pixels.
    SimulationOptions simulation = SimulationFor(source);
    simulation.render_images = false;
    outputs.emplace_back(TruthPathForSequence(recording_path_),
                         SimulationTruthJson(Simulate(simulation).truth));
  }
  const bool calibrated = status.calibration.has_value();
  if (!args_.calibration_out.empty() && calibrated) {
    const CalibrationReport& report = *status.calibration;
    outputs.emplace_back(args_.calibration_out,
                         CalibrationXmlText(report.probe_from_image, report.rms_mm,
                                            "US calibration - " + args_.phantom +
                                                " phantom (uscal, live)",
                                            args_.calibration_out));
  }
  WriteFilesAtomically(outputs);
  for (const auto& [path, text] : outputs) std::printf("wrote %s\n", path.c_str());
  if (!args_.calibration_out.empty() && !calibrated) {
    std::fprintf(stderr, "uscal record: %s not written: the frames determine no calibration (%s)\n",
                 args_.calibration_out.c_str(), status.advice.c_str());
    return kExitUnidentifiable;
  }
  return kExitOk;
}

}  // namespace uscal::cli
