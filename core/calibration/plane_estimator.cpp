#include "core/calibration/plane_estimator.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "core/calibration/linear_least_squares.h"

namespace uscal {

namespace {

using LiftedGram = Eigen::Matrix<double, 31, 31>;
// With the normal fixed: y = (a1, a2, t', d'), the calibration's affine columns sx r1, sy r2
// and t (centred, below) and the plane's distance.
using PlaneUnknowns = Eigen::Matrix<double, 10, 1>;

// Yaniv 2011's lifted system, as A^T A of its 31 columns on centred data (Hartley's
// normalisation: pixels and sensor positions are centred first. The constraint |x| = 1 is
// not invariant to a change of unknowns, and uncentred columns (u ~ 300 px, t_i ~ 300 mm
// with small spread) are nearly collinear with the constant ones, which makes the smallest
// singular vector noise-sensitive. With u = u' + cu, v = v' + cv, t_i = t_i' + c:
// t' = t + cu a1 + cv a2 and d' = d + n . c; both are undone in ModelAt).
struct CentredGram {
  LiftedGram gram = LiftedGram::Zero();
  Eigen::Vector2d pixel_mean = Eigen::Vector2d::Zero();
  Eigen::Vector3d position_mean = Eigen::Vector3d::Zero();
  int rows = 0;
};

// A point's row is [c0 rho, c1 rho, rho, tau] with c = (u', v', 1), rho the pose's rotation
// row by row and tau = (t_i', 1), so a frame adds S(k, l) rho rho^T, S(k, 2) rho tau^T and
// S(2, 2) tau tau^T, S being the sum of c c^T over its points; the m x 31 A is never stored.
CentredGram AccumulateGram(const std::vector<PlaneObservation>& sample) {
  CentredGram g;
  std::vector<Eigen::Matrix4d> poses;
  for (const PlaneObservation& o : sample) {
    poses.push_back(ReferenceFromProbe(o.tracker_from_probe, o.tracker_from_phantom));
    g.position_mean += poses.back().topRightCorner<3, 1>();
    for (const Eigen::Vector2d& pixel : o.points) g.pixel_mean += pixel;
    g.rows += static_cast<int>(o.points.size());
  }
  if (sample.empty() || g.rows == 0) return g;
  g.position_mean /= static_cast<double>(sample.size());
  g.pixel_mean /= g.rows;
  for (size_t i = 0; i < sample.size(); ++i) {
    if (sample[i].points.empty()) continue;
    const Eigen::Matrix4d& pose = poses[i];
    Eigen::Matrix<double, 9, 1> rho;
    for (int p = 0; p < 3; ++p) rho.segment<3>(3 * p) = pose.block<1, 3>(p, 0).transpose();
    Eigen::Vector4d tau;
    tau << pose.topRightCorner<3, 1>() - g.position_mean, 1;
    Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector2d& pixel : sample[i].points) {
      const Eigen::Vector3d c(pixel.x() - g.pixel_mean.x(), pixel.y() - g.pixel_mean.y(), 1.0);
      s += c * c.transpose();
    }
    const Eigen::Matrix<double, 9, 9> rho_rho = rho * rho.transpose();
    const Eigen::Matrix<double, 9, 4> rho_tau = rho * tau.transpose();
    for (int k = 0; k < 3; ++k) {
      for (int l = 0; l < 3; ++l) g.gram.block<9, 9>(9 * k, 9 * l) += s(k, l) * rho_rho;
      g.gram.block<9, 4>(9 * k, 27) += s(k, 2) * rho_tau;
    }
    g.gram.block<4, 4>(27, 27) += s(2, 2) * tau * tau.transpose();
  }
  g.gram.block<4, 27>(27, 0) = g.gram.block<27, 4>(0, 27).transpose();
  return g;
}

// The lifted x is (n_p a1 (p = 1..3), n_p a2, n_p t', n, d'): with the unit normal n fixed it
// is x = (sum_p n_p S_p + S_d) z with z = (y, 1) and constant selections S, so eq. 8's sum of
// squared distances from the plane, x^T G x, is z^T Z(n) z with
//   Z(n) = sum_pq n_p n_q S_p^T G S_q + sum_p n_p (S_p^T G S_d + S_d^T G S_p) + S_d^T G S_d,
// whose eleven 11 x 11 coefficients are formed once per sample: a normal then costs a sum of
// small matrices and a 10 x 10 solve, whatever the number of frames.
using AugmentedMatrix = Eigen::Matrix<double, 11, 11>;

class CostOverNormals {
 public:
  explicit CostOverNormals(const LiftedGram& g) {
    std::array<Eigen::Matrix<double, 31, 11>, 3> s_n;
    Eigen::Matrix<double, 31, 11> s_d = Eigen::Matrix<double, 31, 11>::Zero();
    s_d(30, 9) = 1;  // d'
    for (int p = 0; p < 3; ++p) {
      s_n[p].setZero();
      for (int k = 0; k < 3; ++k) s_n[p].block<3, 3>(9 * k + 3 * p, 3 * k).setIdentity();  // n_p a_k
      s_n[p](27 + p, 10) = 1;  // n_p times the constant 1
    }
    for (int p = 0; p < 3; ++p) {
      for (int q = 0; q < 3; ++q) quadratic_[p][q] = s_n[p].transpose() * g * s_n[q];
      const AugmentedMatrix cross = s_n[p].transpose() * g * s_d;
      linear_[p] = cross + cross.transpose();
    }
    constant_ = s_d.transpose() * g * s_d;
  }

