#include "core/geometry/calibration_straightening.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/util/errors.h"

namespace uscal {

namespace {

// Tolerances of "unchanged": 6 significant digits leave direction errors near 1e-6 rad
// (6e-5 degrees) and norm errors near 1e-6.
constexpr double kUnchangedAngleDeg = 1e-3;
constexpr double kUnchangedNorm = 1e-4;
constexpr double kUnchangedDisplacementMm = 1e-4;

double DegreesBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return Degrees(std::atan2(a.cross(b).norm(), a.dot(b)));
}

std::string Format(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

}  // namespace

bool CalibrationStraightening::changed() const {
  return skew_deg > kUnchangedAngleDeg || normal_tilt_deg > kUnchangedAngleDeg ||
         std::abs(third_column_norm - 1) > kUnchangedNorm ||
         max_displacement_mm > kUnchangedDisplacementMm;
}

std::string CalibrationStraightening::WarningLine(const std::string& path) const {
  std::string what = "image axes " + Format("%.3g", skew_deg) + " deg off square";
  if (normal_tilt_deg > kUnchangedAngleDeg) {
    what += ", third column " + Format("%.3g", normal_tilt_deg) + " deg off the plane normal";
  }
  if (std::abs(third_column_norm - 1) > kUnchangedNorm) {
    what += ", third column of length " + Format("%.6g", third_column_norm) + " (not 1)";
  }
  return path + ": probe_from_image straightened to [R diag(sx, sy, 1) | t]: " + what +
         "; pixels of a " + std::to_string(image_width) + " x " + std::to_string(image_height) +
         " image move at most " + Format("%.3g", max_displacement_mm) + " mm";
}

StraightenedCalibration StraightenCalibration(const Matrix34& affine, int width, int height,
                                              const std::string& path) {
  const Eigen::Vector3d c1 = affine.col(0), c2 = affine.col(1), c3 = affine.col(2);
  if (!affine.allFinite()) ThrowInputError(path, 0, "the matrix has a number that is not finite");
  if (!(c1.norm() > 0) || !(c2.norm() > 0)) {
    ThrowInputError(path, 0, "the image axes (matrix columns 1 and 2) must not be zero");
  }
  if (!(c3.norm() > 0)) ThrowInputError(path, 0, "the third matrix column must not be zero");
  StraightenedCalibration result;
  CalibrationStraightening& s = result.straightening;
  s.skew_deg = std::abs(90 - DegreesBetween(c1, c2));
  const Eigen::Vector3d normal = c1.cross(c2);
  s.normal_tilt_deg = std::min(DegreesBetween(c3, normal), DegreesBetween(-c3, normal));
  s.third_column_norm = c3.norm();
  if (s.skew_deg > kMaxStraightenedSkewDeg || s.normal_tilt_deg > kMaxStraightenedSkewDeg) {
    ThrowInputError(path, 0,
                    "the matrix is not an ultrasound calibration [R diag(sx, sy, 1) | t]: "
                    "its image axes are " +
                        Format("%.3g", s.skew_deg) + " deg off square and its third column " +
                        Format("%.3g", s.normal_tilt_deg) + " deg off their normal (at most " +
                        Format("%g", kMaxStraightenedSkewDeg) + " deg is straightened)");
  }
  result.probe_from_image = ProbeFromImage::FromAffine(affine);
  const Matrix34 straight = result.probe_from_image.Affine();
  s.image_width = width;
  s.image_height = height;
  const double u_max = std::max(width - 1, 0), v_max = std::max(height - 1, 0);
  for (const double u : {0.0, u_max}) {
    for (const double v : {0.0, v_max}) {
      const Eigen::Vector3d moved =
          (affine.leftCols<2>() - straight.leftCols<2>()) * Eigen::Vector2d(u, v);
      s.max_displacement_mm = std::max(s.max_displacement_mm, moved.norm());
    }
  }
  return result;
}

}  // namespace uscal
