#pragma once
// The calibration session's step both workflows share: the calibration of the features
// (lines or clicks, core/calibration/calibration_data.h), its export and import. Its
// inputs are in both workflows' tables (session_machine.h, SharedWorkflowTransitions).
#include <optional>
#include <string>

#include "core/calibration/calibrate.h"
#include "core/io/plus_transform.h"
#include "core/io/slicer_scene.h"
#include "core/session/batch_job_component.h"
#include "core/session/calibration_scene.h"
#include "core/session/session_context.h"

namespace uscal {

// Calibration files the session writes and reads (docs/formats.md 1.2-1.4): IGSTK's
// precomputed_transform XML, PLUS's <Transform From="Image" To="Probe">, ITK's .tfm and .h5
// for 3D Slicer (in a Slicer scene convention, core/io/slicer_scene.h).
// kPlusConfiguration: a copy of the session's PLUS device set with its Image->Probe set (only
// when the phantom's definition came from one).
enum class CalibrationFileFormat { kIgstkXml, kPlusTransform, kItkTfm, kItkH5, kPlusConfiguration };

class CalibrationStep {
 public:
  explicit CalibrationStep(SessionContext* context);
  CalibrationStep(const CalibrationStep&) = delete;
  CalibrationStep& operator=(const CalibrationStep&) = delete;

  // Solver, RANSAC (threshold, trials, seed), iterations. Method, phantom name and image
  // size come from the session. Invalid options are refused with an error.
  bool RequestSetCalibrationOptions(const CalibrationOptions& options);
  // Calibrates from the accepted features in the background.
  bool RequestCalibrate();
  // Writes the calibration (atomically); a failure returns to Calibrated with an error.
  // `scene` matters for the ITK formats only.
  bool RequestExport(const std::string& path, CalibrationFileFormat format,
                     SlicerScene scene = SlicerScene::kPlus);
  // Reads a calibration (IGSTK or PLUS XML, or ITK .tfm/.txt/.h5, told apart by name and
  // content) to view it (3-D view, parameters) against the session's data; it replaces the
  // session's calibration. A bad file is an error (back to FeaturesReady). A PLUS matrix is
  // straightened (the result's straightening_warning says by how much).
  bool RequestImportCalibration(const std::string& path);

  // N-wire recordings: the second recording to validate on (docs/plus-workflow.md); empty
  // removes it. Makes a calibration stale (it is validated when it is computed).
  bool RequestSetValidationRecording(const std::string& path);
  // The N-wire calibration and its validation (set with the report), PLUS's measure.
  const std::optional<NWireWorkflowReport>& n_wire_report() const {
    return context_->n_wire_report;
  }
  // The error written with an export: PLUS's validation mean for an N-wire recording
  // calibrated with a validation recording, else the RMS residual.
  double ExportedErrorMm() const;

  const BatchJobComponent& calibration_job() const { return calibration_job_; }
  void CancelCalibration() { calibration_job_.RequestCancel(); }
  // The calibration's full report (set in Calibrated and Exported when the session computed it).
  const std::optional<CalibrationReport>& report() const { return context_->report; }
  // The 3-D view of the current calibration (empty without one).
  CalibrationScene Scene() const;
  // The options a calibration would run with now: the document's, completed by the session.
  CalibrationOptions EffectiveCalibrationOptions() const;
  // What a calibration needs for the session's phantom; false (and why) when not ready.
  bool CalibrationInput(CalibrationData* data, std::string* why) const;

 private:
  void FinishCalibration(const JobOutcome& outcome, CalibrationReport* report);
  // The session's calibration as PLUS's Image->Probe <Transform>, dated now.
  PlusTransformElement ImageToProbeElement() const;
  // The PLUS fCal chain on the annotated dots (RunNWireWorkflow, as `uscal calibrate
  // --plus-config` runs it), the validation recording segmented in the same job.
  void StartNWireCalibration(const CalibrationData& data, const CalibrationOptions& options);

  SessionContext* context_;
  BatchJobComponent calibration_job_;
};

}  // namespace uscal
