#include "core/calibration/calibrate.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <random>
#include <numeric>
#include <cmath>
#include <functional>
#include <set>

#include "core/calibration/calibration_model.h"
#include "core/calibration/detmer_solver.h"
#include "core/calibration/identifiability.h"
#include "core/calibration/plane_estimator.h"
#include "core/calibration/point_target_estimator.h"
#include "core/calibration/pointer_estimator.h"
#include "core/calibration/refinement.h"
#include "core/calibration/wire_phantom_estimator.h"
#include "core/robust/ransac.h"
#include "core/util/errors.h"

namespace uscal {
namespace {

// RANSAC sample sizes, about twice each closed form's minimum (see RansacOptions::sample_size):
// measured on simulated scans at the default noise, the minimal samples' hypotheses were
// too far from the truth to gather their consensus within a few millimetres.
constexpr int kPointTargetSample = 8;   // minimum 4
constexpr int kPointerSample = 6;       // minimum 3
constexpr int kWireSample = 10;         // minimum 5
constexpr int kPlaneSample = 10;        // minimum 7

constexpr ParameterMask kProbeOnly = {true, true, true, true, true, true, true, true,
                                      false, false, false, false, false, false};

// Prager 1998, Table 1.
ParameterMask IdentifiableParameters(CalibrationMethod method, bool has_phantom_pose) {
  ParameterMask mask = kProbeOnly;
  if (!has_phantom_pose) return mask;
  switch (method) {
    case CalibrationMethod::kPointTarget:  // the target's position; any orientation fits
      mask[kPhantomX] = mask[kPhantomY] = mask[kPhantomZ] = true;
      break;
    case CalibrationMethod::kPlane:  // height and tilt of the plane; not x, y, alpha
      mask[kPhantomZ] = mask[kPhantomBeta] = mask[kPhantomGamma] = true;
      break;
    case CalibrationMethod::kWirePhantom:
      for (int i = kPhantomX; i < kNumCalibrationParameters; ++i) mask[i] = true;
      break;
    case CalibrationMethod::kPointer: break;
  }
  return mask;
}

// What a method hands the shared pipeline.
struct Problem {
  CalibrationMethod method = CalibrationMethod::kPointTarget;
  std::vector<CalibrationEquation> equations;  // of every observation; datum = its index
  bool has_phantom_pose = false;
  bool reference_is_phantom_sensor = false;
  CalibrationState start;
  std::vector<char> inliers;  // per observation
  std::vector<int> frames;    // per observation
  // Detmer's solver on the consensus set, from the start (point target only).
  std::function<std::pair<CalibrationState, int>(const std::vector<char>&, const CalibrationState&)> detmer;
};

CalibrationEquation PointEquation(int datum, const TrackedPoint& p, const Eigen::Matrix4d& reference_from_probe) {
  CalibrationEquation e;
  e.datum = datum;
  e.pixel = Eigen::Vector2d(p.u, p.v);
  e.reference_rotation = reference_from_probe.topLeftCorner<3, 3>();
  e.reference_translation = reference_from_probe.topRightCorner<3, 1>();
  return e;
}

std::vector<int> FramesOf(const TrackedPoints& points) {
  std::vector<int> frames;
  for (size_t i = 0; i < points.size(); ++i) frames.push_back(points[i].frame >= 0 ? points[i].frame : static_cast<int>(i));
  return frames;
}

// True when every row carries PhantomToTracker, false when none does.
bool PhantomSensorOnEveryRow(const TrackedPoints& points, const std::string& source) {
  size_t with = 0;
  for (const TrackedPoint& p : points) with += p.tracker_from_phantom ? 1 : 0;
  if (with != 0 && with != points.size()) {
    ThrowInputError(source, 0, std::to_string(with) + " of " + std::to_string(points.size()) +
                                   " rows have PhantomToTracker: give it on every row or on none");
  }
  return with != 0 && with == points.size();
}

void RequireCount(size_t have, size_t need, const std::string& what, const std::string& method) {
  if (have < need) {
    throw UnidentifiableError(std::to_string(have) + " " + what + " cannot determine the " + method +
                              " calibration: at least " + std::to_string(need) + " are needed; " +
                              "record more frames");
  }
}

[[noreturn]] void ThrowNoClosedForm(const std::string& method) {
  throw UnidentifiableError("the " + method + " equations have no unique solution (the closed form is rank "
                            "deficient): the probe motion did not exercise every degree of freedom; tilt the probe "
                            "about its long axis, rock it in the scan plane, twist it about the beam axis and "
                            "scan from more depths");
}

// Without RANSAC, the closed form on all the data is one start among several for the point
// and wire methods: closed forms on random subsets of the observations give further starts,
// and the one with the smallest sum of squared residuals on all the data is refined. Seeded,
// so reproducible. The plane's closed form needs none: it minimises over the plane's normal
// on a grid of the hemisphere (plane_estimator.h), and the subsets' starts and three
// Levenberg-Marquardt runs it replaced still ended 69 and 107 mm off on 2 of 100 single-wall
// seeds, a local minimum the lift's start led into.
constexpr int kSubsetStarts = 20;
constexpr int kNoSubsetStarts = 0;

template <typename Estimator>
typename Estimator::Model BestStart(const Estimator& estimator, const std::vector<typename Estimator::Datum>& data,
                                    uint64_t seed, int sample_size, int subset_starts, const std::string& method) {
  std::vector<typename Estimator::Model> starts = estimator.Estimate(data);
  if (starts.empty()) ThrowNoClosedForm(method);
  std::mt19937_64 rng(seed);
  std::vector<size_t> order(data.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<typename Estimator::Datum> subset(sample_size);
  for (int k = 0; k < subset_starts && data.size() > 2 * static_cast<size_t>(sample_size); ++k) {
    std::shuffle(order.begin(), order.end(), rng);
    for (int i = 0; i < sample_size; ++i) subset[i] = data[order[i]];
    for (auto& model : estimator.Estimate(subset)) starts.push_back(std::move(model));
  }
  std::vector<double> residuals;
  double best_cost = std::numeric_limits<double>::infinity();
  size_t best = 0;
  for (size_t i = 0; i < starts.size(); ++i) {
    estimator.Residuals(data, starts[i], &residuals);
    double sum = 0;
    for (double r : residuals) sum += r * r;
    if (sum < best_cost) best_cost = sum, best = i;
  }
  return starts[best];
}

// Yaniv 2011's RANSAC recipe: a hypothesis from a small sample, the agreement test, then the
// least-squares estimate (the same closed form) on the consensus set, repeated until the
// consensus set stops changing (Chum's locally optimised RANSAC): a hypothesis from a few
// noisy points is only near the truth, and its refit on the consensus is much nearer.
template <typename Estimator>
typename Estimator::Model ClosedFormStart(const Estimator& estimator,
                                          const std::vector<typename Estimator::Datum>& data,
                                          const CalibrationOptions& options, int default_sample_size,
                                          int subset_starts, const std::string& method,
                                          std::vector<char>* inliers) {
  if (!options.use_ransac) {
    inliers->assign(data.size(), 1);
    return BestStart(estimator, data, options.ransac.seed, default_sample_size, subset_starts, method);
  }
  RansacOptions ransac = options.ransac;
  if (ransac.sample_size == 0) ransac.sample_size = default_sample_size;
  const auto report = Ransac<Estimator>(ransac, estimator).Estimate(data);
  if (!report.success) {
    throw UnidentifiableError("RANSAC found no consistent set of " + method + " observations within " +
                              std::to_string(options.ransac.max_error) + " mm");
  }
  *inliers = report.inlier_mask;
  typename Estimator::Model model = report.model;
  std::vector<double> residuals;
  for (int round = 0; round < 10; ++round) {
    std::vector<typename Estimator::Datum> consensus;
    for (size_t i = 0; i < data.size(); ++i) {
      if ((*inliers)[i]) consensus.push_back(data[i]);
    }
    const auto refit = estimator.Estimate(consensus);
    if (refit.empty()) break;
    estimator.Residuals(data, refit.front(), &residuals);
    std::vector<char> next(data.size());
    for (size_t i = 0; i < data.size(); ++i) next[i] = residuals[i] <= options.ransac.max_error;
    // Kept only while the consensus grows: a closed form on many noisy data can be further
    // off than the hypothesis was (the lift's bias on a narrow motion).
    if (std::count(next.begin(), next.end(), 1) <= std::count(inliers->begin(), inliers->end(), 1)) {
      if (round == 0) model = refit.front();  // the least-squares estimate on the consensus set
      break;
    }
    model = refit.front();
    *inliers = next;
  }
  return model;
}

// Standard deviations of the canonical angles, from those of the rotation correction
// (R = R(delta) R_base at delta = 0) through the derivative of the angle extraction.
FixedAngles AngleStandardDeviations(const Eigen::Matrix3d& base, const CalibrationUncertainty& u) {
  std::vector<int> position(kNumCalibrationParameters, -1);
  for (size_t c = 0; c < u.free_parameters.size(); ++c) position[u.free_parameters[c]] = static_cast<int>(c);
  Eigen::Matrix3d covariance;
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) covariance(a, b) = u.covariance(position[kProbeAlpha + a], position[kProbeAlpha + b]);
  }
  const auto angles = [&](const Eigen::Vector3d& delta) {
    Eigen::Matrix3d r;
    FixedAnglesRotationAndDerivatives(delta[0], delta[1], delta[2], &r, nullptr);
    const FixedAngles f = FixedAnglesFromRotation(r * base);
    return Eigen::Vector3d(f.alpha, f.beta, f.gamma);
  };
  constexpr double kStep = 1e-6;
  Eigen::Matrix3d g;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d step = Eigen::Vector3d::Unit(k) * kStep;
    const Eigen::Vector3d difference = angles(step) - angles(-step);
    for (int a = 0; a < 3; ++a) g(a, k) = WrapAngle(difference[a]) / (2 * kStep);
  }
  const Eigen::Matrix3d c = g * covariance * g.transpose();
  return FixedAngles{std::sqrt(std::max(0.0, c(0, 0))), std::sqrt(std::max(0.0, c(1, 1))),
                     std::sqrt(std::max(0.0, c(2, 2)))};
}

