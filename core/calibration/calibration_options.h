#pragma once
// What a calibration run is asked to do (architecture.md, "Options and reports"). The CLI
// fills it from flags, the GUI binds its widgets to it; IsValid() is checked before work.
#include <optional>
#include <string>

#include "core/calibration/calibration_model.h"
#include "core/data/phantom.h"
#include "core/robust/ransac.h"

namespace uscal {

// The equation families, CalibrationMethod, are core/data/phantom.h's: a phantom names its own.
enum class CalibrationSolver { kLevenbergMarquardt, kClosedForm, kDetmer };

const char* MethodName(CalibrationMethod method);  // "point-target", "pointer", "wire", "plane"
const char* SolverName(CalibrationSolver solver);  // "lm", "closed-form", "detmer"
std::optional<CalibrationSolver> ParseSolver(const std::string& text);

// RANSAC defaults for calibration: the inlier threshold is in mm of residual. 4 mm is about
// five times the residual of tracked, hand-clicked points (Prager 1998, Table 3: RMS 0.34 to
// 1.04 mm) and below the gross errors RANSAC is meant to reject (a wrong click, a tracker
// glitch: 10 mm and more).
RansacOptions DefaultCalibrationRansacOptions();
// The inlier threshold for a method: 4 mm for the 3-D distances of point targets and
// pointers, 3 mm for the 2-D distance from a wire, 2 mm for the 1-D distance from a plane
// (the same tracker noise gives a residual about sqrt(rows) times larger in more rows).
double DefaultRansacThreshold(CalibrationMethod method);

struct CalibrationOptions {
  // Used by Calibrate(); the per-method front doors set it themselves.
  CalibrationMethod method = CalibrationMethod::kPointTarget;
  // The phantom's name as the user gave it ("cambridge", "cross-wire", ...), for the report;
  // empty: the method's name.
  std::string phantom_name;
  // Where the data came from ("points.csv"), for error messages.
  std::string source = "calibration data";
  CalibrationSolver solver = CalibrationSolver::kLevenbergMarquardt;
  bool use_ransac = false;
  // max_error: the inlier threshold in mm; see DefaultRansacThreshold() for each method's.
  RansacOptions ransac = DefaultCalibrationRansacOptions();
  // Image size in pixels, for the corner (u_max, v_max) = (width - 1, height - 1) whose
  // predicted precision is reported (Prager 1998, Table 4). 0: the largest u, v observed.
  int image_width = 0;
  int image_height = 0;
  // Levenberg-Marquardt iterations at most (Prager 1998: "converged ... in around 15").
  int max_iterations = 100;
  // Detmer's alternation (eq. 20 then P-bar) at most.
  int detmer_max_iterations = 2000;
  // Above this scaled condition number (eq. 15, Table 7) the data cannot determine the
  // answer: UnidentifiableError, exit code 3. Prager's well-posed problems stay below 100
  // and his single wall, "slightly ill-conditioned", a few hundred (so do our simulated
  // ones); a motion that misses a degree of freedom leaves only tracker noise to determine
  // it: 1.4e3 at the simulator's 0.15 degrees RMS and more for a quieter tracker.
  double max_scaled_condition = 1e3;
  // Above this (Schroeer's rule of thumb quoted in Prager 1998) a warning is given.
  double warn_scaled_condition = 100;
  // A solution to start from besides the closed form (a live calibration's previous one):
  // Levenberg-Marquardt starts from whichever of the two fits the data better.
  std::optional<CalibrationState> warm_start;
  // True: data that cannot determine the calibration give a report whose `unidentifiable`
  // says why, instead of UnidentifiableError (a live calibration shows its coverage and
  // advice while the scan goes on). Too few observations still throw.
  bool report_unidentifiable = false;
  // Plane phantoms: the detected line of an oblique wall lies toward the probe by the beam's
  // effective elevational half-width h times |n . e_elev| (Prager 1998, Fig. 5: the beam's
  // edge nearest the wall echoes first); true estimates h with the calibration
  // (calibration_model.h). Off by default: a thin target such as the Cambridge phantom's
  // bar echoes from the beam's centre only, and there h would only cost precision.
  bool near_edge_echo = false;
  // Given: h is known (the probe's effective elevational half-width, mm) and not estimated;
  // implies the near-edge echo.
  std::optional<double> near_edge_half_width_mm;
  // The covariance (identifiability.h, ComputeUncertainty): true, clustered by frame (a
  // frame's tracker error moves all of its points together); false, the textbook one that
  // treats every row as independent (kept to compare against).
  bool frame_clustered_covariance = true;

  bool IsValid(std::string* why) const;
};

}  // namespace uscal
