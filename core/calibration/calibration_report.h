#pragma once
// The one result of a calibration run (architecture.md, "Options and reports"): the model,
// figures of merit, warnings, and the text the CLI prints and the GUI shows.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/calibration/calibration_model.h"
#include "core/calibration/calibration_options.h"
#include "core/calibration/identifiability.h"
#include "core/geometry/probe_from_image.h"

namespace uscal {

struct ObservationResidual {
  int frame = -1;           // the observation's frame (or its row when the frame is unknown)
  double residual_mm = 0;   // distance from where it belongs (largest of a frame's points)
  bool inlier = true;
};

struct CalibrationReport {
  std::string method;  // the phantom's name, or MethodName()
  CalibrationMethod equations = CalibrationMethod::kPointTarget;
  CalibrationSolver solver = CalibrationSolver::kLevenbergMarquardt;

  ProbeFromImage probe_from_image;
  CalibrationParameters canonical;       // Prager 1998's canonical form; angles in radians
  CalibrationParameters parameter_std;   // standard deviations, same units

  // The phantom's pose in the reference frame (Tracker, or the phantom's sensor), and which
  // of its parameters the equations determine (Table 1); the rest are arbitrary.
  bool has_phantom_pose = false;
  bool reference_is_phantom_sensor = false;
  Eigen::Matrix4d phantom_from_reference = Eigen::Matrix4d::Identity();
  std::vector<std::string> identifiable_phantom_parameters;
  double phantom_parameter_std[6] = {0, 0, 0, 0, 0, 0};  // x, y, z mm; alpha, beta, gamma rad

  double rms_mm = 0;    // RMS of the equations' residuals at the solution (Prager 1998, Table 3)
  int num_equations = 0;  // residual rows
  std::vector<ObservationResidual> residuals;  // one per observation, outliers included
  std::vector<char> inlier_mask;               // one per observation
  int iterations = 0;  // Levenberg-Marquardt from the closed-form start
  // With RANSAC: LM runs again after each reclassification of the observations at the
  // refined solution; their iterations, and how many there were.
  int reclassification_rounds = 0;
  int reclassification_iterations = 0;
  bool converged = true;
  bool cancelled = false;
  ConditionNumbers condition_numbers;
  // How much the probe turned and where the features fell (identifiability.h).
  MotionCoverage coverage;
  // With CalibrationOptions::report_unidentifiable: the line UnidentifiableError would carry
  // when the data cannot determine the calibration (the figures above are then of an
  // undetermined solution); empty when determined.
  std::string unidentifiable;
  int frames_used = 0;
  int frames_rejected = 0;
  // With CalibrationOptions::near_edge_echo (plane): the wall's echo offset toward the probe
  // per unit |n . e_elev|, the beam's effective elevational half-width (Prager 1998, Fig. 5).
  bool near_edge_echo = false;
  double echo_half_width_mm = 0;
  double echo_half_width_std_mm = 0;
  Eigen::Vector2d corner = Eigen::Vector2d::Zero();  // (u_max, v_max)
  double corner_precision_mm = 0;  // predicted RMS error of the corner in the Probe frame
  std::vector<std::string> warnings;

  int num_inliers() const;
  std::string BriefReport() const;
  std::string FullReport() const;
  std::string ToJson() const;  // docs/formats.md 2.5, plus a few extra keys
};

}  // namespace uscal
