#include "core/calibration/identifiability.h"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "core/geometry/fixed_angles.h"
#include "core/util/errors.h"

namespace uscal {
namespace {

std::vector<int> FreeParameters(const CalibrationModel& model) {
  std::vector<int> free;
  for (int i = 0; i < kNumCalibrationParameters; ++i) {
    if (model.identifiable()[i]) free.push_back(i);
  }
  return free;
}

Eigen::MatrixXd Columns(const JacobianMatrix& jacobian, const std::vector<int>& columns) {
  Eigen::MatrixXd m(jacobian.rows(), columns.size());
  for (size_t c = 0; c < columns.size(); ++c) m.col(c) = jacobian.col(columns[c]);
  return m;
}

Eigen::MatrixXd ScaledColumns(const JacobianMatrix& jacobian, const std::vector<int>& columns) {
  Eigen::MatrixXd m = Columns(jacobian, columns);
  for (int c = 0; c < m.cols(); ++c) {
    const double norm = m.col(c).norm();
    if (norm > 0) m.col(c) /= norm;  // eq. 15
  }
  return m;
}

double ConditionNumber(const Eigen::MatrixXd& m) {
  if (m.cols() == 0 || m.rows() < m.cols()) return std::numeric_limits<double>::infinity();
  // A parameter the equations do not contain (the plane's x, y, alpha): sigma_min is exactly
  // zero, which the SVD of a square R only approaches to rounding (a tall J's pivoted QR, the
  // SVD's preconditioner, finds it exactly).
  for (int c = 0; c < m.cols(); ++c) {
    if (m.col(c).isZero(0)) return std::numeric_limits<double>::infinity();
  }
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues();
  const double smallest = s[s.size() - 1];
  return smallest > 0 ? s[0] / smallest : std::numeric_limits<double>::infinity();
}

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3g", value);
  return buffer;
}

}  // namespace

JacobianMatrix TriangularFactor(const JacobianMatrix& jacobian) {
  if (jacobian.rows() <= kNumCalibrationParameters) return jacobian;
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(jacobian);
  return qr.matrixQR().topRows<kNumCalibrationParameters>().triangularView<Eigen::Upper>();
}

ConditionNumbers ComputeConditionNumbers(const CalibrationModel& model,
                                         const JacobianMatrix& jacobian) {
  std::vector<int> all(model.num_model_parameters());
  for (int i = 0; i < model.num_model_parameters(); ++i) all[i] = i;
  const std::vector<int> free = FreeParameters(model);
  return {ConditionNumber(Columns(jacobian, all)), ConditionNumber(Columns(jacobian, free)),
          ConditionNumber(ScaledColumns(jacobian, free))};
}