Eigen::Vector2d Corner(const std::vector<CalibrationEquation>& equations, const CalibrationOptions& options,
                       std::vector<std::string>* warnings) {
  if (options.image_width > 0 && options.image_height > 0) {
    return Eigen::Vector2d(options.image_width - 1, options.image_height - 1);
  }
  Eigen::Vector2d corner = Eigen::Vector2d::Zero();
  for (const CalibrationEquation& e : equations) corner = corner.cwiseMax(e.pixel);
  warnings->push_back("image size unknown: the corner whose precision is predicted is the largest (u, v) observed");
  return corner;
}

std::vector<CalibrationEquation> ConsensusEquations(const Problem& problem) {
  std::vector<CalibrationEquation> consensus;
  for (const CalibrationEquation& e : problem.equations) {
    if (problem.inliers[e.datum]) consensus.push_back(e);
  }
  return consensus;
}

// Each observation's largest distance of its equations.
std::vector<double> Worst(const Problem& problem, const std::vector<double>& distances) {
  std::vector<double> residuals(problem.frames.size(), 0.0);
  for (size_t k = 0; k < problem.equations.size(); ++k) {
    double& r = residuals[problem.equations[k].datum];
    r = std::max(r, distances[k]);
  }
  return residuals;
}

// Each observation's residual at `state`: the largest distance (mm) of its equations.
// With the near-edge echo, its half-width is the one estimated on the consensus
// (`consensus`), not on every observation (a gross outlier would move it).
std::vector<double> ObservationResiduals(const Problem& problem, const ParameterMask& identifiable,
                                         const CalibrationState& state,
                                         const CalibrationModel& consensus) {
  CalibrationModel everything(problem.equations, problem.has_phantom_pose, identifiable);
  const ParameterVector phi = everything.Rebase(state);
  if (!consensus.near_edge_echo()) return Worst(problem, everything.EquationDistances(phi));
  CalibrationModel at_state = consensus;
  const double h = at_state.NearEdgeEchoAt(at_state.Rebase(state)).half_width_mm;
  return Worst(problem, everything.EquationDistances(phi, h));
}

