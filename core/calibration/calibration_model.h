#pragma once
// The calibration equations of every method, written one way (Prager 1998, eq. 3, 7, 8;
// Yaniv 2011, eq. 1-3), and their parameters (Prager 1998, Table 1). For an image point (u, v):
//
//   q = phantom_from_reference * reference_from_probe * probe_from_image * (u, v, 0, 1)
//   residual = P (q - c)   [mm]
//
// where reference is the tracker (stationary phantom) or the phantom's own sensor, and
//   point target: the target is the Phantom origin:    P = I (3 rows),        c = 0
//   pointer:      no phantom pose, c = the tip in the tracker, P = I (3 rows)
//   wire:         c = a point of the wire, P = the two unit normals of the wire (2 rows)
//   plane:        the plane is z = 0 of the Phantom frame: P = (0 0 1)  (1 row)
//
// The 14 parameters are Prager's: sx, sy and the six of probe_from_image, then the six of
// phantom_from_reference (his C_T_T). Rotations are x-y-z fixed angles (eq. 2) applied to a
// base rotation, R = R(alpha, beta, gamma) * R_base, the base being the closed-form start
// and the angles starting at zero: the angles then stay far from beta = +-90 degrees, where
// the representation is singular (Prager 1998, Appendix: a singularity that "has no bearing on
// the calibration matrix"), and Table 1's unidentifiable parameters stay exactly those.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/probe_from_image.h"

namespace uscal {

enum CalibrationParameter : int {
  kSx, kSy, kProbeX, kProbeY, kProbeZ, kProbeAlpha, kProbeBeta, kProbeGamma,
  kPhantomX, kPhantomY, kPhantomZ, kPhantomAlpha, kPhantomBeta, kPhantomGamma,
  kNumCalibrationParameters
};
constexpr int kNumProbeParameters = 8;  // sx, sy and the six of probe_from_image

using ParameterVector = Eigen::Matrix<double, kNumCalibrationParameters, 1>;
using ParameterMask = std::array<bool, kNumCalibrationParameters>;
using JacobianMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, kNumCalibrationParameters, Eigen::RowMajor>;

// "sx", "sy", "x", "y", "z", "alpha", "beta", "gamma", "phantom x", ... "phantom gamma".
const char* CalibrationParameterName(int parameter);

// One image point's equation.
struct CalibrationEquation {
  int datum = 0;  // index of the observation it comes from (a point, or a plane frame)
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  Eigen::Matrix3d reference_rotation = Eigen::Matrix3d::Identity();  // reference_from_probe
  Eigen::Vector3d reference_translation = Eigen::Vector3d::Zero();
  int rows = 3;                                          // residual rows: 1, 2 or 3
  Eigen::Matrix3d projection = Eigen::Matrix3d::Identity();  // P: its first `rows` rows
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();      // c
  int group = 0;  // the part of the scan it belongs to (a wire phantom scans one wire at a time)
};

// What the equations are solved for: the calibration and the phantom's pose in the
// reference frame (identity when the method has none).
struct CalibrationState {
  ProbeFromImage probe_from_image;
  Eigen::Matrix4d phantom_from_reference = Eigen::Matrix4d::Identity();
};

class CalibrationModel {
 public:
  // `near_edge_echo`: the plane equations also carry the offset of a wall's echo toward the
  // probe (Prager 1998, Fig. 5: an oblique wall first echoes from the edge of the beam's
  // thickness nearest it, so the detected line lies toward the probe by the beam's effective
  // elevational half-width h times |n . e_elev|, n the wall's normal and e_elev the image
  // plane's normal). The residual becomes z(p) - h |n . e_elev|, h estimated with the
  // calibration by variable projection (Golub and Pereyra 1973; Kaufman 1975's Jacobian):
  // for given parameters h is the linear least-squares value, so the 14 parameters and every
  // figure computed from the Jacobian (condition numbers, covariance) account for it.
  // `known_half_width_mm`: h given (the probe's, measured), not estimated.
  CalibrationModel(std::vector<CalibrationEquation> equations, bool has_phantom_pose,
                   const ParameterMask& identifiable, bool near_edge_echo = false,
                   std::optional<double> known_half_width_mm = std::nullopt);

  const std::vector<CalibrationEquation>& equations() const { return equations_; }
  bool has_phantom_pose() const { return has_phantom_pose_; }
  // Prager 1998, Table 1: the parameters the method's equations can determine.
  const ParameterMask& identifiable() const { return identifiable_; }
  // The parameters the equations contain at all: 14 with a phantom pose, else 8.
  int num_model_parameters() const {
    return has_phantom_pose_ ? kNumCalibrationParameters : kNumProbeParameters;
  }
  int num_residuals() const { return num_residuals_; }
  int num_free_parameters() const;

  // Makes `state` the base (angles zero there) and returns its parameter vector.
  ParameterVector Rebase(const CalibrationState& state);
  CalibrationState StateAt(const ParameterVector& phi) const;

  // Residuals (num_residuals()) and, when `jacobian` is not null, d residual / d phi
  // (num_residuals() x 14, row-major, analytic). Columns of parameters the equations do
  // not contain are zero.
  void Evaluate(const ParameterVector& phi, double* residuals, double* jacobian) const;
  void Evaluate(const ParameterVector& phi, Eigen::VectorXd* residuals,
                JacobianMatrix* jacobian) const;

  // Distance of each equation's point from where it belongs, |P (q - c)| in mm.
  std::vector<double> EquationDistances(const ParameterVector& phi) const;

  // The same with the echo offset of a given half-width h (mm) taken off each plane row, for
  // observations outside the set h was estimated on (RANSAC's outliers).
  std::vector<double> EquationDistances(const ParameterVector& phi, double half_width_mm) const;

  bool near_edge_echo() const { return near_edge_echo_; }
  // With near_edge_echo: the offset of the echo toward the probe per unit |n . e_elev| (mm),
  // the estimated effective elevational half-width h, and its standard deviation from the
  // residuals at phi (0 without the term).
  struct EchoOffset {
    double half_width_mm = 0;
    double standard_deviation_mm = 0;
  };
  EchoOffset NearEdgeEchoAt(const ParameterVector& phi) const;

  const Eigen::Matrix3d& probe_rotation_base() const { return probe_rotation_base_; }
  const Eigen::Matrix4d& phantom_base() const { return phantom_base_; }

 private:
  // The residuals and Jacobian of the equations as written (z(p), no echo offset), with
  // |n . e_elev| and its derivative per row when `edge` is not null.
  void EvaluateWithoutOffset(const ParameterVector& phi, double* residuals, double* jacobian,
                             double* edge, double* edge_jacobian) const;
  std::vector<double> DistancesOf(const Eigen::VectorXd& residuals) const;

  std::vector<CalibrationEquation> equations_;
  bool has_phantom_pose_;
  ParameterMask identifiable_;
  bool near_edge_echo_ = false;
  std::optional<double> known_half_width_mm_;
  int num_residuals_ = 0;
  Eigen::Matrix3d probe_rotation_base_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix4d phantom_base_ = Eigen::Matrix4d::Identity();
};

// R(alpha, beta, gamma) = Rz(alpha) Ry(beta) Rx(gamma) (Prager 1998, eq. 2) and its three
// partial derivatives (d/d alpha, d/d beta, d/d gamma).
void FixedAnglesRotationAndDerivatives(double alpha, double beta, double gamma,
                                       Eigen::Matrix3d* rotation,
                                       std::array<Eigen::Matrix3d, 3>* derivatives);

}  // namespace uscal
