#pragma once
// Levenberg-Marquardt refinement of the calibration equations on Ceres (Prager 1998, eq. 5-6),
// with Table 1's unidentifiable parameters held fixed and Prager's column scaling (eq. 14-15:
// H = diag(1 / |j_i|) from the Jacobian at the start, the solver moving H^-1 phi).
#include <string>

#include "core/calibration/calibration_model.h"
#include "core/util/job_control.h"

namespace uscal {

struct RefinementResult {
  ParameterVector phi = ParameterVector::Zero();
  int iterations = 0;        // Levenberg-Marquardt iterations (accepted updates, eq. 6)
  bool converged = false;    // a Ceres tolerance was met
  bool cancelled = false;    // the JobControl asked to stop
  std::string message;       // Ceres's termination message
};

// Eq. 15: h_i = 1 / |j_i| for the free columns of j (1 where a column is zero or fixed).
ParameterVector ColumnScale(const JacobianMatrix& jacobian, const ParameterMask& free);

RefinementResult RefineCalibration(const CalibrationModel& model, const ParameterVector& start,
                                   int max_iterations, const JobControl* control = nullptr);

}  // namespace uscal
