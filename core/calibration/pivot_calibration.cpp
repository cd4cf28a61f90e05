#include "core/calibration/pivot_calibration.h"

#include <Eigen/SVD>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

#include "core/calibration/observations.h"
#include "core/util/errors.h"
#include "core/util/json_number.h"

namespace uscal {
namespace {

double ConditionOfPivotSystem(const std::vector<Eigen::Matrix4d>& poses) {
  Eigen::MatrixXd a(3 * poses.size(), 6);
  for (size_t i = 0; i < poses.size(); ++i) {
    a.block<3, 3>(3 * i, 0) = poses[i].topLeftCorner<3, 3>();
    a.block<3, 3>(3 * i, 3) = -Eigen::Matrix3d::Identity();
  }
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(a).singularValues();
  return s[5] > 0 ? s[0] / s[5] : INFINITY;
}

std::string Vector(const Eigen::Vector3d& v, int decimals) {
  char buffer[128];
  std::snprintf(buffer, sizeof(buffer), "(%.*f, %.*f, %.*f)", decimals, v.x(), decimals, v.y(), decimals, v.z());
  return buffer;
}

}  // namespace

const char* PivotSolverName(PivotSolver solver) {
  return solver == PivotSolver::kAlgebraic ? "algebraic" : "iterative";
}

bool PivotOptions::IsValid(std::string* why) const {
  if (use_ransac && !ransac.IsValid(why)) return *why = "ransac: " + *why, false;
  if (max_iterations < 1) return *why = "max_iterations must be >= 1", false;
  if (!(tolerance_mm > 0)) return *why = "tolerance_mm must be > 0", false;
  if (!(max_condition > 1)) return *why = "max_condition must be > 1", false;
  return true;
}

PivotReport CalibratePivot(const std::vector<Eigen::Matrix4d>& all_poses, const PivotOptions& options,
                           const std::string& source) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("pivot options: " + why);
  for (size_t i = 0; i < all_poses.size(); ++i) CheckRigid(all_poses[i], source, static_cast<int>(i) + 1, "ToolToTracker");
  if (all_poses.size() < 3) {
    throw UnidentifiableError(std::to_string(all_poses.size()) +
                              " poses cannot determine a pivot: record 3 or more (Detmer et al. 1994 used 33 to 41)");
  }
  PivotReport report;
  report.solver = options.solver;
  report.inlier_mask.assign(all_poses.size(), 1);
  if (options.use_ransac) {
    const auto ransac = Ransac<PivotEstimator>(options.ransac).Estimate(all_poses);
    if (!ransac.success) {
      throw UnidentifiableError("RANSAC found no consistent set of poses within " +
                                std::to_string(options.ransac.max_error) + " mm");
    }
    report.inlier_mask = ransac.inlier_mask;
  }
  std::vector<Eigen::Matrix4d> poses;
  for (size_t i = 0; i < all_poses.size(); ++i) {
    if (report.inlier_mask[i]) poses.push_back(all_poses[i]);
  }
  report.poses_used = static_cast<int>(poses.size());
  report.poses_rejected = static_cast<int>(all_poses.size() - poses.size());
  report.condition_number = ConditionOfPivotSystem(poses);
  if (!(report.condition_number <= options.max_condition)) {
    throw UnidentifiableError("the poses do not determine the tip (condition number " +
                              std::to_string(report.condition_number) +
                              "): pivot the tool about two different axes, tilting it in every direction "
                              "around the fixed point");
  }
  PivotModel model;
  if (options.solver == PivotSolver::kAlgebraic) {
    const std::vector<PivotModel> models = PivotEstimator().Estimate(poses);
    if (models.empty()) throw UnidentifiableError("the poses do not determine the tip: pivot the tool about two axes");
    model = models.front();
    report.iterations = 1;
  } else {
    const PivotIterationResult result =
        SolvePivotIteratively(poses, Eigen::Vector3d::Zero(), options.max_iterations, options.tolerance_mm);
    model = result.model;
    report.iterations = result.iterations;
    if (!result.converged) report.warnings.push_back("the iteration stopped before converging");
  }
  report.tip_in_tool = model.tip_in_tool;
  report.pivot_in_tracker = model.pivot_in_tracker;

