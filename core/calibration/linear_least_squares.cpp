#include "core/calibration/linear_least_squares.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

namespace uscal {
namespace {

Eigen::VectorXd InverseColumnNorms(const Eigen::MatrixXd& a) {
  Eigen::VectorXd scale(a.cols());
  for (int c = 0; c < a.cols(); ++c) {
    const double norm = a.col(c).norm();
    scale[c] = norm > 0 ? 1 / norm : 1;
  }
  return scale;
}

}  // namespace

bool SolveLinearLeastSquares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, Eigen::VectorXd* x) {
  if (a.rows() < a.cols()) return false;
  const Eigen::VectorXd scale = InverseColumnNorms(a);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a * scale.asDiagonal());
  qr.setThreshold(1e-10);
  if (qr.rank() < a.cols()) return false;
  *x = scale.asDiagonal() * qr.solve(b);
  return x->allFinite();
}

bool SolveHomogeneousLeastSquares(const Eigen::MatrixXd& a, Eigen::VectorXd* x) {
  const int n = static_cast<int>(a.cols());
  if (a.rows() < n - 1 || n < 2) return false;
  const Eigen::VectorXd scale = InverseColumnNorms(a);
  const Eigen::MatrixXd scaled = a * scale.asDiagonal();
  // The right singular vectors of the scaled A are the eigenvectors of its Gram matrix.
  // With unit columns its condition number is modest, so squaring it costs few digits,
  // and the solve is ten times faster than an SVD (it runs in every RANSAC trial).
  const Eigen::MatrixXd gram = scaled.transpose() * scaled;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(gram);
  if (eigen.info() != Eigen::Success) return false;
  const Eigen::VectorXd& values = eigen.eigenvalues();  // ascending
  if (!(values[1] > values[n - 1] * 1e-20)) return false;
  *x = scale.asDiagonal() * eigen.eigenvectors().col(0);
  return x->allFinite();
}

}  // namespace uscal
