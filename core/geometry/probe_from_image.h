#pragma once
// The calibration itself: where the B-scan plane sits relative to the position sensor.
// probe_from_image maps a pixel (u, v) to millimetres in the Probe frame (Prager 1998, eq. 1):
//   point_in_probe = R * (sx * u, sy * v, 0) + t,
// i.e. the affine 3x4 [R diag(sx, sy, 1) | t]. u goes right, v goes down, origin at the
// centre of the top-left pixel; sx, sy in mm/pixel; t in mm.
#include <Eigen/Core>
#include <string>

#include "core/geometry/fixed_angles.h"

namespace uscal {

using Matrix34 = Eigen::Matrix<double, 3, 4>;

// The eight numbers of Prager 1998: two scales and the six of probe_from_image in x-y-z fixed
// angles (eq. 2). Angles in radians.
struct CalibrationParameters {
  double sx = 1, sy = 1;       // mm/pixel
  double x = 0, y = 0, z = 0;  // mm
  FixedAngles angles;
};

// Prager's canonical form for mirror solutions (Prager 1998, Appendix, "Numerical issues"):
// sx, sy > 0, alpha and gamma in (-pi, pi], beta in [-pi/2, pi/2], by the five steps in the
// paper's order. Every image point maps to the same place before and after (the third
// column of the rotation, the plane normal, may flip: it never multiplies an image point).
CalibrationParameters Canonicalize(const CalibrationParameters& p);

class ProbeFromImage {
 public:
  ProbeFromImage() = default;
  ProbeFromImage(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation, double sx,
                 double sy);

  static ProbeFromImage FromParameters(const CalibrationParameters& p);
  // From any 3x4 [A | t] whose first two columns are the scaled image axes: sx, sy are their
  // norms, the rotation is the nearest one to (c1/sx, c2/sy, c1 x c2 normalised).
  static ProbeFromImage FromAffine(const Matrix34& affine);

  // Canonical parameters (sx, sy > 0 always, since the rotation carries the handedness).
  CalibrationParameters Parameters() const;

  Matrix34 Affine() const;           // [R diag(sx, sy, 1) | t]
  Eigen::Matrix4d Matrix4() const;   // the same with the row 0 0 0 1
  Eigen::Vector3d PointInProbe(double u, double v) const;

  const Eigen::Matrix3d& rotation() const { return rotation_; }
  const Eigen::Vector3d& translation() const { return translation_; }
  double sx() const { return sx_; }
  double sy() const { return sy_; }

  // The matrix as text, with frames named: "probe_from_image (pixel -> mm, scales included)".
  std::string MatrixText(int decimals = 6) const;

 private:
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation_ = Eigen::Vector3d::Zero();
  double sx_ = 1, sy_ = 1;
};

}  // namespace uscal
