#pragma once
// Prager's x-y-z fixed angles (Prager 1998, eq. 2; Craig 1989): rotate by gamma about x, then
// by beta about y, then by alpha about z, all about the axes of the first frame:
//   R = Rz(alpha) * Ry(beta) * Rx(gamma).
// Angles are in radians everywhere in core/; reports convert to degrees.
#include <Eigen/Core>

namespace uscal {

struct FixedAngles {
  double alpha = 0;  // about z
  double beta = 0;   // about y
  double gamma = 0;  // about x
};

Eigen::Matrix3d RotationFromFixedAngles(const FixedAngles& angles);

// The solution with beta in [-pi/2, pi/2] and alpha, gamma in (-pi, pi]. At beta = +-pi/2
// (the representation's singularity) gamma is set to 0 and alpha takes the whole rotation.
FixedAngles FixedAnglesFromRotation(const Eigen::Matrix3d& rotation);

// Nearest rotation matrix (Frobenius norm) to any 3x3 matrix, via SVD with det = +1.
Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& m);

// Wraps an angle into (-pi, pi].
double WrapAngle(double angle);

constexpr double kPi = 3.14159265358979323846;
inline double Degrees(double radians) { return radians * 180.0 / kPi; }
inline double Radians(double degrees) { return degrees * kPi / 180.0; }

}  // namespace uscal
