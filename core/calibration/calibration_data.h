#pragma once
// The one place a phantom's features become a calibration's data, for the CLI (points or
// lines files) and the studio's session (its clicks or detected lines): plane phantoms from
// lines (or line ends written as points), every other phantom from its points, a wire
// phantom with its wires.
#include <optional>
#include <string>

#include "core/calibration/calibrate.h"
#include "core/data/line_record.h"
#include "core/data/phantom.h"
#include "core/data/tracked_frame.h"

namespace uscal {

struct CalibrationFeatures {
  Phantom phantom = Phantom::kCambridge;
  // Clicked points (or, for a plane phantom, line ends written as points).
  const TrackedPoints* points = nullptr;
  // A plane phantom's detected lines with the sequence they were found in.
  const TrackedSequence* sequence = nullptr;
  const LineRecords* lines = nullptr;
  // A wire phantom's definition from a file; without one, DefaultDefinition(phantom).
  std::optional<PhantomDefinition> definition;
  std::string source = "calibration data";  // names the input in messages
};

// Throws InputError naming `source` for bad features, and when a wire phantom has no wires
// (callers that can say where to give them check DefinitionFor first).
CalibrationData AssembleCalibrationData(const CalibrationFeatures& features);

}  // namespace uscal
