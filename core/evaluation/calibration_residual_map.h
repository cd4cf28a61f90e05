#pragma once
// Where in the B-scan a calibration fits its own data worse: each observation's image point
// measured against the phantom geometry the calibration estimated (the point target's
// position, the plane, the wires in their estimated pose, the pointer's tip). The report's
// image-plane error map. The data are the calibration's own, so this is a residual, not an
// independent validation.
#include "core/calibration/calibrate.h"
#include "core/calibration/calibration_report.h"
#include "core/evaluation/validation.h"

namespace uscal {

// The geometry the calibration estimated, in its reference frame (Tracker, or the phantom's
// sensor), as a validation target. For a wire phantom, `phantom` holds the wires.
ValidationTarget TargetFromCalibration(const CalibrationReport& report,
                                       const PhantomDefinition& phantom);

// Plane observations as image points (each point of each line, with the frame's pose).
TrackedPoints PointsFromPlaneObservations(const PlaneObservations& observations);

// The observations the report was computed from (data.points, or data.planes for a plane
// method) against TargetFromCalibration().
ValidationReport ResidualsInImage(const CalibrationReport& report, const CalibrationData& data);

}  // namespace uscal