  // The minimum over y and, in `y`, the minimiser; infinity when the ten unknowns are not
  // determined (a motion without rotation).
  double Cost(const Eigen::Vector3d& n, PlaneUnknowns* y) const {
    AugmentedMatrix z = constant_;
    for (int p = 0; p < 3; ++p) {
      z += n[p] * linear_[p];
      for (int q = 0; q < 3; ++q) z += (n[p] * n[q]) * quadratic_[p][q];
    }
    const Eigen::Matrix<double, 10, 10> q = z.topLeftCorner<10, 10>();
    const PlaneUnknowns r = z.topRightCorner<10, 1>();
    // Scaled to a unit diagonal, so the rank test does not depend on the units.
    if (!(q.diagonal().minCoeff() > 0)) return std::numeric_limits<double>::infinity();
    const PlaneUnknowns scale = q.diagonal().cwiseSqrt().cwiseInverse();
    const Eigen::LDLT<Eigen::Matrix<double, 10, 10>> ldlt(scale.asDiagonal() * q * scale.asDiagonal());
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 1e-12)) {
      return std::numeric_limits<double>::infinity();
    }
    *y = -(scale.asDiagonal() * ldlt.solve(scale.asDiagonal() * r));
    return std::max(0.0, z(10, 10) + r.dot(*y));
  }

 private:
  std::array<std::array<AugmentedMatrix, 3>, 3> quadratic_;
  std::array<AugmentedMatrix, 3> linear_;
  AugmentedMatrix constant_;
};

std::optional<PlaneModel> ModelAt(const CentredGram& g, const Eigen::Vector3d& n, const PlaneUnknowns& y) {
  Matrix34 affine = Matrix34::Zero();
  affine.col(0) = y.segment<3>(0);
  affine.col(1) = y.segment<3>(3);
  if (!(affine.col(0).norm() > 0) || !(affine.col(1).norm() > 0)) return std::nullopt;
  affine.col(3) = y.segment<3>(6) - g.pixel_mean.x() * affine.col(0) - g.pixel_mean.y() * affine.col(1);
  return PlaneModel{ProbeFromImage::FromAffine(affine), n, y[9] - n.dot(g.position_mean)};
}

// Yaniv 2011's A.1: the right singular vector of the smallest singular value, scaled so
// |n| = 1 (the sign only flips n and d together); sx r1 = sum_p n_p x(block p), the
// least-squares recovery given |n| = 1, likewise sy r2 and t.
std::optional<PlaneModel> LiftedSolution(const CentredGram& g) {
  Eigen::VectorXd x;
  if (!SolveHomogeneousLeastSquaresFromGram(g.gram, g.rows, &x)) return std::nullopt;
  const double norm = x.segment<3>(27).norm();
  if (!(norm > 0)) return std::nullopt;
  x /= norm;
  const Eigen::Vector3d n = x.segment<3>(27);
  PlaneUnknowns y;
  for (int k = 0; k < 3; ++k) {
    y.segment<3>(3 * k).setZero();
    for (int p = 0; p < 3; ++p) y.segment<3>(3 * k) += n[p] * x.segment<3>(9 * k + 3 * p);
  }
  y[9] = x[30];
  return ModelAt(g, n, y);
}

