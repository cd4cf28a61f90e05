#include "core/calibration/wire_phantom_estimator.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/calibration/linear_least_squares.h"
#include "core/calibration/observations.h"
#include "core/util/errors.h"

namespace uscal {
namespace {

Eigen::Vector3d PointInReference(const TrackedPoint& p, const ProbeFromImage& probe_from_image) {
  const Eigen::Matrix4d pose = ReferenceFromProbe(p.tracker_from_probe, p.tracker_from_phantom);
  return pose.topLeftCorner<3, 3>() * probe_from_image.PointInProbe(p.u, p.v) + pose.topRightCorner<3, 1>();
}

Matrix34 AffineFromColumns(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2, const Eigen::Vector3d& t) {
  Matrix34 affine = Matrix34::Zero();
  affine.col(0) = a1;
  affine.col(1) = a2;
  affine.col(3) = t;
  return affine;
}

double DistanceToLine(const Eigen::Vector3d& p, const Line3d& line) {
  const Eigen::Vector3d offset = p - line.point;
  return (offset - offset.dot(line.direction) * line.direction).norm();
}

const Wire& WireOf(const PhantomDefinition& phantom, const TrackedPoint& p) {
  const Wire* wire = phantom.FindWire(p.label);
  if (wire == nullptr) {
    throw InputError("point of frame " + std::to_string(p.frame) + ": label \"" + p.label +
                     "\" names no wire of phantom \"" + phantom.name + "\"");
  }
  return *wire;
}

// Rotation taking the orthonormal frame of (a1, a2) onto that of (b1, b2) (Gram-Schmidt).
Eigen::Matrix3d RotationBetweenPairs(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                                     const Eigen::Vector3d& b1, const Eigen::Vector3d& b2) {
  const auto frame = [](const Eigen::Vector3d& v1, const Eigen::Vector3d& v2) {
    Eigen::Matrix3d f;
    f.col(0) = v1.normalized();
    f.col(1) = (v2 - v2.dot(f.col(0)) * f.col(0)).normalized();
    f.col(2) = f.col(0).cross(f.col(1));
    return f;
  };
  return frame(b1, b2) * frame(a1, a2).transpose();
}

}  // namespace

Eigen::Matrix<double, 2, 3> WireNormals(const Wire& wire) {
  const Eigen::Vector3d d = (wire.to - wire.from).normalized();
  // Start from the axis least aligned with the wire, so the cross product is well conditioned.
  Eigen::Index axis;
  d.cwiseAbs().minCoeff(&axis);
  const Eigen::Vector3d n1 = d.cross(Eigen::Vector3d::Unit(axis)).normalized();
  Eigen::Matrix<double, 2, 3> normals;
  normals.row(0) = n1.transpose();
  normals.row(1) = d.cross(n1).transpose();
  return normals;
}

std::vector<ProbeFromImage> WirePhantomEstimator::Estimate(const std::vector<Datum>& sample) const {
  const int n = static_cast<int>(sample.size());
  Eigen::MatrixXd a(2 * n, 9);
  Eigen::VectorXd b(2 * n);
  for (int i = 0; i < n; ++i) {
    const Wire& wire = WireOf(phantom_, sample[i]);
    const Eigen::Matrix<double, 2, 3> normals = WireNormals(wire);
    const Eigen::Matrix4d pose = ReferenceFromProbe(sample[i].tracker_from_probe, sample[i].tracker_from_phantom);
    const Eigen::Matrix<double, 2, 3> nr = normals * pose.topLeftCorner<3, 3>();
    a.block<2, 3>(2 * i, 0) = sample[i].u * nr;
    a.block<2, 3>(2 * i, 3) = sample[i].v * nr;
    a.block<2, 3>(2 * i, 6) = nr;
    b.segment<2>(2 * i) = normals * (wire.from - pose.topRightCorner<3, 1>());
  }
  Eigen::VectorXd x;
  if (!SolveLinearLeastSquares(a, b, &x)) return {};
  if (x.segment<3>(0).norm() <= 0 || x.segment<3>(3).norm() <= 0) return {};
  return {ProbeFromImage::FromAffine(AffineFromColumns(x.segment<3>(0), x.segment<3>(3), x.segment<3>(6)))};
}

void WirePhantomEstimator::Residuals(const std::vector<Datum>& data, const Model& model,
                                     std::vector<double>* residuals) const {
  *residuals = WireDistances(data, phantom_, model, Eigen::Matrix4d::Identity());
}

std::vector<WireLineModel> WireLineEstimator::Estimate(const std::vector<Datum>& sample) const {
  const int n = static_cast<int>(sample.size());
  if (n == 0) return {};
  // Centred first, as the plane's A.1 (plane_estimator.cpp): u = u' + cu, v = v' + cv,
  // t_i = t_i' + c give t' = t + cu a1 + cv a2 and m' = m - c x d, undone after the solve.
  Eigen::Vector2d pixel_mean = Eigen::Vector2d::Zero();
  Eigen::Vector3d position_mean = Eigen::Vector3d::Zero();
  std::vector<Eigen::Matrix4d> poses;
  for (const TrackedPoint& p : sample) {
    poses.push_back(ReferenceFromProbe(p.tracker_from_probe, p.tracker_from_phantom));
    position_mean += poses.back().topRightCorner<3, 1>() / n;
    pixel_mean += Eigen::Vector2d(p.u, p.v) / n;
  }
  // Rows: (y x d - m)_j = sum_k x_k sum_{l,m} eps_jlm (R a_k)_l d_m + ([t]x d)_j - m_j.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3 * n, 33);
  for (int i = 0; i < n; ++i) {
    const Eigen::Matrix3d r = poses[i].topLeftCorner<3, 3>();
    const Eigen::Vector3d t = poses[i].topRightCorner<3, 1>() - position_mean;
    const double coefficient[3] = {sample[i].u - pixel_mean.x(), sample[i].v - pixel_mean.y(), 1.0};
    for (int j = 0; j < 3; ++j) {
      const int l1 = (j + 1) % 3, l2 = (j + 2) % 3;  // eps_{j l1 l2} = +1, eps_{j l2 l1} = -1
      for (int k = 0; k < 3; ++k) {
        for (int q = 0; q < 3; ++q) {
          // unknown (a_k)_q d_m at 9k + 3q + m
          a(3 * i + j, 9 * k + 3 * q + l2) += coefficient[k] * r(l1, q);
          a(3 * i + j, 9 * k + 3 * q + l1) -= coefficient[k] * r(l2, q);
        }
      }
      a(3 * i + j, 27 + l2) += t[l1];
      a(3 * i + j, 27 + l1) -= t[l2];
      a(3 * i + j, 30 + j) = -1;
    }
  }
  Eigen::VectorXd x;
  if (!SolveHomogeneousLeastSquares(a, &x)) return {};
  const double norm = x.segment<3>(27).norm();
  if (!(norm > 0)) return {};
  x /= norm;
  const Eigen::Vector3d d = x.segment<3>(27);
  Eigen::Vector3d columns[3];
  for (int k = 0; k < 3; ++k) {
    const Eigen::Matrix3d product = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(x.data() + 9 * k);
    columns[k] = product * d;  // (a_k d^T) d = a_k
  }
  if (columns[0].norm() <= 0 || columns[1].norm() <= 0) return {};
  columns[2] -= pixel_mean.x() * columns[0] + pixel_mean.y() * columns[1];
  const Eigen::Vector3d moment = x.segment<3>(30) + position_mean.cross(d);
  WireLineModel model;
  model.probe_from_image = ProbeFromImage::FromAffine(AffineFromColumns(columns[0], columns[1], columns[2]));
  model.line_in_reference.direction = d;
  model.line_in_reference.point = d.cross(moment);  // the foot of the origin
  return {model};
}

void WireLineEstimator::Residuals(const std::vector<Datum>& data, const Model& model,
                                  std::vector<double>* residuals) const {
  residuals->resize(data.size());
  for (size_t i = 0; i < data.size(); ++i) {
    (*residuals)[i] = DistanceToLine(PointInReference(data[i], model.probe_from_image), model.line_in_reference);
  }
}

std::vector<Line3d> LineEstimator3d::Estimate(const std::vector<Datum>& sample) const {
  if (sample.size() < 2) return {};
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : sample) mean += p;
  mean /= static_cast<double>(sample.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : sample) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  if (!(eigen.eigenvalues()[2] > 0)) return {};
  return {Line3d{mean, eigen.eigenvectors().col(2)}};
}

