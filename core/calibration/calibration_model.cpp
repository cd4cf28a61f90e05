#include "core/calibration/calibration_model.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

namespace uscal {

const char* CalibrationParameterName(int parameter) {
  static const char* const kNames[kNumCalibrationParameters] = {
      "sx",        "sy",        "x",         "y",           "z",          "alpha",
      "beta",      "gamma",     "phantom x", "phantom y",   "phantom z",  "phantom alpha",
      "phantom beta", "phantom gamma"};
  return parameter >= 0 && parameter < kNumCalibrationParameters ? kNames[parameter] : "?";
}

void FixedAnglesRotationAndDerivatives(double alpha, double beta, double gamma,
                                       Eigen::Matrix3d* rotation,
                                       std::array<Eigen::Matrix3d, 3>* derivatives) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const double cb = std::cos(beta), sb = std::sin(beta);
  const double cg = std::cos(gamma), sg = std::sin(gamma);
  Eigen::Matrix3d rz, ry, rx, drz, dry, drx;
  rz << ca, -sa, 0, sa, ca, 0, 0, 0, 1;
  ry << cb, 0, sb, 0, 1, 0, -sb, 0, cb;
  rx << 1, 0, 0, 0, cg, -sg, 0, sg, cg;
  drz << -sa, -ca, 0, ca, -sa, 0, 0, 0, 0;
  dry << -sb, 0, cb, 0, 0, 0, -cb, 0, -sb;
  drx << 0, 0, 0, 0, -sg, -cg, 0, cg, -sg;
  *rotation = rz * ry * rx;
  if (derivatives != nullptr) {
    (*derivatives)[0] = drz * ry * rx;
    (*derivatives)[1] = rz * dry * rx;
    (*derivatives)[2] = rz * ry * drx;
  }
}

CalibrationModel::CalibrationModel(std::vector<CalibrationEquation> equations,
                                   bool has_phantom_pose, const ParameterMask& identifiable,
                                   bool near_edge_echo,
                                   std::optional<double> known_half_width_mm)
    : equations_(std::move(equations)),
      has_phantom_pose_(has_phantom_pose),
      identifiable_(identifiable),
      near_edge_echo_(near_edge_echo),
      known_half_width_mm_(near_edge_echo ? known_half_width_mm : std::nullopt) {
  for (const CalibrationEquation& e : equations_) num_residuals_ += e.rows;
  if (!has_phantom_pose_) {
    for (int i = kNumProbeParameters; i < kNumCalibrationParameters; ++i) identifiable_[i] = false;
  }
}

int CalibrationModel::num_free_parameters() const {
  int count = 0;
  for (bool free : identifiable_) count += free ? 1 : 0;
  return count;
}

ParameterVector CalibrationModel::Rebase(const CalibrationState& state) {
  probe_rotation_base_ = state.probe_from_image.rotation();
  phantom_base_ = has_phantom_pose_ ? state.phantom_from_reference : Eigen::Matrix4d::Identity();
  ParameterVector phi = ParameterVector::Zero();
  phi[kSx] = state.probe_from_image.sx();
  phi[kSy] = state.probe_from_image.sy();
  phi.segment<3>(kProbeX) = state.probe_from_image.translation();
  return phi;
}

CalibrationState CalibrationModel::StateAt(const ParameterVector& phi) const {
  Eigen::Matrix3d delta;
  FixedAnglesRotationAndDerivatives(phi[kProbeAlpha], phi[kProbeBeta], phi[kProbeGamma], &delta,
                                    nullptr);
  CalibrationState state;
  state.probe_from_image = ProbeFromImage(delta * probe_rotation_base_,
                                          phi.segment<3>(kProbeX), phi[kSx], phi[kSy]);
  if (has_phantom_pose_) {
    FixedAnglesRotationAndDerivatives(phi[kPhantomAlpha], phi[kPhantomBeta], phi[kPhantomGamma],
                                      &delta, nullptr);
    Eigen::Matrix4d correction = Eigen::Matrix4d::Identity();
    correction.topLeftCorner<3, 3>() = delta;
    correction.topRightCorner<3, 1>() = phi.segment<3>(kPhantomX);
    state.phantom_from_reference = correction * phantom_base_;
  }
  return state;
}