// Normals spread evenly over a hemisphere (a Fibonacci lattice: equal areas in z), about
// kNormalSpacing apart; n and -n give the same plane.
constexpr int kNormalGridSize = 200;
const double kNormalSpacing = std::sqrt(2 * M_PI / kNormalGridSize);

const std::vector<Eigen::Vector3d>& HemisphereOfNormals() {
  static const std::vector<Eigen::Vector3d> normals = [] {
    std::vector<Eigen::Vector3d> grid;
    const double golden_angle = M_PI * (3 - std::sqrt(5.0));
    for (int i = 0; i < kNormalGridSize; ++i) {
      const double z = (i + 0.5) / kNormalGridSize, r = std::sqrt(1 - z * z);
      grid.emplace_back(r * std::cos(golden_angle * i), r * std::sin(golden_angle * i), z);
    }
    return grid;
  }();
  return normals;
}

// How many valleys of the cost over the normal are refined (a small sample can have several).
constexpr size_t kRefinedNormals = 3;

// 1e-5 rad moves a point 300 mm away by 3 micrometres: Levenberg-Marquardt does the rest.
constexpr double kNormalTolerance = 1e-5;

// Pattern search for the normal on the sphere: a step about either tangent axis is taken
// when it lowers the cost, and the step is halved when none does.
Eigen::Vector3d RefineNormal(const CostOverNormals& cost_of, Eigen::Vector3d n, double* cost) {
  PlaneUnknowns y;
  for (double step = kNormalSpacing / 2; step > kNormalTolerance;) {
    const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    bool moved = false;
    for (const Eigen::Vector3d& direction : {e1, Eigen::Vector3d(-e1), e2, Eigen::Vector3d(-e2)}) {
      const Eigen::Vector3d candidate = (n + step * direction).normalized();
      const double c = cost_of.Cost(candidate, &y);
      if (c < *cost) {
        *cost = c, n = candidate, moved = true;
        break;
      }
    }
    if (!moved) step /= 2;
  }
  return n;
}

}  // namespace

// The minimum over the normal (plane_estimator.h): the grid's and the lift's normals scored,
// the best refined.
std::vector<PlaneModel> PlaneEstimator::Estimate(const std::vector<Datum>& sample) const {
  const CentredGram g = AccumulateGram(sample);
  if (g.rows == 0) return {};
  const std::optional<PlaneModel> lifted = LiftedSolution(g);
  std::vector<Eigen::Vector3d> normals = HemisphereOfNormals();
  if (lifted) normals.push_back(lifted->normal_in_reference);
  const CostOverNormals cost_of(g.gram);
  PlaneUnknowns y;
  std::vector<std::pair<double, Eigen::Vector3d>> scored;
  for (const Eigen::Vector3d& n : normals) {
    const double cost = cost_of.Cost(n, &y);
    if (std::isfinite(cost)) scored.emplace_back(cost, n);
  }
  // Without rotation in the motion no normal determines the rest: the lift's answer is
  // handed on, and the rank check at the solution names the missing motion.
  if (scored.empty()) return lifted ? std::vector<PlaneModel>{*lifted} : std::vector<PlaneModel>{};
  std::sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  // The best normals of distinct valleys: more than two grid spacings apart.
  std::vector<Eigen::Vector3d> seeds;
  for (const auto& [cost, n] : scored) {
    bool distinct = true;
    for (const Eigen::Vector3d& s : seeds) distinct = distinct && std::abs(n.dot(s)) < std::cos(2 * kNormalSpacing);
    if (distinct) seeds.push_back(n);
    if (seeds.size() == kRefinedNormals) break;
  }
  double best_cost = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best = seeds.front();
  for (const Eigen::Vector3d& seed : seeds) {
    double cost = cost_of.Cost(seed, &y);
    const Eigen::Vector3d n = RefineNormal(cost_of, seed, &cost);
    if (cost < best_cost) best_cost = cost, best = n;
  }
  cost_of.Cost(best, &y);
  const std::optional<PlaneModel> model = ModelAt(g, best, y);
  if (!model) return {};
  return {*model};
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
