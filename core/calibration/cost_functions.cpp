#include "core/calibration/cost_functions.h"

namespace uscal {

CalibrationCostFunction::CalibrationCostFunction(const CalibrationModel* model,
                                                 const ParameterVector& column_scale)
    : model_(model), column_scale_(column_scale) {
  set_num_residuals(model->num_residuals());
  mutable_parameter_block_sizes()->push_back(kNumCalibrationParameters);
}

bool CalibrationCostFunction::Evaluate(double const* const* parameters, double* residuals,
                                       double** jacobians) const {
  const ParameterVector psi = Eigen::Map<const ParameterVector>(parameters[0]);
  const ParameterVector phi = column_scale_.cwiseProduct(psi);
  double* jacobian = jacobians != nullptr ? jacobians[0] : nullptr;
  model_->Evaluate(phi, residuals, jacobian);
  if (jacobian != nullptr) {
    Eigen::Map<JacobianMatrix> j(jacobian, model_->num_residuals(), kNumCalibrationParameters);
    j = j * column_scale_.asDiagonal();  // eq. 14: J H
  }
  return true;
}

}  // namespace uscal