// With RANSAC, the consensus set was chosen by the closed form's residuals, and a closed
// form on noisy data can be millimetres off: it misses inliers and keeps outliers. The
// refined solution classifies every observation again with the same threshold, and LM
// runs again on the new set, until the set stops changing (Yaniv 2011's RANSAC recipe with
// the least-squares estimate of its last step being the LM solution).
// The agreement test of those rounds is also never looser than three standard deviations of
// the refined residuals: a gross error that happens to fall within the user's threshold
// biases the solution without showing in the predicted precision.
constexpr int kMaxReclassifications = 5;
constexpr double kAgreementSigmas = 3.0;

double ConsensusRms(const CalibrationModel& model, const ParameterVector& phi) {
  Eigen::VectorXd residuals;
  model.Evaluate(phi, &residuals, nullptr);
  return residuals.size() > 0 ? std::sqrt(residuals.squaredNorm() / residuals.size()) : 0.0;
}

CalibrationReport SolveProblem(Problem problem, const CalibrationOptions& options, const JobControl* control) {
  const ParameterMask identifiable = IdentifiableParameters(problem.method, problem.has_phantom_pose);
  const bool near_edge_echo = (options.near_edge_echo || options.near_edge_half_width_mm) &&
                              problem.method == CalibrationMethod::kPlane;
  const auto consensus_model = [&] {
    return CalibrationModel(ConsensusEquations(problem), problem.has_phantom_pose, identifiable,
                            near_edge_echo, options.near_edge_half_width_mm);
  };
  CalibrationModel model = consensus_model();

  CalibrationReport report;
  report.method = options.phantom_name.empty() ? MethodName(problem.method) : options.phantom_name;
  report.equations = problem.method;
  report.solver = options.solver;
  report.has_phantom_pose = problem.has_phantom_pose;
  report.reference_is_phantom_sensor = problem.reference_is_phantom_sensor;

  CalibrationState state = problem.start;
  if (options.warm_start &&
      ConsensusRms(model, model.Rebase(*options.warm_start)) < ConsensusRms(model, model.Rebase(state))) {
    state = *options.warm_start;
  }
  ParameterVector phi = model.Rebase(state);
  if (options.solver == CalibrationSolver::kLevenbergMarquardt) {
    ReportProgress(control, "refining", 0, 0);
    RefinementResult refined = RefineCalibration(model, phi, options.max_iterations, control);
    state = model.StateAt(refined.phi);
    report.iterations = refined.iterations;
    for (int round = 0; options.use_ransac && refined.converged && round < kMaxReclassifications; ++round) {
      const double threshold = std::min(options.ransac.max_error, kAgreementSigmas * ConsensusRms(model, refined.phi));
      std::vector<char> next;
      for (double r : ObservationResiduals(problem, identifiable, state, model)) {
        next.push_back(r <= threshold);
      }
      if (next == problem.inliers || std::count(next.begin(), next.end(), 1) == 0) break;
      problem.inliers = next;
      model = consensus_model();
      refined = RefineCalibration(model, model.Rebase(state), options.max_iterations, control);
      state = model.StateAt(refined.phi);
      ++report.reclassification_rounds;
      report.reclassification_iterations += refined.iterations;
    }
    report.converged = refined.converged;
    report.cancelled = refined.cancelled;
    if (!refined.converged && !refined.cancelled) {
      report.warnings.push_back("Levenberg-Marquardt stopped before converging: " + refined.message);
    }
  } else if (options.solver == CalibrationSolver::kDetmer) {
    ReportProgress(control, "refining", 0, 0);
    const auto [solved, iterations] = problem.detmer(problem.inliers, state);
    state = solved;
    report.iterations = iterations;
    report.converged = iterations < options.detmer_max_iterations;
    if (!report.converged) report.warnings.push_back("Detmer's iteration stopped before converging");
  }
  if (report.cancelled) {
    report.warnings.push_back("cancelled");
    return report;
  }

  // At the solution (angles zero about it): Table 7, identifiability, covariance.
  phi = model.Rebase(state);
  Eigen::VectorXd residuals;
  JacobianMatrix jacobian;
  model.Evaluate(phi, &residuals, &jacobian);
  std::vector<int> frame_of_row;
  for (const CalibrationEquation& e : model.equations()) {
    frame_of_row.insert(frame_of_row.end(), e.rows, problem.frames[e.datum]);
  }
  const std::optional<ScoreMatrix> frame_scores =
      FrameClusteredScores(residuals, jacobian, frame_of_row, model.num_free_parameters());
  jacobian = TriangularFactor(jacobian);  // the same J^T J; the SVDs below are then 14 x 14
  report.condition_numbers = ComputeConditionNumbers(model, jacobian);
  // The image axes are known only when the calibration's rotation is among what the data
  // determine.
  bool axes_known = true;
  if (report.condition_numbers.scaled > options.warn_scaled_condition) {
    for (int p : UnidentifiableParameters(model, jacobian, options.warn_scaled_condition)) {
      axes_known = axes_known && !(p >= kProbeAlpha && p <= kProbeGamma);
    }
  }
  const MotionCoverage coverage = MeasureMotion(model, state.probe_from_image.rotation(), options.image_width,
                                                options.image_height, axes_known);
  report.coverage = coverage;
  report.unidentifiable = IdentifiabilityProblem(model, jacobian, report.condition_numbers,
                                                 options.max_scaled_condition,
                                                 options.warn_scaled_condition, coverage);
  if (!report.unidentifiable.empty() && !options.report_unidentifiable) {
    throw UnidentifiableError(report.unidentifiable);
  }
  if (report.condition_numbers.scaled > options.warn_scaled_condition) {
    std::string text = "the scaled condition number is above " + std::to_string(static_cast<int>(options.warn_scaled_condition)) +
                       ": some parameters are poorly determined";
    for (const std::string& advice : MotionAdvice(coverage)) text += "; " + advice;
    report.warnings.push_back(text);
  }
  report.corner = Corner(model.equations(), options, &report.warnings);
  const CalibrationUncertainty uncertainty =
      ComputeUncertainty(model, phi, residuals, jacobian, report.corner,
                         options.frame_clustered_covariance && frame_scores ? &*frame_scores
                                                                            : nullptr);

  report.probe_from_image = state.probe_from_image;
  report.canonical = state.probe_from_image.Parameters();
  report.phantom_from_reference = state.phantom_from_reference;
  const ParameterVector& sd = uncertainty.standard_deviation;
  report.parameter_std.sx = sd[kSx];
  report.parameter_std.sy = sd[kSy];
  report.parameter_std.x = sd[kProbeX];
  report.parameter_std.y = sd[kProbeY];
  report.parameter_std.z = sd[kProbeZ];
  report.parameter_std.angles = AngleStandardDeviations(model.probe_rotation_base(), uncertainty);
  for (int k = 0; k < 6; ++k) {
    report.phantom_parameter_std[k] = sd[kPhantomX + k];
    if (identifiable[kPhantomX + k]) report.identifiable_phantom_parameters.push_back(CalibrationParameterName(kPhantomX + k));
  }
  report.corner_precision_mm = uncertainty.point_precision_mm;
  report.num_equations = model.num_residuals();
  report.rms_mm = model.num_residuals() > 0 ? std::sqrt(residuals.squaredNorm() / model.num_residuals()) : 0;

  // Every observation's distance, outliers included (for plots and the GUI).
  if (near_edge_echo) {
    const CalibrationModel::EchoOffset echo = model.NearEdgeEchoAt(phi);
    report.near_edge_echo = true;
    report.echo_half_width_mm = echo.half_width_mm;
    report.echo_half_width_std_mm = echo.standard_deviation_mm;
  }
  const std::vector<double> residual_mm = ObservationResiduals(problem, identifiable, state, model);
  report.inlier_mask = problem.inliers;
  report.residuals.resize(problem.frames.size());
  for (size_t i = 0; i < problem.frames.size(); ++i) {
    report.residuals[i].frame = problem.frames[i];
    report.residuals[i].inlier = problem.inliers[i] != 0;
    report.residuals[i].residual_mm = residual_mm[i];
  }
  std::set<int> used, seen;
  for (size_t i = 0; i < problem.frames.size(); ++i) {
    seen.insert(problem.frames[i]);
    if (problem.inliers[i]) used.insert(problem.frames[i]);
  }
  report.frames_used = static_cast<int>(used.size());
  report.frames_rejected = static_cast<int>(seen.size() - used.size());
  return report;
}

