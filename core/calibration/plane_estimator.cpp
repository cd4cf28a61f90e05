#include "core/calibration/plane_estimator.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/calibration/linear_least_squares.h"

namespace uscal {

namespace {

// The lifted solve ignores that its 31 numbers are products of 11; on more than a minimal
// sample, two linear half-steps restore that structure: with the plane fixed, the affine
// (9 numbers) solves n . (R_i A (u, v, 1) + t_i) + d = 0 by least squares; with the
// calibration fixed, the plane is the principal plane of the mapped points. Each half-step
// can only lower the sum of squared distances, so the start Levenberg-Marquardt gets is
// better than the lift alone when the motion is narrow (the single wall, seed 000 Table 2).
void Polish(const std::vector<PlaneObservation>& sample, const std::vector<Eigen::Matrix4d>& poses, PlaneModel* model) {
  int rows = 0;
  for (const PlaneObservation& o : sample) rows += static_cast<int>(o.points.size());
  for (int round = 0; round < 3; ++round) {
    Eigen::MatrixXd a(rows, 9);
    Eigen::VectorXd b(rows);
    int row = 0;
    for (size_t i = 0; i < sample.size(); ++i) {
      const Eigen::RowVector3d nr = model->normal_in_reference.transpose() * poses[i].topLeftCorner<3, 3>();
      for (const Eigen::Vector2d& pixel : sample[i].points) {
        a.block<1, 3>(row, 0) = pixel.x() * nr;
        a.block<1, 3>(row, 3) = pixel.y() * nr;
        a.block<1, 3>(row, 6) = nr;
        b[row] = -model->distance - model->normal_in_reference.dot(poses[i].topRightCorner<3, 1>());
        ++row;
      }
    }
    Eigen::VectorXd x;
    if (!SolveLinearLeastSquares(a, b, &x)) return;
    const std::optional<ProbeFromImage> probe_from_image = ProbeFromImageUnknowns(x);
    if (!probe_from_image) return;
    model->probe_from_image = *probe_from_image;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> mapped;
    for (size_t i = 0; i < sample.size(); ++i) {
      for (const Eigen::Vector2d& pixel : sample[i].points) {
        mapped.push_back(poses[i].topLeftCorner<3, 3>() * model->probe_from_image.PointInProbe(pixel.x(), pixel.y()) +
                         poses[i].topRightCorner<3, 1>());
        mean += mapped.back() / rows;
      }
    }
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : mapped) scatter += (p - mean) * (p - mean).transpose();
    const Eigen::Vector3d normal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(0);
    model->normal_in_reference = normal;
    model->distance = -normal.dot(mean);
  }
}

}  // namespace

std::vector<PlaneModel> PlaneEstimator::Estimate(const std::vector<Datum>& sample) const {
  int rows = 0;
  for (const PlaneObservation& o : sample) rows += static_cast<int>(o.points.size());
  // Hartley's normalisation: pixels and sensor positions are centred first. The constraint
  // |x| = 1 is not invariant to a change of unknowns, and uncentred columns (u ~ 300 px,
  // t_i ~ 300 mm with small spread) are nearly collinear with the constant ones, which makes
  // the smallest singular vector noise-sensitive. With u = u' + cu, v = v' + cv, t_i = t_i' + c:
  // t' = t + cu a1 + cv a2 and d' = d + n . c; both are undone after the solve.
  std::vector<Eigen::Matrix4d> poses;
  Eigen::Vector2d pixel_mean = Eigen::Vector2d::Zero();
  Eigen::Vector3d position_mean = Eigen::Vector3d::Zero();
  for (const PlaneObservation& o : sample) {
    poses.push_back(ReferenceFromProbe(o.tracker_from_probe, o.tracker_from_phantom));
    position_mean += poses.back().topRightCorner<3, 1>();
    for (const Eigen::Vector2d& pixel : o.points) pixel_mean += pixel;
  }
  if (sample.empty() || rows == 0) return {};
  position_mean /= static_cast<double>(sample.size());
  pixel_mean /= rows;
  // A^T A of the 31 columns above, accumulated frame by frame: a point's row is
  // [c0 rho, c1 rho, rho, tau] with c = (u', v', 1), rho the pose's rotation row by row and
  // tau = (t_i', 1), so a frame adds S(k, l) rho rho^T, S(k, 2) rho tau^T and S(2, 2) tau tau^T,
  // S being the sum of c c^T over its points; the m x 31 A is never stored.
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(31, 31);
  for (size_t i = 0; i < sample.size(); ++i) {
    if (sample[i].points.empty()) continue;
    const Eigen::Matrix4d& pose = poses[i];
    Eigen::Matrix<double, 9, 1> rho;
    for (int p = 0; p < 3; ++p) rho.segment<3>(3 * p) = pose.block<1, 3>(p, 0).transpose();
    Eigen::Vector4d tau;
    tau << pose.topRightCorner<3, 1>() - position_mean, 1;
    Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector2d& pixel : sample[i].points) {
      const Eigen::Vector3d c(pixel.x() - pixel_mean.x(), pixel.y() - pixel_mean.y(), 1.0);
      s += c * c.transpose();
    }
    const Eigen::Matrix<double, 9, 9> rho_rho = rho * rho.transpose();
    const Eigen::Matrix<double, 9, 4> rho_tau = rho * tau.transpose();
    for (int k = 0; k < 3; ++k) {
      for (int l = 0; l < 3; ++l) gram.block<9, 9>(9 * k, 9 * l) += s(k, l) * rho_rho;
      gram.block<9, 4>(9 * k, 27) += s(k, 2) * rho_tau;
    }
    gram.block<4, 4>(27, 27) += s(2, 2) * tau * tau.transpose();
  }
  gram.block<4, 27>(27, 0) = gram.block<27, 4>(0, 27).transpose();
  Eigen::VectorXd x;
  if (!SolveHomogeneousLeastSquaresFromGram(gram, rows, &x)) return {};
  const double norm = x.segment<3>(27).norm();
  if (!(norm > 0)) return {};
  x /= norm;  // |n| = 1; the sign only flips n and d together
  const Eigen::Vector3d n = x.segment<3>(27);
  Matrix34 affine = Matrix34::Zero();
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d column = Eigen::Vector3d::Zero();
    for (int p = 0; p < 3; ++p) column += n[p] * x.segment<3>(9 * k + 3 * p);
    affine.col(k == 2 ? 3 : k) = column;
  }
  if (affine.col(0).norm() <= 0 || affine.col(1).norm() <= 0) return {};
  affine.col(3) -= pixel_mean.x() * affine.col(0) + pixel_mean.y() * affine.col(1);
  PlaneModel model{ProbeFromImage::FromAffine(affine), n, x[30] - n.dot(position_mean)};
  if (rows > 31) Polish(sample, poses, &model);
  return {model};
}

void PlaneEstimator::Residuals(const std::vector<Datum>& data, const Model& model,
                               std::vector<double>* residuals) const {
  residuals->resize(data.size());
  for (size_t i = 0; i < data.size(); ++i) {
    const Eigen::Matrix4d pose = ReferenceFromProbe(data[i].tracker_from_probe, data[i].tracker_from_phantom);
    double worst = 0;
    for (const Eigen::Vector2d& pixel : data[i].points) {
      const Eigen::Vector3d p = pose.topLeftCorner<3, 3>() * model.probe_from_image.PointInProbe(pixel.x(), pixel.y()) +
                                pose.topRightCorner<3, 1>();
      worst = std::max(worst, std::abs(model.normal_in_reference.dot(p) + model.distance));
    }
    (*residuals)[i] = worst;
  }
}

}  // namespace uscal
