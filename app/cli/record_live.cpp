#include "app/cli/record_live.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "app/cli/exit_codes.h"
#include "app/cli/phantom_definition_flag.h"
#include "app/cli/progress_line.h"
#include "core/io/igstk_xml.h"
#include "core/io/phantom_json.h"
#include "core/simulation/simulator.h"
#include "core/simulation/truth_json.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace uscal::cli {
namespace {

// What the simulated operator heard and when it replied, in scan seconds and frames.
void PrintOperatorLog(const SimulationOptions& simulation) {
  const auto at = [&simulation](double time_s) {
    char text[64];
    std::snprintf(text, sizeof(text), "%.2f s (frame %lld)", time_s,
                  static_cast<long long>(std::ceil(time_s * simulation.frame_rate_hz)));
    return std::string(text);
  };
  for (const HeardAdvice& advice : simulation.operator_advice) {
    std::string named;
    for (const ProbeMotion motion : advice.motions) {
      named += (named.empty() ? "" : ", ") + std::string(ProbeMotionName(motion));
    }
    std::printf("operator: at %s heard advice naming %s\n", at(advice.time_s).c_str(),
                named.empty() ? "no motion" : named.c_str());
  }
  const std::optional<AdviceFollowingOperator> person =
      OperatorFor(simulation.protocol, simulation.seed, simulation.operator_advice);
  for (const OperatorReaction& r : person->reactions()) {
    std::printf("operator: %s advised at %s; started at %s, full range from %s\n",
                ProbeMotionName(r.motion), at(r.advised_s).c_str(), at(r.start_s).c_str(),
                at(r.full_s).c_str());
  }
}

}  // namespace

namespace {

// The definition file --phantom-def or --config names; "" when neither is given.
std::string DefinitionPath(const LiveRecordArguments& args) {
  if (!args.phantom_def.empty() && !args.config.empty()) {
    throw InputError("--live-calibrate: give --phantom-def DEF or --config CFG.xml, not both");
  }
  return args.config.empty() ? PhantomDefinitionFile(args.phantom_def) : args.config;
}

// A wire phantom's setup for the live segmentation: the definition's N patterns and PLUS's
// parameters; the spacing from --spacing, else a PLUS configuration's, else the simulated
// probe's.
WirePhantomSetup WireSetup(const LiveRecordArguments& args, const DeviceSetOptions& source) {
  const std::string path = DefinitionPath(args);
  if (path.empty()) {
    throw InputError("--live-calibrate " + args.phantom +
                     ": give the phantom's definition with N patterns, --phantom-def DEF or "
                     "--config CFG.xml (as uscal segment-wires takes them)");
  }
  WirePhantomSetup setup = LoadWirePhantomSetup(path);
  if (args.spacing < 0 || !std::isfinite(args.spacing)) {
    throw InputError("--spacing: must be a positive number");
  }
  if (args.spacing > 0) {
    setup.parameters.approximate_spacing_mm_per_pixel = args.spacing;
  } else if (!source.simulated.empty() && !setup.from_plus_configuration) {
    const SimulationOptions simulation = SimulationFor(source);
    setup.parameters.approximate_spacing_mm_per_pixel = simulation.depth_mm / simulation.height;
  }
  return setup;
}

}  // namespace

void UseLiveDefinitionInSimulation(const LiveRecordArguments& args, DeviceSetOptions* source) {
  const std::optional<Phantom> simulated = ParsePhantom(source->simulated);
  if (!simulated || MethodOf(*simulated) != CalibrationMethod::kWirePhantom) return;
  const std::string path = DefinitionPath(args);
  if (path.empty()) return;
  source->simulation.phantom_definition =
      args.config.empty() ? ReadPhantomDefinition(path) : LoadWirePhantomSetup(path).phantom;
}