CalibrationState PlaneState(const PlaneModel& plane) {
  CalibrationState state;
  state.probe_from_image = plane.probe_from_image;
  // A Phantom frame whose z axis is the plane's normal: rows 0, 1 complete it to a rotation.
  const Eigen::Vector3d n = plane.normal_in_reference;
  Eigen::Matrix3d rotation;
  rotation.row(2) = n.transpose();
  rotation.row(0) = n.unitOrthogonal().transpose();
  rotation.row(1) = n.cross(n.unitOrthogonal()).transpose();
  state.phantom_from_reference.topLeftCorner<3, 3>() = rotation;
  state.phantom_from_reference(2, 3) = plane.distance;
  return state;
}

CalibrationOptions WithMethod(const CalibrationOptions& options, CalibrationMethod method) {
  CalibrationOptions copy = options;
  copy.method = method;
  std::string why;
  if (!copy.IsValid(&why)) throw InputError("calibration options: " + why);
  return copy;
}

}  // namespace

CalibrationReport CalibratePointTarget(const TrackedPoints& points, const CalibrationOptions& input_options,
                                       const JobControl* control) {
  const CalibrationOptions options = WithMethod(input_options, CalibrationMethod::kPointTarget);
  CheckTrackedPoints(points, options.source);
  RequireCount(points.size(), PointTargetEstimator::kMinNumSamples, "points", "point-target");
  Problem problem;
  problem.method = CalibrationMethod::kPointTarget;
  problem.has_phantom_pose = true;
  problem.reference_is_phantom_sensor = PhantomSensorOnEveryRow(points, options.source);
  problem.frames = FramesOf(points);
  for (size_t i = 0; i < points.size(); ++i) {
    problem.equations.push_back(PointEquation(static_cast<int>(i), points[i],
                                              ReferenceFromProbe(points[i].tracker_from_probe, points[i].tracker_from_phantom)));
  }
  ReportProgress(control, "closed form", 0, 0);
  const PointTargetModel start = ClosedFormStart(PointTargetEstimator(), points, options, kPointTargetSample, kSubsetStarts, "point-target", &problem.inliers);
  problem.start.probe_from_image = start.probe_from_image;
  problem.start.phantom_from_reference.topRightCorner<3, 1>() = -start.target_in_reference;
  problem.detmer = [&points, &options](const std::vector<char>& inliers, const CalibrationState& from) {
    TrackedPoints consensus;
    for (size_t i = 0; i < points.size(); ++i) {
      if (inliers[i]) consensus.push_back(points[i]);
    }
    const PointTargetModel start_model{from.probe_from_image,
                                       -from.phantom_from_reference.topLeftCorner<3, 3>().transpose() *
                                           from.phantom_from_reference.topRightCorner<3, 1>()};
    const DetmerResult result = SolvePointTargetDetmer(consensus, start_model, options.detmer_max_iterations);
    CalibrationState solved;
    solved.probe_from_image = result.model.probe_from_image;
    solved.phantom_from_reference.topRightCorner<3, 1>() = -result.model.target_in_reference;
    return std::make_pair(solved, result.converged ? result.iterations : options.detmer_max_iterations);
  };
  return SolveProblem(std::move(problem), options, control);
}

