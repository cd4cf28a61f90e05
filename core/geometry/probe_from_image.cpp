#include "core/geometry/probe_from_image.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>

namespace uscal {

CalibrationParameters Canonicalize(const CalibrationParameters& input) {
  CalibrationParameters p = input;
  FixedAngles& a = p.angles;
  const auto limit_all = [&a] {  // step 1 (and step 5): angles into (-pi, pi]
    a.alpha = WrapAngle(a.alpha);
    a.beta = WrapAngle(a.beta);
    a.gamma = WrapAngle(a.gamma);
  };
  limit_all();
  // Step 2: beta outside +-pi/2. The paper says "add (or subtract) pi" and add pi to alpha
  // and gamma; the identity that leaves the matrix unchanged is
  // Rz(a+pi) Ry(+-pi - b) Rx(g+pi) = Rz(a) Ry(b) Rx(g), so beta is reflected about +-pi/2
  // (adding pi alone would give Rz(a) Ry(-b) Rx(g)).
  if (std::abs(a.beta) > kPi / 2) {
    a.beta = (a.beta > 0 ? kPi : -kPi) - a.beta;
    a.alpha += kPi;
    a.gamma += kPi;
  }
  // Step 3: negative sy: Rx(g+pi) = Rx(g) diag(1,-1,-1), so the y column keeps its sign.
  if (p.sy < 0) {
    a.gamma += kPi;
    p.sy = -p.sy;
  }
  // Step 4: negative sx: Rz(a+pi) Ry(-b) Rx(pi-g) = Rz(a) Ry(b) Rx(g) diag(-1,1,-1).
  // After step 3 this composes to gamma -> -gamma when both scales were negative.
  if (p.sx < 0) {
    a.alpha += kPi;
    a.beta = -a.beta;
    a.gamma = kPi - a.gamma;
    p.sx = -p.sx;
  }
  limit_all();  // step 5
  return p;
}

ProbeFromImage::ProbeFromImage(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation,
                               double sx, double sy)
    : rotation_(rotation), translation_(translation), sx_(sx), sy_(sy) {}

ProbeFromImage ProbeFromImage::FromParameters(const CalibrationParameters& p) {
  return ProbeFromImage(RotationFromFixedAngles(p.angles), Eigen::Vector3d(p.x, p.y, p.z), p.sx,
                        p.sy);
}

ProbeFromImage ProbeFromImage::FromAffine(const Matrix34& affine) {
  const Eigen::Vector3d c1 = affine.col(0);
  const Eigen::Vector3d c2 = affine.col(1);
  const double sx = c1.norm();
  const double sy = c2.norm();
  Eigen::Matrix3d r;
  r.col(0) = c1 / sx;
  r.col(1) = c2 / sy;
  r.col(2) = c1.cross(c2).normalized();
  return ProbeFromImage(NearestRotation(r), affine.col(3), sx, sy);
}

CalibrationParameters ProbeFromImage::Parameters() const {
  CalibrationParameters p;
  p.sx = sx_;
  p.sy = sy_;
  p.x = translation_.x();
  p.y = translation_.y();
  p.z = translation_.z();
  p.angles = FixedAnglesFromRotation(rotation_);
  return Canonicalize(p);
}

Matrix34 ProbeFromImage::Affine() const {
  Matrix34 m;
  m.col(0) = rotation_.col(0) * sx_;
  m.col(1) = rotation_.col(1) * sy_;
  m.col(2) = rotation_.col(2);
  m.col(3) = translation_;
  return m;
}

Eigen::Matrix4d ProbeFromImage::Matrix4() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topRows<3>() = Affine();
  return m;
}

Eigen::Vector3d ProbeFromImage::PointInProbe(double u, double v) const {
  return rotation_ * Eigen::Vector3d(sx_ * u, sy_ * v, 0) + translation_;
}

std::string ProbeFromImage::MatrixText(int decimals) const {
  const Matrix34 m = Affine();
  std::string text = "probe_from_image (Image pixel (u, v, 0, 1) -> Probe mm, scales included):\n";
  char buffer[160];
  for (int row = 0; row < 3; ++row) {
    std::snprintf(buffer, sizeof(buffer), "  [ %12.*f %12.*f %12.*f | %12.*f ]\n", decimals,
                  m(row, 0), decimals, m(row, 1), decimals, m(row, 2), decimals, m(row, 3));
    text += buffer;
  }
  return text;
}

}  // namespace uscal
