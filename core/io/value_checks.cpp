#include "core/io/value_checks.h"

#include <Eigen/LU>
#include <cmath>

#include "core/io/text_fields.h"
#include "core/util/errors.h"

namespace uscal {

namespace {

std::string BoundProblem(double value, double bound, const std::string& unit,
                         const std::string& beyond) {
  if (!std::isfinite(value)) return "is not finite";
  if (std::abs(value) > bound) return FormatShortest(value) + unit + " is beyond " + beyond;
  return "";
}

}  // namespace

std::string HomogeneousProblem(const Eigen::Matrix4d& matrix) {
  if (!matrix.allFinite()) return "holds a number that is not finite";
  if (matrix.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    return "bottom row is " + FormatShortest(matrix(3, 0)) + " " + FormatShortest(matrix(3, 1)) +
           " " + FormatShortest(matrix(3, 2)) + " " + FormatShortest(matrix(3, 3)) +
           ", not 0 0 0 1";
  }
  for (int i = 0; i < 3; ++i) {
    const std::string problem = PositionProblem(matrix(i, 3));
    if (!problem.empty()) return "translation " + problem;
  }
  return "";
}

std::string PixelCoordinateProblem(double value) {
  return BoundProblem(value, kMaxPixelCoordinate, " px", "100,000 pixels");
}

std::string PositionProblem(double value_mm) {
  return BoundProblem(value_mm, kMaxTranslationMm, " mm", "10 m");
}

std::string RigidPoseProblem(const Eigen::Matrix4d& pose) {
  if (std::string problem = HomogeneousProblem(pose); !problem.empty()) return problem;
  const Eigen::Matrix3d rotation = pose.topLeftCorner<3, 3>();
  const double error =
      (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (error > kRotationTolerance) {
    return "rotation block is not orthonormal (|R^T R - I| = " + FormatShortest(error) +
           ", more than " + FormatShortest(kRotationTolerance) + ")";
  }
  if (rotation.determinant() < 0) return "rotation block is a reflection (determinant -1)";
  return "";
}

std::string AffineProblem(const Eigen::Matrix4d& matrix) {
  if (std::string problem = HomogeneousProblem(matrix); !problem.empty()) return problem;
  const Eigen::Matrix3d block = matrix.topLeftCorner<3, 3>();
  const double scale = block.cwiseAbs().maxCoeff();
  if (scale == 0 || std::abs(block.determinant()) <= 1e-12 * scale * scale * scale) {
    return "3x3 block is singular (" + std::string(scale == 0 ? "all zero" : "determinant 0") + ")";
  }
  return "";
}

void ThrowIfProblem(const std::string& problem, const std::string& path, int line,
                    const std::string& what) {
  if (!problem.empty()) ThrowInputError(path, line, what + ": " + problem);
}

}  // namespace uscal