CalibrationReport CalibratePointer(const TrackedPoints& points, const CalibrationOptions& input_options,
                                   const JobControl* control) {
  const CalibrationOptions options = WithMethod(input_options, CalibrationMethod::kPointer);
  CheckTrackedPoints(points, options.source);
  for (size_t i = 0; i < points.size(); ++i) {
    if (!points[i].tip_in_tracker) {
      ThrowInputError(options.source, 0, "row " + std::to_string(i + 1) +
                                             ": the pointer method needs TipInTracker_x, _y, _z on every row");
    }
  }
  RequireCount(points.size(), PointerEstimator::kMinNumSamples, "points", "pointer");
  Problem problem;
  problem.method = CalibrationMethod::kPointer;
  problem.frames = FramesOf(points);
  for (size_t i = 0; i < points.size(); ++i) {
    CalibrationEquation e = PointEquation(static_cast<int>(i), points[i], points[i].tracker_from_probe);
    e.offset = *points[i].tip_in_tracker;
    problem.equations.push_back(e);
  }
  ReportProgress(control, "closed form", 0, 0);
  problem.start.probe_from_image = ClosedFormStart(PointerEstimator(), points, options, kPointerSample, kSubsetStarts, "pointer", &problem.inliers);
  return SolveProblem(std::move(problem), options, control);
}