std::vector<int> UnidentifiableParameters(const CalibrationModel& model,
                                          const JacobianMatrix& jacobian, double max_condition) {
  const std::vector<int> free = FreeParameters(model);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(ScaledColumns(jacobian, free), Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  std::vector<char> involved(free.size(), 0);
  for (int k = static_cast<int>(s.size()) - 1; k >= 0; --k) {
    // The smallest direction always counts: it is the one that made kappa too large.
    if (k < s.size() - 1 && s[k] * max_condition > s[0]) break;
    for (size_t i = 0; i < free.size(); ++i) {
      if (std::abs(svd.matrixV()(i, k)) >= 0.3) involved[i] = 1;
    }
  }
  std::vector<int> parameters;
  for (size_t i = 0; i < free.size(); ++i) {
    if (involved[i]) parameters.push_back(free[i]);
  }
  return parameters;
}

namespace {


// One group's coverage (MeasureMotion without the grouping).
MotionCoverage GroupMotion(const std::vector<const CalibrationEquation*>& equations,
                           const Eigen::Matrix3d& probe_rotation, int image_width, int image_height) {
  MotionCoverage coverage;
  // Rotation of each pose relative to the first, as a rotation vector in the Probe frame.
  const Eigen::Matrix3d first = equations.front()->reference_rotation;
  Eigen::MatrixXd rotations(equations.size(), 3);
  Eigen::Vector2d pixel_low = equations.front()->pixel, pixel_high = pixel_low;
  for (size_t i = 0; i < equations.size(); ++i) {
    const Eigen::AngleAxisd relative(first.transpose() * equations[i]->reference_rotation);
    rotations.row(i) = (relative.axis() * relative.angle()).transpose();
    pixel_low = pixel_low.cwiseMin(equations[i]->pixel);
    pixel_high = pixel_high.cwiseMax(equations[i]->pixel);
  }
  // The motion's principal rotation axes, each named after the image axis nearest to it:
  // rounding keeps the names right when the calibration's rotation is a little off.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(rotations, Eigen::ComputeThinV);
  double* range_about[3] = {&coverage.rotation_about_lateral_deg, &coverage.rotation_about_beam_deg,
                            &coverage.rotation_about_elevation_deg};
  bool taken[3] = {false, false, false};
  coverage.axes_turned = 0;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d axis = svd.matrixV().col(k);
    const Eigen::VectorXd along = rotations * axis;
    const double range = Degrees(along.maxCoeff() - along.minCoeff());
    const Eigen::Vector3d in_image = (probe_rotation.transpose() * axis).cwiseAbs();
    int nearest = -1;
    for (int a = 0; a < 3; ++a) {
      if (!taken[a] && (nearest < 0 || in_image[a] > in_image[nearest])) nearest = a;
    }
    taken[nearest] = true;
    *range_about[nearest] = range;
    coverage.axes_turned += range >= kNeededRotationDeg ? 1 : 0;
    coverage.largest_rotation_deg = std::max(coverage.largest_rotation_deg, range);
  }
  if (image_width > 1) coverage.lateral_fraction = (pixel_high.x() - pixel_low.x()) / (image_width - 1);
  if (image_height > 1) coverage.depth_fraction = (pixel_high.y() - pixel_low.y()) / (image_height - 1);
  return coverage;
}

}  // namespace

MotionCoverage MeasureMotion(const CalibrationModel& model, const Eigen::Matrix3d& probe_rotation,
                             int image_width, int image_height, bool axes_known) {
  std::map<int, std::vector<const CalibrationEquation*>> groups;
  for (const CalibrationEquation& e : model.equations()) groups[e.group].push_back(&e);
  MotionCoverage coverage;
  bool first = true;
  for (const auto& [group, equations] : groups) {
    const MotionCoverage g = GroupMotion(equations, probe_rotation, image_width, image_height);
    if (first) {
      coverage = g;
      first = false;
      continue;
    }
    coverage.rotation_about_lateral_deg = std::min(coverage.rotation_about_lateral_deg, g.rotation_about_lateral_deg);
    coverage.rotation_about_beam_deg = std::min(coverage.rotation_about_beam_deg, g.rotation_about_beam_deg);
    coverage.rotation_about_elevation_deg = std::min(coverage.rotation_about_elevation_deg, g.rotation_about_elevation_deg);
    coverage.lateral_fraction = std::min(coverage.lateral_fraction, g.lateral_fraction);
    coverage.depth_fraction = std::min(coverage.depth_fraction, g.depth_fraction);
    coverage.axes_turned = std::min(coverage.axes_turned, g.axes_turned);
    coverage.largest_rotation_deg = std::min(coverage.largest_rotation_deg, g.largest_rotation_deg);
  }
  coverage.axes_known = axes_known;
  return coverage;
}

constexpr double kSmallFraction = 0.25;

namespace {

// The range needed beside the range measured (issue 18): the sweep's (kNeededRotationDeg,
// about two of the three axes) or the caller's need, and what the paper's protocols used
// (Prager 1998, Table 2: tilts of 19 to 69 degrees, twists of about 90).
std::string RangeNeeded(double needed_deg) {
  return "; at least " +
         (needed_deg > 0 ? Number(needed_deg) + " are needed"
                         : Number(kNeededRotationDeg) +
                               " are needed about two of the three axes (simulator sweep)") +
         ", and the protocols of Prager et al. 1998 (Table 2) turned the probe by 19 to 90";
}

}  // namespace