void LineEstimator3d::Residuals(const std::vector<Datum>& data, const Model& model,
                                std::vector<double>* residuals) const {
  residuals->resize(data.size());
  for (size_t i = 0; i < data.size(); ++i) (*residuals)[i] = DistanceToLine(data[i], model);
}

std::vector<double> WireDistances(const std::vector<TrackedPoint>& points,
                                  const PhantomDefinition& phantom,
                                  const ProbeFromImage& probe_from_image,
                                  const Eigen::Matrix4d& phantom_from_reference) {
  std::vector<double> distances(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const Wire& wire = WireOf(phantom, points[i]);
    const Eigen::Vector3d in_phantom = phantom_from_reference.topLeftCorner<3, 3>() * PointInReference(points[i], probe_from_image) +
                                       phantom_from_reference.topRightCorner<3, 1>();
    distances[i] = (WireNormals(wire) * (in_phantom - wire.from)).norm();
  }
  return distances;
}

WirePhantomStart EstimateWirePhantom(const std::vector<TrackedPoint>& points,
                                     const PhantomDefinition& phantom,
                                     const RansacOptions* ransac) {
  std::map<std::string, std::vector<int>> by_wire;
  for (size_t i = 0; i < points.size(); ++i) {
    WireOf(phantom, points[i]);
    by_wire[points[i].label].push_back(static_cast<int>(i));
  }
  const auto largest = std::max_element(by_wire.begin(), by_wire.end(), [](const auto& a, const auto& b) {
    return a.second.size() < b.second.size();
  });
  if (largest == by_wire.end() || largest->second.size() < static_cast<size_t>(WireLineEstimator::kMinNumSamples)) {
    throw UnidentifiableError("no wire was seen in " + std::to_string(WireLineEstimator::kMinNumSamples) +
                              " or more frames: scan each wire along its length from several directions");
  }
  const auto gather = [&](const std::vector<int>& indices) {
    std::vector<TrackedPoint> subset;
    for (int i : indices) subset.push_back(points[i]);
    return subset;
  };

  // Stage 1: the calibration from the best-covered wire alone.
  const std::vector<TrackedPoint> first = gather(largest->second);
  WireLineModel line_model;
  if (ransac != nullptr) {
    RansacOptions line_ransac = *ransac;
    // 16 rather than the minimal 11: the lift's hypotheses from 11 noisy points are too far
    // off to gather their consensus (see RansacOptions::sample_size).
    if (line_ransac.sample_size == 0) line_ransac.sample_size = 16;
    const auto report = Ransac<WireLineEstimator>(line_ransac).Estimate(first);
    if (!report.success) throw UnidentifiableError("wire \"" + largest->first + "\": no consistent set of points");
    line_model = report.model;
  } else {
    const std::vector<WireLineModel> models = WireLineEstimator().Estimate(first);
    if (models.empty()) {
      throw UnidentifiableError("wire \"" + largest->first + "\": the points do not determine the calibration: "
                                "scan the wire from more directions, tilting and twisting the probe");
    }
    line_model = models.front();
  }
  const ProbeFromImage& calibration = line_model.probe_from_image;

  // Stage 2: every wire's line in the reference frame, with that calibration.
  std::map<std::string, Line3d> lines;
  for (const auto& [name, indices] : by_wire) {
    std::vector<Eigen::Vector3d> mapped;
    for (int i : indices) mapped.push_back(PointInReference(points[i], calibration));
    if (mapped.size() < 2) continue;
    if (ransac != nullptr) {
      const auto report = Ransac<LineEstimator3d>(*ransac).Estimate(mapped);
      if (report.num_inliers < 2) continue;
      std::vector<Eigen::Vector3d> inliers;
      for (size_t k = 0; k < mapped.size(); ++k) {
        if (report.inlier_mask[k]) inliers.push_back(mapped[k]);
      }
      lines[name] = LineEstimator3d().Estimate(inliers).front();
    } else {
      const std::vector<Line3d> fitted = LineEstimator3d().Estimate(mapped);
      if (!fitted.empty()) lines[name] = fitted.front();
    }
  }

  // Stage 3: register the phantom's wires to the measured lines. Two non-parallel wires fix
  // the rotation up to the signs of the measured directions; all wires fix the translation.
  const Wire* w1 = nullptr;
  const Wire* w2 = nullptr;
  double best_sine = std::sin(10 * 3.14159265358979323846 / 180);
  for (const auto& [name1, line1] : lines) {
    for (const auto& [name2, line2] : lines) {
      const Wire* a = phantom.FindWire(name1);
      const Wire* b = phantom.FindWire(name2);
      const double sine = (a->to - a->from).normalized().cross((b->to - b->from).normalized()).norm();
      if (sine > best_sine) best_sine = sine, w1 = a, w2 = b;
    }
  }
  if (w1 == nullptr) {
    throw UnidentifiableError("the phantom's pose cannot be determined: scan at least two wires that are "
                              "not parallel");
  }
  WirePhantomStart best;
  best.probe_from_image = calibration;
  double best_score = std::numeric_limits<double>::infinity();
  for (int signs = 0; signs < 4; ++signs) {
    const Eigen::Vector3d d1 = lines[w1->name].direction * ((signs & 1) ? -1.0 : 1.0);
    const Eigen::Vector3d d2 = lines[w2->name].direction * ((signs & 2) ? -1.0 : 1.0);
    const Eigen::Matrix3d q = RotationBetweenPairs(d1, d2, (w1->to - w1->from).normalized(), (w2->to - w2->from).normalized());
    Eigen::Matrix3d lhs = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (const auto& [name, line] : lines) {
      const Wire* wire = phantom.FindWire(name);
      const Eigen::Vector3d w = (wire->to - wire->from).normalized();
      const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - w * w.transpose();
      lhs += across;
      rhs += across * (wire->from - q * line.point);
    }
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    pose.topLeftCorner<3, 3>() = q;
    pose.topRightCorner<3, 1>() = lhs.ldlt().solve(rhs);
    double score = 0;
    for (double distance : WireDistances(points, phantom, calibration, pose)) {
      score += ransac != nullptr ? std::min(distance, ransac->max_error) : distance * distance;
    }
    if (score < best_score) best_score = score, best.phantom_from_reference = pose;
  }
  const std::vector<double> distances = WireDistances(points, phantom, calibration, best.phantom_from_reference);
  best.inlier_mask.assign(points.size(), 1);
  if (ransac != nullptr) {
    for (size_t i = 0; i < points.size(); ++i) best.inlier_mask[i] = distances[i] <= ransac->max_error;
  }
  return best;
}

}  // namespace uscal
