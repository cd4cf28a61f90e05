#pragma once
// Front doors of the calibration engine: one function per method, each taking the
// observations and the options and returning one CalibrationReport (architecture.md).
//
// Every method runs the same pipeline: a closed form (Yaniv 2011's analytic solutions), inside
// RANSAC when asked, gives the start and the consensus set; Levenberg-Marquardt refines it
// (or Detmer's constrained least squares, or nothing for --solver closed-form); at the
// solution the Jacobian's SVD gives Table 7's condition numbers, decides identifiability and,
// with the residual variance, the covariance and the corner's predicted precision.
//
// Throws InputError for bad input (a pose that is not rigid, a label naming no wire, a
// missing TipInTracker) and UnidentifiableError when the data cannot determine the answer
// (too few observations, degenerate probe motion: the message names the parameters and the
// motion to add).
#include "core/calibration/calibration_options.h"
#include "core/calibration/calibration_report.h"
#include "core/calibration/observations.h"
#include "core/data/phantom_definition.h"
#include "core/data/tracked_point.h"
#include "core/util/job_control.h"

namespace uscal {

// Cross-wire or any point target; stationary, or with PhantomToTracker on every row.
CalibrationReport CalibratePointTarget(const TrackedPoints& points, const CalibrationOptions& options,
                                       const JobControl* control = nullptr);
// Every row must carry TipInTracker.
CalibrationReport CalibratePointer(const TrackedPoints& points, const CalibrationOptions& options,
                                   const JobControl* control = nullptr);
// Labels name wires of `phantom`. With PhantomToTracker on every row the phantom's pose is
// given (8 unknowns); without, it is estimated (Prager's 14).
CalibrationReport CalibrateWirePhantom(const TrackedPoints& points, const PhantomDefinition& phantom,
                                       const CalibrationOptions& options,
                                       const JobControl* control = nullptr);
// Single wall or Cambridge phantom.
CalibrationReport CalibratePlane(const PlaneObservations& observations,
                                 const CalibrationOptions& options,
                                 const JobControl* control = nullptr);

// Everything a run may need, for callers that choose the method at run time (the CLI's
// --phantom, the GUI): dispatches on options.method.
struct CalibrationData {
  TrackedPoints points;       // point target, pointer, wire phantom
  PlaneObservations planes;   // plane
  PhantomDefinition phantom;  // wire phantom
};

CalibrationReport Calibrate(const CalibrationData& data, const CalibrationOptions& options,
                            const JobControl* control = nullptr);

}  // namespace uscal