std::string MotionAdviceFor(ProbeMotion motion, const MotionCoverage& c, double needed_deg) {
  const std::string needed = RangeNeeded(needed_deg);
  switch (motion) {
    case ProbeMotion::kTilt:
      return "tilt the probe about its long axis, fanning the scan plane forwards and "
             "backwards (tilt range was " + Number(c.rotation_about_lateral_deg) + " degrees" +
             needed + ")";
    case ProbeMotion::kRock:
      return "rock the probe from side to side within the scan plane (rocking range was " +
             Number(c.rotation_about_elevation_deg) + " degrees" + needed + ")";
    case ProbeMotion::kTwist:
      return "rotate the probe about the beam axis (twist) (twist range was " +
             Number(c.rotation_about_beam_deg) + " degrees" + needed + ")";
    case ProbeMotion::kDepth:
      return "scan from more depths, so the target appears near the top and near the "
             "bottom of the image";
    case ProbeMotion::kLateral:
      return "move the probe sideways, so the target appears near both sides of the image";
  }
  return "";
}

std::vector<std::string> MotionAdvice(const MotionCoverage& c) {
  std::vector<std::string> advice;
  if (!c.axes_known && c.axes_turned == 1) {
    // Which image axis it was is not known; a single axis is nearly always the twist or
    // the turn about the vertical, so what is missing is tilt.
    advice.push_back("the probe turned about one axis only (range " + Number(c.largest_rotation_deg) +
                     " degrees" + RangeNeeded(0) +
                     "): also tilt the probe about its long axis and rock it from side to side");
  } else if (c.axes_turned < 2) {
    // Two axes that turned enough determine the calibration: name the others only when
    // fewer did.
    if (c.rotation_about_lateral_deg < kNeededRotationDeg) {
      advice.push_back(MotionAdviceFor(ProbeMotion::kTilt, c));
    }
    if (c.rotation_about_elevation_deg < kNeededRotationDeg) {
      advice.push_back(MotionAdviceFor(ProbeMotion::kRock, c));
    }
    if (c.rotation_about_beam_deg < kNeededRotationDeg) {
      advice.push_back(MotionAdviceFor(ProbeMotion::kTwist, c));
    }
  }
  if (c.depth_fraction > 0 && c.depth_fraction < kSmallFraction) {
    advice.push_back(MotionAdviceFor(ProbeMotion::kDepth, c));
  }
  if (c.lateral_fraction > 0 && c.lateral_fraction < kSmallFraction) {
    advice.push_back(MotionAdviceFor(ProbeMotion::kLateral, c));
  }
  return advice;
}

std::string IdentifiabilityProblem(const CalibrationModel& model, const JacobianMatrix& jacobian,
                                   const ConditionNumbers& condition, double max_condition,
                                   double warn_condition, const MotionCoverage& coverage) {
  const std::vector<std::string> advice = MotionAdvice(coverage);
  // Between the two thresholds, a motion that missed a rotation is what made kappa large
  // (the tracker's noise alone then separates the parameters).
  if (condition.scaled <= max_condition && (condition.scaled <= warn_condition || advice.empty())) return "";
  max_condition = std::min(max_condition, warn_condition);
  std::string names;
  for (int p : UnidentifiableParameters(model, jacobian, max_condition)) {
    names += (names.empty() ? "" : ", ") + std::string(CalibrationParameterName(p));
  }
  std::string text = "the data cannot determine " + names + " (scaled condition number " +
                     Number(condition.scaled) + ", above " + Number(max_condition) +
                     "): the probe motion did not exercise every degree of freedom; ";
  if (advice.empty()) {
    text += "scan the phantom from more directions, tilting and twisting the probe";
  } else {
    for (size_t i = 0; i < advice.size(); ++i) text += (i > 0 ? "; " : "") + advice[i];
  }
  return text;
}

