// The calibration session's data sources: simulating or reading a sequence, opening a saved
// session and putting its settings and results back.
#include <memory>
#include <string>
#include <utility>

#include "core/io/sequence_metafile.h"
#include "core/session/calibration_session_component.h"
#include "core/session/calibration_session_internal.h"
#include "core/session/session_file.h"
#include "core/util/errors.h"

namespace uscal {

struct CalibrationSessionComponent::Loaded {
  DataSource source;
  TrackedSequence sequence;
  std::optional<SimulationTruth> truth;
};

// --- Loading ---------------------------------------------------------------------------

bool CalibrationSessionComponent::RequestLoadSimulated(const SimulationOptions& options) {
  std::string why;
  if (machine_.Accepts(I::kRequestLoadSimulated) && !options.IsValid(&why)) {
    return Fail("the simulation settings are not valid: " + why);
  }
  if (!machine_.Process(I::kRequestLoadSimulated)) return false;
  DataSource source;
  source.kind = DataSourceKind::kSimulated;
  source.simulation = options;
  pending_restore_.reset();
  StartLoad(source);
  return true;
}

bool CalibrationSessionComponent::RequestLoadSequence(const std::string& path,
                                                      SimulatedPhantom phantom) {
  if (!machine_.Process(I::kRequestLoadSequence)) return false;
  DataSource source;
  source.kind = DataSourceKind::kSequenceFile;
  source.sequence_path = path;
  pending_restore_.reset();
  load_phantom_ = phantom;
  StartLoad(source);
  return true;
}

bool CalibrationSessionComponent::RequestOpenSession(const std::string& path) {
  if (!machine_.Accepts(I::kRequestOpenSession)) return machine_.Process(I::kRequestOpenSession);
  SessionDocument restored;
  try {
    restored = ReadSessionFile(path);
  } catch (const InputError& e) {
    return Fail(std::string("the session could not be opened: ") + e.what());
  }
  machine_.Process(I::kRequestOpenSession);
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
  if (outcome.kind != JobOutcome::Kind::kSucceeded) {
    sequence_.reset();
    truth_.reset();
    detections_.clear();
    pending_restore_.reset();
    machine_.Process(I::kLoadFailed);
    Fail("loading failed: " + outcome.message);
    return;
  }
  sequence_ = std::make_shared<const TrackedSequence>(std::move(loaded->sequence));
  truth_ = std::move(loaded->truth);
  detections_.clear();
  ++data_generation_;
  last_edited_frame_ = -1;
  running_ = RunningCalibration();
  // A new data source starts a new document; the detector's parameters carry over.
  SessionDocument document;
  document.source = loaded->source;
  document.phantom = load_phantom_;
  document.line_detector = document_.line_detector;
  document.point_detector = document_.point_detector;
  document.calibration.ransac.max_error = DefaultRansacThreshold(MethodFor(load_phantom_));
  document.tip_in_stylus = document_.tip_in_stylus;
  // The same phantom is scanned again: its definition carries over to recorded sequences (a
  // simulated scan brings its own).
  if (loaded->source.kind == DataSourceKind::kSequenceFile) {
    document.phantom_definition = document_.phantom_definition;
    document.phantom_definition_path = document_.phantom_definition_path;
  }
  if (pending_restore_) document = std::move(*pending_restore_);
  pending_restore_.reset();
  if (!document.roi || !document.roi->ToRegion().FitsInImage(sequence_->width, sequence_->height)) {
    document.roi = RoiShape::DefaultFor(sequence_->width, sequence_->height);
  }
  if (document.sample_frame >= frame_count()) document.sample_frame = 0;
  const bool has_lines = RestoredLinesFit(document);
  if (!document.annotations.empty() && document.annotations.rbegin()->first >= frame_count()) {
    Fail("the session's annotations refer to frame " +
         std::to_string(document.annotations.rbegin()->first) + " but the data has " +
         std::to_string(frame_count()) + " frames; annotate again");
    document.annotations.clear();
    document.annotation_history.Clear();
  }
  const bool has_features = has_lines || ProgressOf(document.annotations, frame_count()).points > 0;
  // A restored session that had a calibration gets it again by calibrating the same
  // features with the same options (and seed): the same result, with its full report.
  const bool had_result = document.result.has_value();
  document_ = std::move(document);
  machine_.Process(I::kLoadSucceeded);
  if (has_features) machine_.Process(I::kFeaturesRestored);
  StartSuggestions();
  AnnotationsChanged();
  if (has_features && had_result) RequestCalibrate();
}

bool CalibrationSessionComponent::RestoredLinesFit(SessionDocument& document) {
  if (document.lines.empty()) return false;
  for (const LineRecord& record : document.lines) {
    if (record.frame >= frame_count()) {
      document.lines.clear();
      document.accepted_by_hand.clear();
      Fail("the session's lines refer to frame " + std::to_string(record.frame) +
           " but the data has " + std::to_string(frame_count()) +
           " frames; detect the lines again");
      return false;
    }
  }
  return true;
}

}  // namespace uscal