void CalibrationModel::EvaluateWithoutOffset(const ParameterVector& phi, double* residuals,
                                             double* jacobian, double* edge,
                                             double* edge_jacobian) const {
  Eigen::Matrix3d probe_delta, phantom_delta = Eigen::Matrix3d::Identity();
  std::array<Eigen::Matrix3d, 3> probe_d, phantom_d;
  FixedAnglesRotationAndDerivatives(phi[kProbeAlpha], phi[kProbeBeta], phi[kProbeGamma],
                                    &probe_delta, &probe_d);
  const Eigen::Matrix3d probe_rotation = probe_delta * probe_rotation_base_;
  for (Eigen::Matrix3d& d : probe_d) d = d * probe_rotation_base_;
  const Eigen::Vector3d probe_translation = phi.segment<3>(kProbeX);
  const Eigen::Matrix3d base_rotation = phantom_base_.topLeftCorner<3, 3>();
  const Eigen::Vector3d base_translation = phantom_base_.topRightCorner<3, 1>();
  if (has_phantom_pose_) {
    FixedAnglesRotationAndDerivatives(phi[kPhantomAlpha], phi[kPhantomBeta], phi[kPhantomGamma],
                                      &phantom_delta, &phantom_d);
  }
  const Eigen::Vector3d phantom_translation = phi.segment<3>(kPhantomX);

  // Once per evaluation, not per equation: the phantom's rotation, and each probe angle's
  // derivative applied to the image axes (in_plane only has x and y).
  const Eigen::Matrix3d phantom_rotation = phantom_delta * base_rotation;
  std::array<Eigen::Matrix<double, 3, 2>, 3> probe_d_xy;
  for (int k = 0; k < 3; ++k) probe_d_xy[k] = probe_d[k].leftCols<2>();
  int row = 0;
  for (const CalibrationEquation& e : equations_) {
    const Eigen::Vector2d in_plane(phi[kSx] * e.pixel.x(), phi[kSy] * e.pixel.y());
    const Eigen::Vector3d in_probe = probe_rotation.leftCols<2>() * in_plane + probe_translation;
    const Eigen::Vector3d in_reference = e.reference_rotation * in_probe + e.reference_translation;
    Eigen::Vector3d q = in_reference;
    Eigen::Vector3d in_base = in_reference;
    if (has_phantom_pose_) {
      in_base = base_rotation * in_reference + base_translation;
      q = phantom_delta * in_base + phantom_translation;
    }
    const Eigen::Vector3d difference = q - e.offset;
    for (int r = 0; r < e.rows; ++r) residuals[row + r] = e.projection.row(r).dot(difference);
    // d q / d in_probe, seen through each projection row: the chain rule's common factor.
    const Eigen::Matrix3d to_q = has_phantom_pose_
                                     ? Eigen::Matrix3d(phantom_rotation * e.reference_rotation)
                                     : e.reference_rotation;
    if (edge != nullptr) {
      // |n . e_elev| of a plane row, signed so that a positive h moves the point toward the
      // probe: against the direction in which z changes with depth v.
      const Eigen::RowVector3d w = e.projection.row(0) * to_q;
      const double s = w.dot(probe_rotation.col(2));
      const double toward_probe = w.dot(probe_rotation.col(1)) > 0 ? -1.0 : 1.0;
      const double sign = toward_probe * (s < 0 ? -1.0 : 1.0);
      edge[row] = e.rows == 1 ? sign * s : 0.0;
      if (edge_jacobian != nullptr) {
        double* j = edge_jacobian + static_cast<size_t>(row) * kNumCalibrationParameters;
        std::fill(j, j + kNumCalibrationParameters, 0.0);
        if (e.rows == 1) {
          for (int k = 0; k < 3; ++k) j[kProbeAlpha + k] = sign * w.dot(probe_d[k].col(2));
          for (int k = 0; k < 3 && has_phantom_pose_; ++k) {
            j[kPhantomAlpha + k] = sign * e.projection.row(0).dot(
                phantom_d[k] * base_rotation * e.reference_rotation * probe_rotation.col(2));
          }
        }
      }
    }
    if (jacobian != nullptr) {
      for (int r = 0; r < e.rows; ++r) {
        const Eigen::RowVector3d projection = e.projection.row(r);
        const Eigen::RowVector3d w = projection * to_q;
        double* j = jacobian + static_cast<size_t>(row + r) * kNumCalibrationParameters;
        j[kSx] = w.dot(probe_rotation.col(0)) * e.pixel.x();
        j[kSy] = w.dot(probe_rotation.col(1)) * e.pixel.y();
        for (int k = 0; k < 3; ++k) j[kProbeX + k] = w[k];
        for (int k = 0; k < 3; ++k) j[kProbeAlpha + k] = w.dot(probe_d_xy[k] * in_plane);
        for (int k = 0; k < 3; ++k) {
          j[kPhantomX + k] = has_phantom_pose_ ? projection[k] : 0.0;
          j[kPhantomAlpha + k] = has_phantom_pose_ ? projection.dot(phantom_d[k] * in_base) : 0.0;
        }
      }
    }
    row += e.rows;
  }
}