CalibrationReport CalibrateWirePhantom(const TrackedPoints& points, const PhantomDefinition& phantom,
                                       const CalibrationOptions& input_options, const JobControl* control) {
  const CalibrationOptions options = WithMethod(input_options, CalibrationMethod::kWirePhantom);
  CheckTrackedPoints(points, options.source);
  for (size_t i = 0; i < points.size(); ++i) {
    if (phantom.FindWire(points[i].label) == nullptr) {
      ThrowInputError(options.source, 0, "row " + std::to_string(i + 1) + ": label \"" + points[i].label +
                                             "\" names no wire of phantom \"" + phantom.name + "\"");
    }
  }
  Problem problem;
  problem.method = CalibrationMethod::kWirePhantom;
  problem.reference_is_phantom_sensor = PhantomSensorOnEveryRow(points, options.source);
  problem.has_phantom_pose = !problem.reference_is_phantom_sensor;
  problem.frames = FramesOf(points);
  for (size_t i = 0; i < points.size(); ++i) {
    const Wire& wire = *phantom.FindWire(points[i].label);
    CalibrationEquation e = PointEquation(static_cast<int>(i), points[i],
                                          ReferenceFromProbe(points[i].tracker_from_probe, points[i].tracker_from_phantom));
    e.rows = 2;
    e.projection.topRows<2>() = WireNormals(wire);
    e.group = static_cast<int>(&wire - phantom.wires.data());
    e.offset = wire.from;
    problem.equations.push_back(e);
  }
  ReportProgress(control, "closed form", 0, 0);
  if (problem.has_phantom_pose) {
    const WirePhantomStart start = EstimateWirePhantom(points, phantom, options.use_ransac ? &options.ransac : nullptr);
    problem.start.probe_from_image = start.probe_from_image;
    problem.start.phantom_from_reference = start.phantom_from_reference;
    problem.inliers = start.inlier_mask;
  } else {
    RequireCount(points.size(), WirePhantomEstimator::kMinNumSamples, "points", "wire-phantom");
    problem.start.probe_from_image =
        ClosedFormStart(WirePhantomEstimator(phantom), points, options, kWireSample, kSubsetStarts, "wire-phantom", &problem.inliers);
  }
  return SolveProblem(std::move(problem), options, control);
}

