#pragma once
// PLUS fCal's spatial calibration as one step (docs/plus-workflow.md): the labelled dots of
// a calibration recording calibrate; the method is the user's, or chosen by cross-validation
// within that recording (n_wire_model_selection.h); the dots of a second recording, never
// seen by the calibration nor by the choice, validate with PLUS's measure.
#include <optional>
#include <string>

#include "core/calibration/n_wire_calibration.h"
#include "core/evaluation/n_wire_model_selection.h"
#include "core/evaluation/n_wire_validation.h"

namespace uscal {

struct NWireWorkflowOptions {
  // The method when the user fixed it; nullopt: the best of DefaultNWireCandidates(base).
  std::optional<NWireCalibrationOptions> method;
  NWireCalibrationOptions base;
  NWireSelectionOptions selection;
  bool IsValid(std::string* why) const;
};

struct NWireWorkflowReport {
  std::optional<NWireSelection> selection;
  NWireCalibrationOptions method;
  NWireCalibrationResult calibration;
  NWireValidationReport on_calibration;             // PLUS's measure on the calibration dots
  std::optional<NWireValidationReport> validation;  // on the validation recording

  // The figure PLUS stores as the Image->Probe transform's Error: the validation mean, or
  // the calibration recording's when there is no validation recording.
  double error_mm() const { return validation ? validation->mean_mm() : on_calibration.mean_mm(); }
  std::string FullReport() const;
};

NWireWorkflowReport RunNWireWorkflow(const TrackedPoints& calibration_dots,
                                     const TrackedPoints* validation_dots,
                                     const PhantomDefinition& phantom,
                                     const NWireWorkflowOptions& options,
                                     const JobControl* control = nullptr);

}  // namespace uscal
