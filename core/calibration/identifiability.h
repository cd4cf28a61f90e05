#pragma once
// Rank, condition numbers and uncertainty at the solution (Prager 1998, Appendix, "Numerical
// issues", eq. 13 and Table 7), and the advice given when the probe motion did not exercise
// every degree of freedom (Prager 1998, Fig. 4 and 6).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/calibration/calibration_model.h"

namespace uscal {

// Table 7: kappa of the Jacobian with every parameter of the equations (14, or 8 without a
// phantom pose), with the identifiable ones only, and with those column scaled (eq. 15).
struct ConditionNumbers {
  double all = 0;
  double identifiable = 0;
  double scaled = 0;
};

// The functions below see the Jacobian only through J^T J (singular values, right singular
// vectors, column norms), so they take either the m x 14 J or R of its thin QR J = Q R
// (14 x 14): one QR then makes each of their SVDs one of R, not of the tall J.
JacobianMatrix TriangularFactor(const JacobianMatrix& jacobian);

ConditionNumbers ComputeConditionNumbers(const CalibrationModel& model,
                                         const JacobianMatrix& jacobian);

// Parameters that take part in the near-null directions of the scaled identifiable Jacobian:
// right singular vectors (eq. 13) whose singular value is below sigma_max / max_condition,
// and in each the parameters with a component of at least 0.3.
std::vector<int> UnidentifiableParameters(const CalibrationModel& model,
                                          const JacobianMatrix& jacobian, double max_condition);

// The range, peak to peak, that the probe must turn about at least two of the three image
// axes (the third may stay still): `uscal bench motion-range`, the simulator sweep in
// docs/calibration.md. With two axes narrowed to a range measured at about 20 degrees the
// cross-wire and Cambridge calibrations fall below the warning condition number (median 30
// to 50) with the far corner within 1 mm of the truth; at about 12 degrees 10 to 65 percent
// of them are still above it. One axis at zero costs nothing while the other two turn.
inline constexpr double kNeededRotationDeg = 20;

// How much the probe turned about each image axis and where the features fell in the image.
struct MotionCoverage {
  double rotation_about_lateral_deg = 0;    // image x: along the transducer array
  double rotation_about_beam_deg = 0;       // image y: the beam's direction (twist)
  double rotation_about_elevation_deg = 0;  // image z: out of the B-scan (rocking in plane)
  double lateral_fraction = 0;  // range of u / image width (0 when the width is unknown)
  double depth_fraction = 0;    // range of v / image height
  // False when the calibration's own rotation is undetermined: the image axes above are then
  // only a guess, and the advice speaks of the number of axes the probe turned about.
  bool axes_known = true;
  int axes_turned = 3;  // principal rotation axes with the range needed (20 degrees) or more
  double largest_rotation_deg = 0;
};

// Over the equations' groups (each wire of a wire phantom is scanned on its own), the
// smallest range per axis. `axes_known`: whether probe_rotation can be trusted.
MotionCoverage MeasureMotion(const CalibrationModel& model, const Eigen::Matrix3d& probe_rotation,
                             int image_width, int image_height, bool axes_known = true);

// The motions the advice speaks of: turns about the image's lateral axis (tilt), its
// elevational axis (rocking within the plane) and the beam (twist); the ranges of depth and
// lateral position the features covered.
enum class ProbeMotion { kTilt, kRock, kTwist, kDepth, kLateral };

// The advice for one motion in the words of the scanning room, with the range measured and
// the range needed (`needed_deg`; 0: the 20 degrees about two of the three axes that this
// check asks for), e.g. "rotate the probe about the beam axis (twist) (twist range was 0.2
// degrees; at least 20 are needed about two of the three axes ...)".
std::string MotionAdviceFor(ProbeMotion motion, const MotionCoverage& coverage,
                            double needed_deg = 0);

// The advice, when fewer than two of the three rotations reached the range needed, for each
// that did not (in ProbeMotion order), and for too little depth or lateral spread of the
// features (a quarter of the image); with the image axes unknown and one axis turned, one
// line that asks for tilt and rocking.
std::vector<std::string> MotionAdvice(const MotionCoverage& coverage);

// Empty when the data determine the calibration; else one line naming the undetermined
// parameters and the motion to add: the scaled condition number exceeds max_condition, or
// exceeds warn_condition while the motion missed a rotation (MotionAdvice not empty).
std::string IdentifiabilityProblem(const CalibrationModel& model, const JacobianMatrix& jacobian,
                                   const ConditionNumbers& condition, double max_condition,
                                   double warn_condition, const MotionCoverage& coverage);

// The sum over frames of g_f g_f^T, g_f = J_f^T r_f the score of frame f's rows
// (`frame_of_row`), with the small-sample factor G/(G-1) (m-1)/(m-p) for G frames, m rows and
// p parameters: the middle of the frame-clustered (sandwich) covariance below. None with
// fewer than two frames or no more rows than parameters.
using ScoreMatrix = Eigen::Matrix<double, kNumCalibrationParameters, kNumCalibrationParameters>;
std::optional<ScoreMatrix> FrameClusteredScores(const Eigen::VectorXd& residuals,
                                                const JacobianMatrix& jacobian,
                                                const std::vector<int>& frame_of_row,
                                                int free_parameters);

// Covariance over the identifiable parameters, and from it standard deviations and the
// predicted precision of an image point in the Probe frame (the quantity of Prager 1998,
// Table 4, for the bottom-right corner). With `frame_scores` (FrameClusteredScores), the
// frame-clustered sandwich (J^T J)^-1 (sum_f J_f^T r_f r_f^T J_f) (J^T J)^-1 (Liang and
// Zeger 1986; White 1980): a frame's tracker error moves all of its points together, and
// the rows of one frame are not independent observations. Without, the textbook residual
// variance * (J^T J)^-1, which treats every row as independent.
struct CalibrationUncertainty {
  Eigen::MatrixXd covariance;             // free parameters, in the order of the mask
  std::vector<int> free_parameters;
  ParameterVector standard_deviation = ParameterVector::Zero();  // 0 for fixed ones
  Eigen::Matrix3d point_covariance = Eigen::Matrix3d::Zero();    // of `corner` in Probe, mm^2
  double point_precision_mm = 0;  // sqrt(trace(point_covariance)): RMS length of the error
};

CalibrationUncertainty ComputeUncertainty(const CalibrationModel& model,
                                          const ParameterVector& phi,
                                          const Eigen::VectorXd& residuals,
                                          const JacobianMatrix& jacobian,
                                          const Eigen::Vector2d& corner,
                                          const ScoreMatrix* frame_scores);

}  // namespace uscal