CalibrationReport CalibratePlane(const PlaneObservations& observations, const CalibrationOptions& input_options,
                                 const JobControl* control) {
  const CalibrationOptions options = WithMethod(input_options, CalibrationMethod::kPlane);
  CheckPlaneObservations(observations, options.source);
  RequireCount(observations.size(), PlaneEstimator::kMinNumSamples, "frames", "plane");
  size_t with_phantom = 0;
  for (const PlaneObservation& o : observations) with_phantom += o.tracker_from_phantom ? 1 : 0;
  if (with_phantom != 0 && with_phantom != observations.size()) {
    ThrowInputError(options.source, 0, "some frames have PhantomToTracker and some not: give it for every frame or none");
  }
  Problem problem;
  problem.method = CalibrationMethod::kPlane;
  problem.has_phantom_pose = true;
  problem.reference_is_phantom_sensor = with_phantom != 0;
  for (size_t i = 0; i < observations.size(); ++i) {
    const PlaneObservation& o = observations[i];
    problem.frames.push_back(o.frame >= 0 ? o.frame : static_cast<int>(i));
    const Eigen::Matrix4d pose = ReferenceFromProbe(o.tracker_from_probe, o.tracker_from_phantom);
    for (const Eigen::Vector2d& pixel : o.points) {
      CalibrationEquation e;
      e.datum = static_cast<int>(i);
      e.pixel = pixel;
      e.reference_rotation = pose.topLeftCorner<3, 3>();
      e.reference_translation = pose.topRightCorner<3, 1>();
      e.rows = 1;
      e.projection.row(0) = Eigen::RowVector3d(0, 0, 1);  // the plane is z = 0 of the Phantom frame
      problem.equations.push_back(e);
    }
  }
  ReportProgress(control, "closed form", 0, 0);
  problem.start = PlaneState(ClosedFormStart(PlaneEstimator(), observations, options, kPlaneSample, kNoSubsetStarts,
                                             "plane", &problem.inliers));
  return SolveProblem(std::move(problem), options, control);
}

CalibrationReport Calibrate(const CalibrationData& data, const CalibrationOptions& options, const JobControl* control) {
  switch (options.method) {
    case CalibrationMethod::kPointTarget: return CalibratePointTarget(data.points, options, control);
    case CalibrationMethod::kPointer: return CalibratePointer(data.points, options, control);
    case CalibrationMethod::kWirePhantom: return CalibrateWirePhantom(data.points, data.phantom, options, control);
    case CalibrationMethod::kPlane: return CalibratePlane(data.planes, options, control);
  }
  throw InputError("calibration options: unknown method");
}

}  // namespace uscal