void CalibrationModel::Evaluate(const ParameterVector& phi, double* residuals,
                                double* jacobian) const {
  if (!near_edge_echo_) {
    EvaluateWithoutOffset(phi, residuals, jacobian, nullptr, nullptr);
    return;
  }
  const int m = num_residuals_;
  Eigen::VectorXd edge(m);
  JacobianMatrix edge_jacobian(jacobian != nullptr ? m : 0, kNumCalibrationParameters);
  EvaluateWithoutOffset(phi, residuals, jacobian, edge.data(),
                        jacobian != nullptr ? edge_jacobian.data() : nullptr);
  Eigen::Map<Eigen::VectorXd> r(residuals, m);
  if (known_half_width_mm_) {
    r -= *known_half_width_mm_ * edge;
    if (jacobian != nullptr) {
      Eigen::Map<JacobianMatrix>(jacobian, m, kNumCalibrationParameters) -=
          *known_half_width_mm_ * edge_jacobian;
    }
    return;
  }
  const double edge_squared = edge.squaredNorm();
  if (edge_squared <= 0) return;  // every frame square on to the wall: no offset to tell
  const double h = edge.dot(r) / edge_squared;
  r -= h * edge;
  if (jacobian != nullptr) {
    // Kaufman's Jacobian: d/d phi of the residuals at fixed h, projected orthogonally to
    // the h column. Its J^T J is the information of the 14 parameters with h unknown.
    Eigen::Map<JacobianMatrix> j(jacobian, m, kNumCalibrationParameters);
    j -= h * edge_jacobian;
    j -= edge * ((edge.transpose() * j) / edge_squared);
  }
}

CalibrationModel::EchoOffset CalibrationModel::NearEdgeEchoAt(const ParameterVector& phi) const {
  EchoOffset offset;
  if (!near_edge_echo_) return offset;
  if (known_half_width_mm_) {
    offset.half_width_mm = *known_half_width_mm_;
    return offset;
  }
  const int m = num_residuals_;
  Eigen::VectorXd residuals(m), edge(m);
  JacobianMatrix jacobian(m, kNumCalibrationParameters);
  JacobianMatrix edge_jacobian(m, kNumCalibrationParameters);
  EvaluateWithoutOffset(phi, residuals.data(), jacobian.data(), edge.data(), edge_jacobian.data());
  const double edge_squared = edge.squaredNorm();
  if (edge_squared <= 0) return offset;
  offset.half_width_mm = edge.dot(residuals) / edge_squared;
  // Var h = s^2 / |a - J J^+ a|^2: the h column's part that the free parameters' columns
  // cannot take over.
  jacobian -= offset.half_width_mm * edge_jacobian;
  std::vector<int> free;
  for (int i = 0; i < kNumCalibrationParameters; ++i) {
    if (identifiable_[i] && jacobian.col(i).norm() > 0) free.push_back(i);
  }
  Eigen::MatrixXd columns(m, free.size());
  for (size_t c = 0; c < free.size(); ++c) {
    columns.col(c) = jacobian.col(free[c]) / jacobian.col(free[c]).norm();
  }
  const Eigen::VectorXd unexplained =
      edge - columns * columns.colPivHouseholderQr().solve(edge);
  const int dof = m - static_cast<int>(free.size()) - 1;
  const Eigen::VectorXd r = residuals - offset.half_width_mm * edge;
  if (dof > 0 && unexplained.squaredNorm() > 0) {
    offset.standard_deviation_mm = std::sqrt(r.squaredNorm() / dof / unexplained.squaredNorm());
  }
  return offset;
}

void CalibrationModel::Evaluate(const ParameterVector& phi, Eigen::VectorXd* residuals,
                                JacobianMatrix* jacobian) const {
  residuals->resize(num_residuals_);
  if (jacobian != nullptr) jacobian->resize(num_residuals_, kNumCalibrationParameters);
  Evaluate(phi, residuals->data(), jacobian != nullptr ? jacobian->data() : nullptr);
}

std::vector<double> CalibrationModel::EquationDistances(const ParameterVector& phi) const {
  Eigen::VectorXd residuals;
  Evaluate(phi, &residuals, nullptr);
  return DistancesOf(residuals);
}

std::vector<double> CalibrationModel::EquationDistances(const ParameterVector& phi,
                                                        double half_width_mm) const {
  Eigen::VectorXd residuals(num_residuals_), edge(num_residuals_);
  EvaluateWithoutOffset(phi, residuals.data(), nullptr, edge.data(), nullptr);
  return DistancesOf(residuals - half_width_mm * edge);
}

std::vector<double> CalibrationModel::DistancesOf(const Eigen::VectorXd& residuals) const {
  std::vector<double> distances;
  distances.reserve(equations_.size());
  int row = 0;
  for (const CalibrationEquation& e : equations_) {
    distances.push_back(residuals.segment(row, e.rows).norm());
    row += e.rows;
  }
  return distances;
}

}  // namespace uscal
