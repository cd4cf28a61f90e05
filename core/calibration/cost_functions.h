#pragma once
// Ceres cost functions of the calibration equations (calibration_model.h).
//
// CalibrationCostFunction: all equations as one residual block over the 14 parameters with
// the analytic Jacobian, seen through Prager's column scaling (Prager 1998, eq. 14-15): the
// solver moves psi = H^-1 phi and the function evaluates at phi = H psi, so the Jacobian it
// returns is J H. One block keeps the rotations' trigonometry to once per evaluation.
//
// CalibrationEquationResidual: the same residual for one equation, templated, for
// ceres::AutoDiffCostFunction: the reference the analytic Jacobian is tested against.
#include <ceres/ceres.h>

#include "core/calibration/calibration_model.h"

namespace uscal {

class CalibrationCostFunction : public ceres::CostFunction {
 public:
  // `model` must outlive the cost function. column_scale is H's diagonal.
  CalibrationCostFunction(const CalibrationModel* model, const ParameterVector& column_scale);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  static ceres::CostFunction* Create(const CalibrationModel* model,
                                     const ParameterVector& column_scale) {
    return new CalibrationCostFunction(model, column_scale);
  }

 private:
  const CalibrationModel* model_;
  ParameterVector column_scale_;
};

template <typename T>
Eigen::Matrix<T, 3, 3> FixedAnglesRotation(const T& alpha, const T& beta, const T& gamma) {
  using std::cos;
  using std::sin;
  Eigen::Matrix<T, 3, 3> rz, ry, rx;
  const T zero(0), one(1);
  rz << cos(alpha), -sin(alpha), zero, sin(alpha), cos(alpha), zero, zero, zero, one;
  ry << cos(beta), zero, sin(beta), zero, one, zero, -sin(beta), zero, cos(beta);
  rx << one, zero, zero, zero, cos(gamma), -sin(gamma), zero, sin(gamma), cos(gamma);
  return rz * ry * rx;
}

struct CalibrationEquationResidual {
  CalibrationEquation equation;
  bool has_phantom_pose = true;
  Eigen::Matrix3d probe_rotation_base = Eigen::Matrix3d::Identity();
  Eigen::Matrix4d phantom_base = Eigen::Matrix4d::Identity();

  template <typename T>
  bool operator()(const T* phi, T* residuals) const {
    using Vector3 = Eigen::Matrix<T, 3, 1>;
    const Eigen::Matrix<T, 3, 3> probe_rotation =
        FixedAnglesRotation(phi[kProbeAlpha], phi[kProbeBeta], phi[kProbeGamma]) *
        probe_rotation_base.cast<T>();
    const Vector3 in_plane(phi[kSx] * T(equation.pixel.x()), phi[kSy] * T(equation.pixel.y()),
                           T(0));
    const Vector3 in_probe =
        probe_rotation * in_plane + Vector3(phi[kProbeX], phi[kProbeY], phi[kProbeZ]);
    Vector3 q = equation.reference_rotation.cast<T>() * in_probe +
                equation.reference_translation.cast<T>();
    if (has_phantom_pose) {
      const Vector3 in_base = phantom_base.topLeftCorner<3, 3>().cast<T>() * q +
                              phantom_base.topRightCorner<3, 1>().cast<T>();
      q = FixedAnglesRotation(phi[kPhantomAlpha], phi[kPhantomBeta], phi[kPhantomGamma]) *
              in_base +
          Vector3(phi[kPhantomX], phi[kPhantomY], phi[kPhantomZ]);
    }
    const Vector3 difference = q - equation.offset.cast<T>();
    for (int r = 0; r < equation.rows; ++r) {
      residuals[r] = equation.projection.row(r).cast<T>().dot(difference);
    }
    return true;
  }

  static ceres::CostFunction* Create(const CalibrationModel& model, int equation_index) {
    auto* functor = new CalibrationEquationResidual{model.equations()[equation_index],
                                                    model.has_phantom_pose(),
                                                    model.probe_rotation_base(),
                                                    model.phantom_base()};
    return new ceres::AutoDiffCostFunction<CalibrationEquationResidual, ceres::DYNAMIC,
                                           kNumCalibrationParameters>(
        functor, functor->equation.rows);
  }
};

}  // namespace uscal
