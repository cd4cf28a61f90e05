#pragma once
// The calibration session (issue 7): the component behind uscal-studio's workflow, Qt-free.
// This shell owns the document, the data (simulated, a sequence, or a reopened session),
// the phantom and the autosave; the work of each workflow is in its component, each with its
// own machine (session_machine.h): plane() for plane phantoms (ROI, line detector, lines),
// points() for point targets and wires (annotation, suggestions, running calibration), and
// calibration() for the calibration, its export and import, which both share.
//
//   CalibrationSession: NoData --RequestLoad*--> Loading --LoadSucceeded--> DataLoaded
//   (the phantom's workflow is entered: FramesLoaded, or FeaturesReady with its features)
//
// A request the machines do not accept is rejected, logged and reported to the observers
// with advice in words. Long work runs as a BatchJobComponent through the JobRunner, and its
// outcome comes back as the input that ends the attempt: a failure is a state, never an
// exception escaping to the caller. Every change of the document is autosaved (when a path
// is set) off the owner's thread, atomically, one write at a time with the newest state
// (a crash loses at most the change being written); RequestOpenSession restores a saved
// session to the furthest step it had reached. Driven from one thread; observers run on it.
#include <memory>
#include <optional>
#include <random>
#include <string>

#include "core/session/calibration_step.h"
#include "core/session/plane_workflow_component.h"
#include "core/session/point_target_workflow_component.h"
#include "core/session/roi_shape.h"
#include "core/simulation/simulator.h"

namespace uscal {

class CalibrationSessionComponent {
 public:
  // `runner` must outlive the component. `sample_seed` seeds the choice of preview frames.
  explicit CalibrationSessionComponent(JobRunner* runner, uint64_t sample_seed = 1);
  CalibrationSessionComponent(const CalibrationSessionComponent&) = delete;
  CalibrationSessionComponent& operator=(const CalibrationSessionComponent&) = delete;

  void SetEvents(SessionEvents events) { context_.events = std::move(events); }
  // Autosave target; empty turns autosave off. Saves at once when data is loaded.
  void SetAutosavePath(const std::string& path);
  const std::string& autosave_path() const { return autosave_path_; }
  // A write going on or waiting: the edits since the last complete write are not on disk yet.
  bool autosave_in_progress() const { return autosave_job_.busy(); }

  // --- Requests. Each returns false when rejected (state unchanged, observers told). ---
  // Simulates a scan in the background (the default data source: no files, no hardware).
  bool RequestLoadSimulated(const SimulationOptions& options);
  // Reads a tracked sequence (.igs.mha/.igs.mhd) showing `phantom`, in the background.
  bool RequestLoadSequence(const std::string& path, Phantom phantom);
  // Restores a saved session: its data source is loaded again and every setting, detection,
  // hand toggle and step reached is put back.
  bool RequestOpenSession(const std::string& path);
  // The phantom the frames show; one of the other workflow changes the workflow.
  bool RequestSetPhantom(Phantom phantom);
  // An invalid ROI or one outside the image is refused with an error (nothing changes).
  // By value: observers of the transition may change what a reference would point to.
  bool RequestSetRoi(RoiShape roi);
  bool RequestSetSampleFrame(int frame);
  // Picks a new preview frame at random (seeded, so a session replays the same choices).
  bool RequestRandomSampleFrame();
  // The pointer method's stylus tip (mm, Stylus frame), e.g. from a pivot calibration.
  bool RequestSetStylusTip(const Eigen::Vector3d& tip_in_stylus);
  // The wire phantom's definition (docs/formats.md 2.3, or a PLUS device set's
  // <PhantomDefinition>) for recorded sequences: read from `path`, kept in the session and
  // carried over to the next sequence. A simulated scan keeps its own; a malformed file is
  // refused with the file's message. An N-wire definition starts the automatic segmentation.
  bool RequestSetPhantomDefinition(const std::string& path);
  // Cancels the running detection or calibration.
  bool RequestCancel() { return context_.Request(SessionInput::kRequestCancel); }

  // --- The workflows and the shared calibration step. ---
  PlaneWorkflowComponent& plane() { return plane_; }
  const PlaneWorkflowComponent& plane() const { return plane_; }
  PointTargetWorkflowComponent& points() { return points_; }
  const PointTargetWorkflowComponent& points() const { return points_; }
  CalibrationStep& calibration() { return calibration_; }
  const CalibrationStep& calibration() const { return calibration_; }

  // --- What the UI shows. ---
  SessionState state() const { return context_.state(); }
  bool Accepts(SessionInput input) const { return context_.Accepts(input); }
  // The shell's machine (the workflows' are plane().machine() and points().machine()).
  const ShellMachine& machine() const { return machine_; }
  const SessionDocument& document() const { return context_.document; }
  // Empty before data is loaded.
  std::shared_ptr<const TrackedSequence> sequence() const { return context_.sequence; }
  int frame_count() const { return context_.frame_count(); }
  // The simulator's truth when the data is simulated.
  const std::optional<SimulationTruth>& truth() const { return context_.truth; }
  const std::string& last_error() const { return context_.last_error; }
  // Cross-wire, three-wire, wire, pointer and pivot: clicked, not detected.
  bool annotating() const { return context_.point_targets(); }

 private:
  std::vector<ShellMachine::Transition> Table();
  void Autosave();
  // Loading (calibration_session_loading.cpp).
  void StartLoad(const DataSource& source);
  void FinishLoad(const JobOutcome& outcome);
  // Restored lines or annotations that name frames the data lacks are dropped (an error).
  void DropWhatDoesNotFit(SessionDocument& document);
  // The workflow of the document's phantom is entered with the data.
  void EnterWorkflow();

  SessionContext context_;
  CalibrationStep calibration_;
  PlaneWorkflowComponent plane_;
  PointTargetWorkflowComponent points_;
  ShellMachine machine_;
  BatchJobComponent load_job_;
  CoalescedJob autosave_job_;
  std::string autosave_path_;
  std::mt19937_64 sample_random_;
  // Set by RequestOpenSession: applied once its data source has loaded.
  std::optional<SessionDocument> pending_restore_;
  // The load running and what it produces (filled by the worker, read on the owner's
  // thread after the outcome arrived).
  struct Loaded;
  std::shared_ptr<Loaded> loaded_;
  Phantom load_phantom_ = Phantom::kCambridge;
};

}  // namespace uscal
