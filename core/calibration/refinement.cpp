#include "core/calibration/refinement.h"

#include <ceres/ceres.h>

#include <memory>
#include <vector>

#include "core/calibration/cost_functions.h"

namespace uscal {
namespace {

// Lets the GUI's cancel button stop the solver between iterations (architecture.md).
class CancelCallback : public ceres::IterationCallback {
 public:
  explicit CancelCallback(const JobControl* control) : control_(control) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    ReportProgress(control_, "refining", summary.iteration, 0);
    return Cancelled(control_) ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }

 private:
  const JobControl* control_;
};

}  // namespace

ParameterVector ColumnScale(const JacobianMatrix& jacobian, const ParameterMask& free) {
  ParameterVector h = ParameterVector::Ones();
  for (int i = 0; i < kNumCalibrationParameters; ++i) {
    const double norm = jacobian.col(i).norm();
    if (free[i] && norm > 0) h[i] = 1 / norm;
  }
  return h;
}

RefinementResult RefineCalibration(const CalibrationModel& model, const ParameterVector& start,
                                   int max_iterations, const JobControl* control) {
  Eigen::VectorXd residuals;
  JacobianMatrix jacobian;
  model.Evaluate(start, &residuals, &jacobian);
  const ParameterVector h = ColumnScale(jacobian, model.identifiable());
  ParameterVector psi = start.cwiseQuotient(h);

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  problem_options.manifold_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  problem.AddResidualBlock(CalibrationCostFunction::Create(&model, h), nullptr, psi.data());
  std::vector<int> fixed;
  for (int i = 0; i < kNumCalibrationParameters; ++i) {
    if (!model.identifiable()[i]) fixed.push_back(i);
  }
  if (!fixed.empty()) {
    problem.SetManifold(psi.data(), new ceres::SubsetManifold(kNumCalibrationParameters, fixed));
  }

  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  // A few hundred to a few thousand rows by at most 14 columns, scaled by eq. 15 so that
  // J^T J is well conditioned: the normal equations lose no digit that matters and cost a
  // third of a QR of the tall J; one thread, since a solve takes well under a millisecond.
  options.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  options.num_threads = 1;
  // The columns are already scaled by eq. 15; Ceres's own Jacobi scaling would redo it.
  options.jacobi_scaling = false;
  options.max_num_iterations = max_iterations;
  // Relative change of the cost: 1e-7 moves the parameters by ~3e-4 of their standard
  // deviation at most, far below what the data can tell.
  options.function_tolerance = 1e-7;
  options.parameter_tolerance = 1e-9;
  options.gradient_tolerance = 1e-14;
  options.minimizer_progress_to_stdout = false;
  options.logging_type = ceres::SILENT;
  CancelCallback callback(control);
  if (control != nullptr) options.callbacks.push_back(&callback);

  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  RefinementResult result;
  result.phi = h.cwiseProduct(psi);
  // Eq. 6 updates phi once per iteration; the steps Ceres rejects while it tunes the damping
  // epsilon are part of choosing epsilon, not iterations.
  result.iterations = summary.num_successful_steps;
  result.converged = summary.termination_type == ceres::CONVERGENCE;
  result.cancelled = summary.termination_type == ceres::USER_FAILURE && Cancelled(control);
  result.message = summary.message;
  return result;
}

}  // namespace uscal
