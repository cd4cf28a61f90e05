// The calibration session's data sources: simulating or reading a sequence, opening a saved
// session and putting its settings and results back, then entering the phantom's workflow.
#include <memory>
#include <string>
#include <utility>

#include "core/io/sequence_metafile.h"
#include "core/session/calibration_session_component.h"
#include "core/session/session_file.h"
#include "core/util/errors.h"

namespace uscal {

namespace {
using I = SessionInput;
}  // namespace

struct CalibrationSessionComponent::Loaded {
  DataSource source;
  TrackedSequence sequence;
  std::optional<SimulationTruth> truth;
};

bool CalibrationSessionComponent::RequestLoadSimulated(const SimulationOptions& options) {
  const bool done = context_.Request(I::kRequestLoadSimulated, [&] {
    std::string why;
    return options.IsValid(&why) ||
           context_.Fail("the simulation settings are not valid: " + why);
  });
  if (!done) return false;
  DataSource source;
  source.kind = DataSourceKind::kSimulated;
  source.simulation = options;
  pending_restore_.reset();
  StartLoad(source);
  return true;
}

bool CalibrationSessionComponent::RequestLoadSequence(const std::string& path, Phantom phantom) {
  if (!context_.Request(I::kRequestLoadSequence)) return false;
  DataSource source;
  source.kind = DataSourceKind::kSequenceFile;
  source.sequence_path = path;
  pending_restore_.reset();
  load_phantom_ = phantom;
  StartLoad(source);
  return true;
}

bool CalibrationSessionComponent::RequestOpenSession(const std::string& path) {
  SessionDocument restored;
  const bool done = context_.Request(I::kRequestOpenSession, [&] {
    try {
      restored = ReadSessionFile(path);
      return true;
    } catch (const InputError& e) {
      return context_.Fail(std::string("the session could not be opened: ") + e.what());
    }
  });
  if (!done) return false;
  const DataSource source = restored.source;
  load_phantom_ = restored.phantom;
  pending_restore_ = std::move(restored);
  StartLoad(source);
  return true;
}

void CalibrationSessionComponent::StartLoad(const DataSource& source) {
  if (source.kind == DataSourceKind::kSimulated) load_phantom_ = source.simulation.phantom;
  auto loaded = std::make_shared<Loaded>();
  loaded->source = source;
  loaded_ = loaded;
  load_job_.RequestStart(
      [loaded](JobControl* control) {
        if (loaded->source.kind == DataSourceKind::kSimulated) {
          SimulatedScan scan = Simulate(loaded->source.simulation, control);
          if (Cancelled(control)) return JobOutcome::Cancelled();
          loaded->sequence = std::move(scan.sequence);
          loaded->truth = std::move(scan.truth);
        } else {
          ReportProgress(control, "reading " + loaded->source.sequence_path, 0, 0);
          loaded->sequence = ReadSequenceMetafile(loaded->source.sequence_path);
        }
        const std::string name = loaded->source.Description();
        if (!loaded->sequence.has_images()) {
          return JobOutcome::Failed(name +
                                    ": the sequence has no images (a tracker-only file); open "
                                    "a recording with B-scans");
        }
        if (loaded->sequence.frames.empty()) {
          return JobOutcome::Failed(name + ": the sequence has no frames");
        }
        return JobOutcome::Succeeded();
      },
      [this](const JobOutcome& outcome) { FinishLoad(outcome); });
}

void CalibrationSessionComponent::FinishLoad(const JobOutcome& outcome) {
  std::shared_ptr<Loaded> loaded = std::move(loaded_);
  plane_.ClearDetections();
  if (outcome.kind != JobOutcome::Kind::kSucceeded) {
    context_.sequence.reset();
    context_.truth.reset();
    pending_restore_.reset();
    context_.Process(I::kLoadFailed);
    context_.Fail("loading failed: " + outcome.message);
    return;
  }
  context_.sequence = std::make_shared<const TrackedSequence>(std::move(loaded->sequence));
  context_.truth = std::move(loaded->truth);
  ++context_.data_generation;
  points_.ResetForNewData();
  // A new data source starts a new document; the detectors' parameters carry over.
  const SessionDocument& old = context_.document;
  SessionDocument document;
  document.source = loaded->source;
  document.phantom = load_phantom_;
  document.line_detector = old.line_detector;
  document.point_detector = old.point_detector;
  document.calibration.ransac.max_error = DefaultRansacThreshold(MethodOf(load_phantom_));
  document.tip_in_stylus = old.tip_in_stylus;
  // The same phantom is scanned again: its definition carries over to recorded sequences (a
  // simulated scan brings its own).
  if (loaded->source.kind == DataSourceKind::kSequenceFile) {
    document.phantom_definition = old.phantom_definition;
    document.phantom_definition_path = old.phantom_definition_path;
    document.plus_configuration = old.plus_configuration;
  }
  if (pending_restore_) document = std::move(*pending_restore_);
  pending_restore_.reset();
  const TrackedSequence& sequence = *context_.sequence;
  if (!document.roi || !document.roi->ToRegion().FitsInImage(sequence.width, sequence.height)) {
    document.roi = RoiShape::DefaultFor(sequence.width, sequence.height);
  }
  if (document.sample_frame >= frame_count()) document.sample_frame = 0;
  DropWhatDoesNotFit(document);
  // A restored session that had a calibration gets it again by calibrating the same
  // features with the same options (and seed): the same result, with its full report.
  const bool had_result = document.result.has_value();
  context_.document = std::move(document);
  EnterWorkflow();
  context_.Process(I::kLoadSucceeded);
  points_.StartSuggestions();
  points_.StartSegmentation();
  points_.AnnotationsChanged();
  if (state() == SessionState::kFeaturesReady && had_result) calibration_.RequestCalibrate();
}

void CalibrationSessionComponent::DropWhatDoesNotFit(SessionDocument& document) {
  for (const LineRecord& record : document.lines) {
    if (record.frame >= frame_count()) {
      document.lines.clear();
      document.accepted_by_hand.clear();
      context_.Fail("the session's lines refer to frame " + std::to_string(record.frame) +
                    " but the data has " + std::to_string(frame_count()) +
                    " frames; detect the lines again");
      break;
    }
  }
  if (!document.annotations.empty() && document.annotations.rbegin()->first >= frame_count()) {
    context_.Fail("the session's annotations refer to frame " +
                  std::to_string(document.annotations.rbegin()->first) + " but the data has " +
                  std::to_string(frame_count()) + " frames; annotate again");
    document.annotations.clear();
    document.annotation_history.Clear();
  }
}

}  // namespace uscal
