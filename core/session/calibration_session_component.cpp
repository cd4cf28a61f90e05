// The calibration session's shell: its machine, the settings of the document that both
// workflows share (phantom, ROI, preview frame, stylus tip, phantom definition) and the
// autosave. Loading is in calibration_session_loading.cpp.
#include "core/session/calibration_session_component.h"

#include <string>
#include <utility>

#include "core/session/n_wire_session.h"
#include "core/session/session_file.h"
#include "core/util/errors.h"

namespace uscal {

namespace {
using D = DataState;
using I = SessionInput;
}  // namespace

std::vector<ShellMachine::Transition> CalibrationSessionComponent::Table() {
  std::vector<ShellMachine::Transition> table;
  for (I load : {I::kRequestLoadSimulated, I::kRequestLoadSequence, I::kRequestOpenSession}) {
    table.push_back({D::kNoData, load, D::kLoading, nullptr});
    table.push_back({D::kDataLoaded, load, D::kLoading, nullptr});
  }
  table.push_back({D::kLoading, I::kLoadSucceeded, D::kDataLoaded, nullptr});
  table.push_back({D::kLoading, I::kLoadFailed, D::kNoData, nullptr});
  // Settings that may come before the data, never while it loads.
  for (I setting : {I::kRequestSetStylusTip, I::kRequestSetPhantomDefinition,
                    I::kRequestSetSuggestionOptions}) {
    table.push_back({D::kNoData, setting, D::kNoData, nullptr});
    table.push_back({D::kDataLoaded, setting, D::kDataLoaded, nullptr});
  }
  return table;
}

CalibrationSessionComponent::CalibrationSessionComponent(JobRunner* runner, uint64_t sample_seed)
    : context_(runner),
      calibration_(&context_),
      plane_(&context_, [this] { calibration_.CancelCalibration(); }),
      points_(&context_, &calibration_),
      machine_("CalibrationSession", D::kNoData,
               {{D::kNoData, "NoData"}, {D::kLoading, "Loading"}, {D::kDataLoaded, "DataLoaded"}},
               SessionInputNames(), Table()),
      load_job_("LoadJob", runner),
      autosave_job_("AutosaveJob", runner, /*cancel_running=*/false),
      sample_random_(sample_seed) {
  context_.SetMachines(&machine_, &plane_.machine(), &points_.machine());
  context_.autosave = [this] { Autosave(); };
  context_.calibration_inputs_changed = [this] { points_.AnnotationsChanged(); };
  load_job_.SetProgressObserver([this](const JobProgress& progress) {
    if (context_.events.progress) context_.events.progress(progress);
  });
}

void CalibrationSessionComponent::SetAutosavePath(const std::string& path) {
  autosave_path_ = path;
  if (context_.sequence) context_.Changed();
}

// Off the owner's thread, at most one write going on and one waiting: the newest document
// is copied when its write starts, so a burst of clicks costs two writes. Each write is
// atomic (a complete file, renamed over the old one), so a crash loses at most the edits
// not yet written.
void CalibrationSessionComponent::Autosave() {
  if (autosave_path_.empty()) return;
  autosave_job_.Request([this] {
    auto document = std::make_shared<const SessionDocument>(context_.document);
    const std::string path = autosave_path_;
    BatchJobComponent::Work work = [document, path](JobControl*) {
      try {
        WriteSessionFile(*document, path);
      } catch (const InputError& e) {
        return JobOutcome::Failed(e.what());
      }
      return JobOutcome::Succeeded();
    };
    BatchJobComponent::Finish finish = [this](const JobOutcome& outcome) {
      if (outcome.kind != JobOutcome::Kind::kFailed) return;
      context_.Fail("the session could not be saved: " + outcome.message +
                    " (choose another session file with Save As)");
    };
    return std::make_pair(std::move(work), std::move(finish));
  });
}

bool CalibrationSessionComponent::RequestSetPhantom(Phantom phantom) {
  SessionDocument& document = context_.document;
  const bool other_workflow = IsPlanePhantom(phantom) != IsPlanePhantom(document.phantom);
  const SessionState from = state();
  if (!other_workflow) {
    if (!context_.Request(I::kRequestSetPhantom)) return false;
    document.phantom = phantom;
  } else {
    // Leaving the active workflow is its transition, entering the other one the other's.
    if (!context_.Accepts(I::kRequestSetPhantom)) return context_.Request(I::kRequestSetPhantom);
    context_.Request(I::kRequestSetPhantomOfOtherWorkflow);
    document.phantom = phantom;
    EnterWorkflow();
    context_.ReportState(from, I::kRequestSetPhantom);
  }
  // The RANSAC threshold follows the residual's dimension (calibration_options.h).
  document.calibration.ransac.max_error = DefaultRansacThreshold(MethodOf(phantom));
  if (points_.suggested_frame_count() == 0) points_.StartSuggestions();
  points_.StartSegmentation();
  points_.AnnotationsChanged();
  return true;
}

void CalibrationSessionComponent::EnterWorkflow() {
  const bool has_features = annotating() ? points_.HasFeatures() : plane_.HasFeatures();
  context_.Process(has_features ? I::kFeaturesLoaded : I::kDataLoaded);
}

bool CalibrationSessionComponent::RequestSetRoi(RoiShape roi) {
  const bool done = context_.Request(I::kRequestSetRoi, [&] {
    std::string why;
    if (!roi.IsValid(&why)) return context_.Fail(why);
    const TrackedSequence& sequence = *context_.sequence;
    if (!roi.ToRegion().FitsInImage(sequence.width, sequence.height)) {
      return context_.Fail("the ROI must lie inside the " + std::to_string(sequence.width) +
                           " x " + std::to_string(sequence.height) + " image");
    }
    return true;
  });
  if (!done) return false;
  context_.document.roi = std::move(roi);
  points_.StartSuggestions();  // the suggestions are searched inside the ROI
  context_.Changed();
  return true;
}

bool CalibrationSessionComponent::RequestSetSampleFrame(int frame) {
  const bool done = context_.Request(I::kRequestSetSampleFrame, [&] {
    return (frame >= 0 && frame < frame_count()) ||
           context_.Fail("there is no frame " + std::to_string(frame) + " (the data has " +
                         std::to_string(frame_count()) + " frames)");
  });
  if (!done) return false;
  context_.document.sample_frame = frame;
  context_.Changed();
  return true;
}

bool CalibrationSessionComponent::RequestRandomSampleFrame() {
  if (!Accepts(I::kRequestSetSampleFrame)) return context_.Request(I::kRequestSetSampleFrame);
  std::uniform_int_distribution<int> pick(0, frame_count() - 1);
  return RequestSetSampleFrame(pick(sample_random_));
}

bool CalibrationSessionComponent::RequestSetStylusTip(const Eigen::Vector3d& tip_in_stylus) {
  const bool done = context_.Request(I::kRequestSetStylusTip, [&] {
    return tip_in_stylus.allFinite() ||
           context_.Fail("the stylus tip must be three finite numbers (mm)");
  });
  if (!done) return false;
  context_.document.tip_in_stylus = tip_in_stylus;
  points_.AnnotationsChanged();
  return true;
}

bool CalibrationSessionComponent::RequestSetPhantomDefinition(const std::string& path) {
  SessionPhantomDefinition definition;
  const bool done = context_.Request(I::kRequestSetPhantomDefinition, [&] {
    try {
      definition = ReadSessionPhantomDefinition(path);
      return true;
    } catch (const InputError& e) {
      return context_.Fail(e.what());
    }
  });
  if (!done) return false;
  context_.document.phantom_definition = std::move(definition.definition);
  context_.document.phantom_definition_path = path;
  context_.document.plus_configuration = std::move(definition.plus_configuration);
  points_.StartSuggestions();  // none for a recording segmented automatically
  points_.StartSegmentation();
  points_.AnnotationsChanged();  // the wire names, and the running calibration's phantom
  return true;
}

}  // namespace uscal
