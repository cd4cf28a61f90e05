#include "core/calibration/linear_least_squares.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <cmath>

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
  return SolveHomogeneousLeastSquaresFromGram(a.transpose() * a, a.rows(), x);
}

bool SolveHomogeneousLeastSquaresFromGram(const Eigen::MatrixXd& gram, Eigen::Index rows, Eigen::VectorXd* x) {
  const int n = static_cast<int>(gram.cols());
  if (rows < n - 1 || n < 2) return false;
  // Column norms of A are the square roots of the Gram matrix's diagonal.
  Eigen::VectorXd scale(n);
  for (int c = 0; c < n; ++c) scale[c] = gram(c, c) > 0 ? 1 / std::sqrt(gram(c, c)) : 1;
  // The right singular vectors of the scaled A are the eigenvectors of its Gram matrix
  // D A^T A D. With unit columns its condition number is modest, so squaring it costs few
  // digits, and the solve is ten times faster than an SVD (it runs in every RANSAC trial).
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(scale.asDiagonal() * gram * scale.asDiagonal());
  if (eigen.info() != Eigen::Success) return false;
  const Eigen::VectorXd& values = eigen.eigenvalues();  // ascending
  if (!(values[1] > values[n - 1] * 1e-20)) return false;
  *x = scale.asDiagonal() * eigen.eigenvectors().col(0);
  return x->allFinite();
}

std::optional<ProbeFromImage> ProbeFromImageUnknowns(const Eigen::VectorXd& x) {
  if (x.size() < 9 || !(x.segment<3>(0).norm() > 0) || !(x.segment<3>(3).norm() > 0)) return std::nullopt;
  Matrix34 affine = Matrix34::Zero();
  affine.col(0) = x.segment<3>(0);
  affine.col(1) = x.segment<3>(3);
  affine.col(3) = x.segment<3>(6);
  return ProbeFromImage::FromAffine(affine);
}

}  // namespace uscal