  // Detmer 1994's statistics of the scatter around the mean.
  const int n = static_cast<int>(poses.size());
  Eigen::MatrixXd deviations(n, 3);
  for (int i = 0; i < n; ++i) {
    deviations.row(i) = (poses[i].topLeftCorner<3, 3>() * model.tip_in_tool + poses[i].topRightCorner<3, 1>() -
                         model.pivot_in_tracker).transpose();
  }
  report.rms_mm = std::sqrt(deviations.rowwise().squaredNorm().mean());
  const Eigen::RowVector3d mean = deviations.colwise().mean();
  const Eigen::MatrixXd centred = deviations.rowwise() - mean;
  const Eigen::Matrix3d covariance = centred.transpose() * centred / std::max(1, n - 1);
  report.standard_deviation_mm = covariance.diagonal().cwiseSqrt();
  report.range_mm = (deviations.colwise().maxCoeff() - deviations.colwise().minCoeff()).transpose();
  report.rms_uncertainty_mm = report.standard_deviation_mm.norm();
  const auto correlation = [&](int a, int b) {
    const double d = report.standard_deviation_mm[a] * report.standard_deviation_mm[b];
    return d > 0 ? covariance(a, b) / d : 0.0;
  };
  report.correlation = Eigen::Vector3d(correlation(0, 1), correlation(0, 2), correlation(1, 2));
  return report;
}

std::string PivotReport::BriefReport() const {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), "pivot (%s): tip_in_tool %s mm, RMS %.3f mm, %d of %d poses used",
                PivotSolverName(solver), Vector(tip_in_tool, 3).c_str(), rms_mm, poses_used,
                poses_used + poses_rejected);
  return buffer;
}

std::string PivotReport::FullReport() const {
  std::string text = std::string("Pivot calibration (Detmer et al. 1994, App. eq. 1-6), solver ") + PivotSolverName(solver) + "\n";
  text += "tip_in_tool:      " + Vector(tip_in_tool, 4) + " mm\n";
  text += "pivot_in_tracker: " + Vector(pivot_in_tracker, 4) + " mm\n";
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), "RMS distance from the pivot: %.4f mm\n", rms_mm);
  text += buffer;
  text += "Standard deviation per axis: " + Vector(standard_deviation_mm, 4) + " mm\n";
  text += "Range per axis: " + Vector(range_mm, 4) + " mm\n";
  std::snprintf(buffer, sizeof(buffer),
                "RMS location uncertainty (vector sum): %.4f mm\nCorrelations x-y, x-z, y-z: %.3f, %.3f, %.3f\n"
                "Condition number: %.3g; iterations: %d; poses used %d, rejected %d\n",
                rms_uncertainty_mm, correlation.x(), correlation.y(), correlation.z(), condition_number,
                iterations, poses_used, poses_rejected);
  text += buffer;
  if (warnings.empty()) text += "Warnings: none\n";
  for (const std::string& w : warnings) text += "Warning: " + w + "\n";
  return text;
}

std::string PivotReport::ToJson() const {
  nlohmann::json j;
  j["tip_in_tool"] = {tip_in_tool.x(), tip_in_tool.y(), tip_in_tool.z()};
  j["pivot_in_tracker"] = {pivot_in_tracker.x(), pivot_in_tracker.y(), pivot_in_tracker.z()};
  j["rms_mm"] = rms_mm;
  j["solver"] = PivotSolverName(solver);
  j["standard_deviation_mm"] = {standard_deviation_mm.x(), standard_deviation_mm.y(), standard_deviation_mm.z()};
  j["range_mm"] = {range_mm.x(), range_mm.y(), range_mm.z()};
  j["rms_uncertainty_mm"] = rms_uncertainty_mm;
  j["correlation"] = {{"xy", correlation.x()}, {"xz", correlation.y()}, {"yz", correlation.z()}};
  j["condition_number"] = NumberOrInf(condition_number);
  j["iterations"] = iterations;
  j["poses_used"] = poses_used;
  j["poses_rejected"] = poses_rejected;
  j["warnings"] = warnings;
  return j.dump(2) + "\n";
}

}  // namespace uscal