LiveRecording::LiveRecording(const LiveRecordArguments& args, const std::string& recording_path,
                             const DeviceSetOptions& source, std::function<void()> stop,
                             std::shared_ptr<SimulatedOperatorLink> person)
    : args_(args),
      recording_path_(recording_path),
      stop_(std::move(stop)),
      person_(std::move(person)),
      runner_(2) {
  const std::optional<Phantom> phantom = ParsePhantom(args.phantom);
  if (!phantom || !LiveFeaturesOf(*phantom)) {
    throw InputError("--live-calibrate: '" + args.phantom +
                     "' is not one of single-wall, cambridge, wire, three-wire, cross-wire");
  }
  LiveCalibrationOptions options = LiveCalibrationOptions::For(*phantom);
  options.target_mm = args.target_mm;
  options.max_condition = args.max_condition;
  options.solve_every_frames = args.solve_every;
  options.solve_every_s = args.solve_every_s;
  options.detector.roi = ParseRoi(args.roi);
  if (options.features() == LiveFeatures::kWireDots) {
    options.wire_setup = WireSetup(args, source);
  } else if (!args.config.empty() || args.spacing != 0) {
    throw InputError("--config and --spacing go with --live-calibrate wire or three-wire");
  }
  if (args.confirm_all && options.features() != LiveFeatures::kSuggestions) {
    throw InputError("--confirm-all goes with --live-calibrate cross-wire");
  }
  const bool lines = options.features() == LiveFeatures::kLines;
  options.observations_path =
      PathBesideSequence(recording_path, lines ? ".lines.csv" : ".points.csv");
  options.calibration.source = options.observations_path;
  options.calibration.near_edge_echo = args.near_edge_echo;
  options.calibration.near_edge_half_width_mm = args.near_edge_half_width_mm;
  std::string why;
  if (!options.IsValid(&why)) throw InputError("--live-calibrate: " + why);
  LiveCalibrationEvents events;
  events.status_changed = [this](const LiveCalibrationStatus& status) {
    PrintLineAboveProgress("live: " + status.BriefReport());
    if (person_) person_->Advise(MotionsNamedBy(status.advice));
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
  events.frame_segmented = [this](const LiveSegmentedFrame& frame) {
    if (frame.suggestions.empty()) return;
    ++suggested_frames_;
    if (args_.confirm_all) component_->RequestConfirmSuggestion(frame.index);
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
  if (WantsConfirmations()) observer->on_trigger = [this](const TriggerEvent&) { Confirm(); };
}

bool LiveRecording::WantsConfirmations() const {
  return component_->options().features() == LiveFeatures::kSuggestions && !args_.confirm_all;
}

void LiveRecording::Confirm() {
  runner_.PostToOwner([this] {
    if (component_->RequestConfirmSuggestion()) {
      PrintLineAboveProgress("live: confirmed (" +
                             std::to_string(component_->status().frames_with_features) +
                             " points)");
    }
  });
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
  if (component_->options().features() == LiveFeatures::kLines) {
    std::printf("observations: %s (%lld frames)\n",
                component_->options().observations_path.c_str(), status.frames_segmented);
  } else {
    const bool suggestions = component_->options().features() == LiveFeatures::kSuggestions;
    std::printf("observations: %s (%zu points; frames with %s %lld%s)\n",
                component_->options().observations_path.c_str(), component_->points().size(),
                status.features_word.c_str(), status.frames_with_features,
                suggestions ? (", with a suggestion " + std::to_string(suggested_frames_)).c_str()
                            : "");
  }

  std::optional<SimulationOptions> simulation;
  if (!source.simulated.empty()) {
    // The scan the device played: the simulator is deterministic for its options and, for
    // an operator who follows advice, the advice it heard; the truth needs no pixels.
    simulation = SimulationFor(source);
    simulation->render_images = false;
    if (person_) simulation->operator_advice = person_->Heard();
  }
  std::vector<std::pair<std::string, std::string>> outputs;
  if (!args_.report.empty()) {
    nlohmann::json report = nlohmann::json::parse(status.ToJson());
    if (simulation && FollowsAdvice(simulation->protocol)) {
      report["operator"] = nlohmann::json::parse(OperatorLogJson(*simulation));
    }
    outputs.emplace_back(args_.report, report.dump(1) + "\n");
  }
  if (simulation) {
    if (FollowsAdvice(simulation->protocol)) PrintOperatorLog(*simulation);
    outputs.emplace_back(TruthPathForSequence(recording_path_),
                         SimulationTruthJson(Simulate(*simulation).truth));
  }
  const bool calibrated = status.calibration.has_value();
  if (!args_.calibration_out.empty() && calibrated) {
    const CalibrationReport& report = *status.calibration;
    outputs.emplace_back(args_.calibration_out,
                         LiveCalibrationXml(report, component_->options().phantom,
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