std::optional<ScoreMatrix> FrameClusteredScores(const Eigen::VectorXd& residuals,
                                                const JacobianMatrix& jacobian,
                                                const std::vector<int>& frame_of_row,
                                                int free_parameters) {
  std::map<int, ParameterVector> scores;
  for (int row = 0; row < residuals.size(); ++row) {
    auto [it, inserted] = scores.try_emplace(frame_of_row[row], ParameterVector::Zero());
    it->second += jacobian.row(row).transpose() * residuals[row];
  }
  ScoreMatrix sum = ScoreMatrix::Zero();
  for (const auto& [frame, g] : scores) sum += g * g.transpose();
  const double frames = static_cast<double>(scores.size());
  const double rows = static_cast<double>(residuals.size());
  if (frames < 2 || rows <= free_parameters) return std::nullopt;
  return sum * (frames / (frames - 1)) * ((rows - 1) / (rows - free_parameters));
}

CalibrationUncertainty ComputeUncertainty(const CalibrationModel& model,
                                          const ParameterVector& phi,
                                          const Eigen::VectorXd& residuals,
                                          const JacobianMatrix& jacobian,
                                          const Eigen::Vector2d& corner,
                                          const ScoreMatrix* frame_scores) {
  CalibrationUncertainty u;
  u.free_parameters = FreeParameters(model);
  const int p = static_cast<int>(u.free_parameters.size());
  const int m = static_cast<int>(residuals.size());
  Eigen::MatrixXd j = Columns(jacobian, u.free_parameters);
  Eigen::VectorXd scale(p);
  for (int c = 0; c < p; ++c) {
    const double norm = j.col(c).norm();
    scale[c] = norm > 0 ? 1 / norm : 1;
  }
  j = j * scale.asDiagonal();  // inverted in the scaled space, where it is well conditioned
  const double variance = m > p ? residuals.squaredNorm() / (m - p) : 0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(j, Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  Eigen::VectorXd inverse_squares(p);
  for (int k = 0; k < p; ++k) inverse_squares[k] = s[k] > s[0] * 1e-12 ? 1 / (s[k] * s[k]) : 0;
  // (J^T J)^-1 in the scaled space.
  const Eigen::MatrixXd bread =
      svd.matrixV() * inverse_squares.asDiagonal() * svd.matrixV().transpose();
  Eigen::MatrixXd scaled_covariance = variance * bread;
  if (frame_scores != nullptr) {
    Eigen::MatrixXd meat(p, p);
    for (int a = 0; a < p; ++a) {
      for (int b = 0; b < p; ++b) {
        meat(a, b) = (*frame_scores)(u.free_parameters[a], u.free_parameters[b]) * scale[a] *
                     scale[b];
      }
    }
    scaled_covariance = bread * meat * bread;
  }
  u.covariance = scale.asDiagonal() * scaled_covariance * scale.asDiagonal();
  for (int c = 0; c < p; ++c) u.standard_deviation[u.free_parameters[c]] = std::sqrt(u.covariance(c, c));

  // d corner_in_probe / d phi for the probe parameters (the same chain as the equations).
  Eigen::Matrix3d delta;
  std::array<Eigen::Matrix3d, 3> d;
  FixedAnglesRotationAndDerivatives(phi[kProbeAlpha], phi[kProbeBeta], phi[kProbeGamma], &delta, &d);
  const Eigen::Matrix3d rotation = delta * model.probe_rotation_base();
  const Eigen::Vector3d in_plane(phi[kSx] * corner.x(), phi[kSy] * corner.y(), 0);
  Eigen::Matrix<double, 3, kNumCalibrationParameters> dc =
      Eigen::Matrix<double, 3, kNumCalibrationParameters>::Zero();
  dc.col(kSx) = rotation.col(0) * corner.x();
  dc.col(kSy) = rotation.col(1) * corner.y();
  dc.middleCols<3>(kProbeX).setIdentity();
  for (int k = 0; k < 3; ++k) dc.col(kProbeAlpha + k) = d[k] * model.probe_rotation_base() * in_plane;
  Eigen::MatrixXd dc_free(3, p);
  for (int c = 0; c < p; ++c) dc_free.col(c) = dc.col(u.free_parameters[c]);
  u.point_covariance = dc_free * u.covariance * dc_free.transpose();
  u.point_precision_mm = std::sqrt(std::max(0.0, u.point_covariance.trace()));
  return u;
}

}  // namespace uscal
